#include "motion/BallKeepOut.h"

#include "core/Angle.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

namespace {
// Below this, a point counts as on the ball (no direction to it).
constexpr double kOnBall_m = 1e-6;
// A goal this close to the ball is (partly) "on the ball": it goes out on
// the robot's side.
constexpr double kNearBall_m = 0.05;
// How far inside the circle a point still counts as on it (rounding of a projection).
constexpr double kOnCircle_m = 1e-9;
// Within this of π the goal counts as "straight behind the ball".
constexpr double kBehind_rad = 0.05; // ≈ 3°: tracking noise must not make a robot start left, then right


Eigen::Vector2d onCircle(const Eigen::Vector2d &centre, double radius, double angle)
{
    return centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}
} // namespace

BallKeepOut::BallKeepOut(const Eigen::Vector2d &ball_m, const Params &params)
    : m_ball(ball_m)
    , m_params(params)
    , m_radius(params.distance_m + params.robotRadius_m + params.margin_m)
{
}

bool BallKeepOut::inside(const Eigen::Vector2d &point_m) const
{
    return (point_m - m_ball).norm() < m_radius - m_params.tolerance_m;
}

Eigen::Vector2d BallKeepOut::outward(const Eigen::Vector2d &p, const Eigen::Vector2d &fallback) const
{
    const Eigen::Vector2d d = p - m_ball;
    const double n = d.norm();
    return n > kOnBall_m ? Eigen::Vector2d(d / n) : fallback;
}

Eigen::Vector2d BallKeepOut::goal(const Eigen::Vector2d &goal_m, const Eigen::Vector2d &robot_m) const
{
    const Eigen::Vector2d fromBall = goal_m - m_ball;
    const double d = fromBall.norm();
    // A point this projection made lies on the circle up to rounding: it
    // must come back unchanged, or a second projection (steer() re-projects)
    // moves it by an ulp and the robot never counts as arrived.
    if (d >= m_radius - kOnCircle_m)
        return goal_m;
    // A goal on the ball goes out on the robot's side (with the robot on the
    // ball as well: towards −x, any fixed direction will do). "On the ball"
    // fades out over the first kNearBall_m, so the ball's tracking noise
    // cannot spin the direction of a goal that sits on it, and a goal
    // further out goes exactly radially.
    const Eigen::Vector2d side = outward(robot_m, Eigen::Vector2d(-1.0, 0.0));
    const Eigen::Vector2d dir = fromBall + std::max(0.0, kNearBall_m - d) * side;
    const double n = dir.norm();
    return m_ball + m_radius * (n > kOnBall_m ? Eigen::Vector2d(dir / n) : side);
}

double BallKeepOut::clearance(const Eigen::Vector2d &a_m, const Eigen::Vector2d &b_m) const
{
    const Eigen::Vector2d ab = b_m - a_m;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((m_ball - a_m).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a_m + s * ab - m_ball).norm();
}

Eigen::Vector2d BallKeepOut::steer(const Eigen::Vector2d &robot_m, const Eigen::Vector2d &goal_m) const
{
    const Eigen::Vector2d g = goal(goal_m, robot_m);
    const double R = m_radius;
    // Inside: straight out along the radius (towards the goal when the robot
    // sits on the ball).
    if (inside(robot_m))
        return m_ball + R * outward(robot_m, outward(g, Eigen::Vector2d(-1.0, 0.0)));
    if (clearance(robot_m, g) >= R - m_params.tolerance_m)
        return g;

    // The way around: tangent from the robot to the circle, along the arc,
    // tangent from the circle to the goal, on the side with the shorter arc.
    const Eigen::Vector2d p = robot_m - m_ball, q = g - m_ball;
    const double dp = std::max(p.norm(), R), dq = std::max(q.norm(), R);
    const double phiP = std::atan2(p.y(), p.x()), phiQ = std::atan2(q.y(), q.x());
    const double delta = wrapAngle(phiQ - phiP);
    // +1: counter-clockwise. A goal straight behind the ball (|Δ| = π up to
    // vision noise): counter-clockwise, so the choice does not flicker.
    const bool behind = std::abs(std::abs(delta) - kPi) < kBehind_rad;
    const double s = behind || delta >= 0.0 ? 1.0 : -1.0;
    const double alphaP = std::acos(R / dp), alphaQ = std::acos(R / dq);
    const double arc = std::max(0.0, std::abs(delta) - alphaP - alphaQ);
    const double tangentQ = std::sqrt(dq * dq - R * R);
    const double phiT = phiP + s * alphaP;
    const Eigen::Vector2d touch = onCircle(m_ball, R, phiT);
    const Eigen::Vector2d along(-s * std::sin(phiT), s * std::cos(phiT)); // direction of travel at the touch point
    return touch + (R * arc + tangentQ) * along;
}

Eigen::Vector2d BallKeepOut::limitVelocity(const Eigen::Vector2d &robot_m, const Eigen::Vector2d &velocity_mps,
                                           double deceleration_mps2) const
{
    const Eigen::Vector2d d = robot_m - m_ball;
    const double dist = d.norm();
    if (dist <= kOnBall_m)
        return velocity_mps; // no "towards the ball" on the ball itself
    const Eigen::Vector2d u = d / dist;
    const double inward = -velocity_mps.dot(u);
    const double gap = dist - m_radius;
    const double allowed = gap > 0.0 ? std::sqrt(2.0 * std::max(0.0, deceleration_mps2) * gap) : 0.0;
    if (inward <= allowed)
        return velocity_mps;
    return velocity_mps + (inward - allowed) * u;
}

} // namespace ssl::motion
