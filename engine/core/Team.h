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

} // namespace ssl

Q_DECLARE_METATYPE(ssl::RobotId)
