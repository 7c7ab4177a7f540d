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

double KickSkill::speedLimit(const Eigen::Vector2d &v, double heading, bool chip)
{
    const Eigen::Vector2d h(std::cos(heading), std::sin(heading));
    const double along = v.dot(h), v2 = v.squaredNorm(), k2 = kMaxKick_mps * kMaxKick_mps;
    if (v2 >= k2)
        return 0.0;
    // Straight: |h·s + v| ≤ K, s = √(K² − v⊥²) − v∥. Chip (45°):
    // |(h·s/√2 + v, s/√2)|² = s² + √2·s·v∥ + |v|² ≤ K².
    const double s = chip ? 0.5 * (-M_SQRT2 * along + std::sqrt(2.0 * along * along + 4.0 * (k2 - v2)))
                          : std::sqrt(k2 - (v2 - along * along)) - along;
    return std::max(0.0, s);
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
        // (Never below kMinKick_mps: a robot running at the ball this fast would push it on anyway.)
        o.kickSpeed_mps = std::clamp(speed, kMinKick_mps, std::max(kMinKick_mps, speedLimit(me.velocity_mps, me.orientation_rad, chip)));
        o.chip = chip;
        m_firing = true;
    }
    return o;
}

} // namespace ssl::ai
