#pragma once

#include "core/Team.h"

#include <Eigen/Core>

#include <QString>

#include <optional>

namespace ssl::loop {

// One thing a match's report lists with its time, so a foul or a stall can
// be found again (the window's log, a replay): a foul by kind, a stall or a goal.
struct MatchIncident
{
    double time_s = 0.0;     // when it began (virtual time)
    double duration_s = 0.0; // stalls: how long the ball stood; fouls: 0
    QString kind;            // a foul's name ("stop_distance", …), "stall" or "goal"
    std::optional<Team> team;
    std::optional<RobotId> robot;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); // the robot's (fouls), the ball's (stalls), the last touch's (goals)
    QString command;         // the referee's command at the time, e.g. "STOP"
};

} // namespace ssl::loop
