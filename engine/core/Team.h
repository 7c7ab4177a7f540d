#pragma once

#include <QMetaType>
#include <QString>

#include <optional>

namespace ssl {

enum class Team { Blue, Yellow };

inline QString teamName(Team t)
{
    return t == Team::Blue ? QStringLiteral("blue") : QStringLiteral("yellow");
}

// "blue" / "yellow" (any case); nullopt for anything else.
inline std::optional<Team> parseTeam(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("blue"))
        return Team::Blue;
    if (n == QLatin1String("yellow"))
        return Team::Yellow;
    return std::nullopt;
}

// A robot is named by its team and its pattern id (0–15 for the SSL standard patterns).
struct RobotId
{
    Team team = Team::Blue;
    int id = 0;
    bool operator==(const RobotId &o) const { return team == o.team && id == o.id; }
    bool operator!=(const RobotId &o) const { return !(*this == o); }
    bool operator<(const RobotId &o) const { return team != o.team ? team < o.team : id < o.id; }
};

// "blue3", "yellow10": team and id, as the command line and files name robots.
inline QString robotIdName(RobotId robot)
{
    return teamName(robot.team) + QString::number(robot.id);
}

// The inverse of robotIdName(), ids 0–15; nullopt for anything else.
inline std::optional<RobotId> parseRobotName(const QString &text)
{
    const QString n = text.trimmed().toLower();
    for (Team t : {Team::Blue, Team::Yellow}) {
        const QString prefix = teamName(t);
        if (!n.startsWith(prefix) || n.size() == prefix.size())
            continue;
        bool ok = false;
        const int id = n.mid(prefix.size()).toInt(&ok);
        constexpr int kMaxPatternId = 15;
        if (ok && id >= 0 && id <= kMaxPatternId && n.mid(prefix.size()) == QString::number(id))
            return RobotId{t, id};
    }
    return std::nullopt;
}

} // namespace ssl

Q_DECLARE_METATYPE(ssl::RobotId)
