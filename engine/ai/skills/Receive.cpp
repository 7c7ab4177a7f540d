#include "ai/skills/Receive.h"

#include "ai/skills/BallContact.h"
#include "ai/skills/GoToPose.h"
#include "ai/skills/ReachTime.h"
#include "ai/skills/TurnWithBall.h"

#include <cmath>

namespace ssl::ai {

RobotOrder Receive::step(const MatchView &view, const tracking::TrackedRobot &me, const BallPath &path)
{
    const Eigen::Vector2d p0 = path.position(0.0);
    const Eigen::Vector2d dir = path.direction();
    const double contact = BallContact::contactDistance(view.robot);
    // Last frame's point, re-projected onto this frame's path.
    bool oldOnPath = false, oldInTime = false;
    double oldBallTime = 0.0;
    Eigen::Vector2d onPath = Eigen::Vector2d::Zero();
    if (m_point && dir.squaredNorm() > 0.5) {
        const Eigen::Vector2d rel = *m_point - p0;
        const double along = rel.dot(dir);
        const double lateral = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
        onPath = p0 + dir * along;
        oldBallTime = path.timeAt(along);
        // Kept until the ball is there (along 0: the ball touches the front).
        oldOnPath = along > 0.0 && lateral < kKeepLateral_m && std::isfinite(oldBallTime);
        // Already on its spot (it may overshoot it by a few cm while
        // braking, which makes the exact reach time "late"): the ball meets
        // it there anyway, so it holds instead of running to a later point.
        const Eigen::Vector2d spot = onPath + dir * contact;
        oldInTime = oldOnPath && ((me.position_m - spot).norm() < kOnSpot_m ||
                                  ReachTime::exact(me.position_m, me.velocity_mps, spot, view.limits) <= oldBallTime);
    }
    // A new point only when it is clearly earlier, or the old one is lost.
    Intercept::Solution s = Intercept::solve(view, me, path);
    const bool keepOld = oldInTime ? !s.reachable || s.ballTime_s > oldBallTime - kSwitchEarlier_s : oldOnPath && !s.reachable;
    if (keepOld) {
        s.ballPoint_m = onPath;
        s.robotPoint_m = onPath + dir * contact;
        s.reachable = true;
        m_point = onPath;
    } else {
        m_point = s.ballPoint_m;
    }
    RobotOrder o = Intercept::order(view, me, s);
    o.skill = SkillKind::Receive;
    o.dribbler_rpm = TurnWithBall::kDribbler_rpm;
    const tracking::TrackedBall *ball = view.ball();
    if (ball && (ball->position_m - me.position_m).norm() < kAbsorbDistance_m && path.speed() > 0.3)
        o.target_m += dir * kAbsorbBackoff_m;
    return o;
}

} // namespace ssl::ai
