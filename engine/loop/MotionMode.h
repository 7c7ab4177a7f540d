#pragma once

#include <QString>

#include <optional>

namespace ssl::loop {

// How the skills → motion stage drives a robot to its goal:
//  - Planned (default): a time-optimal trajectory per robot, replanned every
//    frame around the other robots' predicted motion, the ball's circle in
//    STOP, defense areas, goal walls and the field boundary
//    (motion::TrajectoryPlanner, see PlannedDrive);
//  - Thesis: go-to-point (thesis 5.1, with braking and acceleration limits)
//    and the reactive collision guard only, kept so the two can be compared
//    on the same scenario.
enum class MotionMode { Planned, Thesis };

inline QString motionModeName(MotionMode m)
{
    return m == MotionMode::Thesis ? QStringLiteral("thesis") : QStringLiteral("planned");
}

inline std::optional<MotionMode> parseMotionMode(const QString &s)
{
    if (s == QLatin1String("planned"))
        return MotionMode::Planned;
    if (s == QLatin1String("thesis"))
        return MotionMode::Thesis;
    return std::nullopt;
}

} // namespace ssl::loop
