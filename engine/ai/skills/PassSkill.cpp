#include "ai/skills/PassSkill.h"

#include "ai/skills/BallPath.h"
#include "ai/skills/GoalWindow.h"

#include <algorithm>

namespace ssl::ai {

bool PassSkill::chipNeeded(const MatchView &view, const Eigen::Vector2d &from, const Eigen::Vector2d &to, RobotId passer,
                           RobotId receiver)
{
    return !GoalWindow::lineFree(view, from, to, kLaneClearance_m, passer, receiver);
}

RobotOrder PassSkill::step(const MatchView &view, const tracking::TrackedRobot &me, RobotId receiver, const Eigen::Vector2d &at)
{
    const tracking::TrackedBall *ball = view.ball();
    if (!ball)
        return RobotOrder::stand(me.robot, SkillKind::Pass);
    const double d = (at - ball->position_m).norm();
    const bool chip = chipNeeded(view, ball->position_m, at, me.robot, receiver);
    // A chip lands at 70 % of the way and rolls the rest.
    const double speed = chip ? KickSkill::chipSpeedFor(0.7 * d)
                              : std::min(kMaxPass_mps, BallPath::kickSpeedFor(d, kArrival_mps));
    return m_kick.step(view, me, at, speed, chip, SkillKind::Pass);
}

RobotOrder ShootSkill::step(const MatchView &view, const tracking::TrackedRobot &me)
{
    const tracking::TrackedBall *ball = view.ball();
    if (!ball)
        return RobotOrder::stand(me.robot, SkillKind::Shoot);
    const GoalWindow w = GoalWindow::largest(view, ball->position_m, true, me.robot);
    return m_kick.step(view, me, w.target_m, KickSkill::kMaxKick_mps, false, SkillKind::Shoot,
                       KickSkill::windowTolerance(w.width_m, (w.target_m - ball->position_m).norm()));
}

} // namespace ssl::ai
