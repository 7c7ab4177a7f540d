#pragma once

#include <QMetaType>
#include <QString>

namespace ssl {

enum class Team { Blue, Yellow };

inline QString teamName(Team t)
{
    return t == Team::Blue ? QStringLiteral("blue") : QStringLiteral("yellow");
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
