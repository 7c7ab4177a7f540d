#include "ai/skills/KickSkill.h"

#include "ai/skills/BallContact.h"
#include "ai/skills/TurnWithBall.h"
#include "core/Angle.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

namespace {
constexpr double kGravity_mps2 = 9.81;
}

double KickSkill::chipSpeedFor(double distance)
{
    return std::sqrt(std::max(0.0, distance) * kGravity_mps2);
}

double KickSkill::windowTolerance(double width, double distance)
{
    const double half = 0.5 * width - BallContact::kBallRadius_m - kWindowMargin_m;
    if (distance <= 1e-6)
        return kAimTolerance_rad;
    return std::clamp(std::atan2(half, distance), kMinAimTolerance_rad, kAimTolerance_rad);
}

RobotOrder KickSkill::step(const MatchView &view, const tracking::TrackedRobot &me, const Eigen::Vector2d &target,
                           double speed, bool chip, SkillKind label, double aimTolerance)
{
    m_firing = false;
    const tracking::TrackedBall *ball = view.ball();
    if (!ball)
        return RobotOrder::stand(me.robot, label);
    const bool goalie = me.robot.id == view.goalieId;
    const Eigen::Vector2d aim = target - ball->position_m;
    const Eigen::Vector2d wanted = aim.norm() > 1e-6 ? Eigen::Vector2d(aim.normalized()) : Eigen::Vector2d(view.attackSign(), 0.0);
    // Come from where the robot can stand; once holding, turn to the real aim.
    const Eigen::Vector2d dir = GetBall::feasibleDirection(view, ball->position_m, wanted, goalie);
    RobotOrder o = m_get.step(view, me, ball->position_m, m_get.phase() == GetBall::Phase::Holding ? wanted : dir);
    o.skill = label;
    if (m_get.phase() != GetBall::Phase::Holding)
        return o;
    const double facing = std::atan2(wanted.y(), wanted.x());
    const double error = std::abs(wrapAngle(me.orientation_rad - facing));
    o = TurnWithBall::order(me, facing);
    o.skill = label;
    const bool firm = BallContact::atKicker(view.robot, me.position_m, me.orientation_rad, ball->position_m, kFireAlong_m,
                                            kFireAcrossMargin_m) &&
                      (view.ballVelocity() - me.velocity_mps).norm() < kFireRelativeSpeed_mps;
    if (error < aimTolerance && firm) {
        o.kickSpeed_mps = std::clamp(speed, kMinKick_mps, kMaxKick_mps);
        o.chip = chip;
        m_firing = true;
    }
    return o;
}

} // namespace ssl::ai
