#pragma once

#include "ai/skills/Intercept.h"

#include <optional>

namespace ssl::ai {

// Receive a pass (or any rolling ball): stand on the ball's path where the
// robot gets there in time (Intercept), facing the ball, dribbler on; in the
// last 0.3 m give way along the ball's direction (absorb) so it does not
// bounce off the front. The meeting point is the earliest reachable one
// (Intercept, on the smoothed ball velocity MatchView::ballPath); once
// chosen it is kept, re-projected onto each frame's path, while the robot
// still gets there before the ball, unless a point 0.3 s earlier becomes
// reachable — a robot already on the path waits there instead of running
// off to a later point when braking makes its own spot "late". One per robot.
class Receive
{
public:
    static constexpr double kAbsorbDistance_m = 0.3;
    static constexpr double kAbsorbBackoff_m = 0.05;
    static constexpr double kKeepLateral_m = 0.3; // the old point is off the new path by less than this
    static constexpr double kSwitchEarlier_s = 0.3; // a new point must meet the ball this much sooner
    static constexpr double kOnSpot_m = 0.1; // a robot this near its point is there (kept even if braking makes it late)

    RobotOrder step(const MatchView &view, const tracking::TrackedRobot &me, const BallPath &path);
    void reset() { m_point.reset(); }

private:
    std::optional<Eigen::Vector2d> m_point; // where ball and robot meet
};

} // namespace ssl::ai
