#include "ai/skills/BallPath.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::ai {

namespace {
constexpr double kResting_mps = 1e-3;
// A kicked ball slides before it rolls (the built-in simulator's SimBall and
// the league's two-phase model): at μs g ≈ 3 m/s² until it rolls at 5/7 of
// the kick speed (a solid sphere kicked without spin).
constexpr double kSlidingDeceleration_mps2 = 3.0;
constexpr double kRollingFraction = 5.0 / 7.0;
} // namespace

BallPath::BallPath(const Eigen::Vector2d &p, const Eigen::Vector2d &v, double decel)
    : m_p0(p), m_speed(v.norm()), m_decel(std::max(decel, 1e-6))
{
    if (m_speed > kResting_mps) {
        m_dir = v / m_speed;
        m_stop_s = m_speed / m_decel;
    } else {
        m_speed = 0.0;
    }
}

Eigen::Vector2d BallPath::position(double t) const
{
    const double s = std::clamp(t, 0.0, m_stop_s);
    return m_p0 + m_dir * (m_speed * s - 0.5 * m_decel * s * s);
}

Eigen::Vector2d BallPath::velocity(double t) const
{
    const double s = std::clamp(t, 0.0, m_stop_s);
    return m_dir * (m_speed - m_decel * s);
}

double BallPath::timeAt(double d) const
{
    if (d <= 0.0)
        return 0.0;
    // v t − a t²/2 = d: the smaller root, if the ball gets that far.
    const double disc = m_speed * m_speed - 2.0 * m_decel * d;
    if (m_speed <= 0.0 || disc < 0.0)
        return std::numeric_limits<double>::infinity();
    return (m_speed - std::sqrt(disc)) / m_decel;
}

double BallPath::kickSpeedFor(double d, double vEnd, double decel)
{
    // Two phases: sliding covers (1 − f²) v0² / (2 a_s), rolling from f v0 to
    // v_end covers ((f v0)² − v_end²) / (2 a_r); their sum is d when the ball
    // arrives rolling (v_end ≤ f v0). Otherwise it arrives still sliding.
    d = std::max(0.0, d);
    const double a = std::max(decel, 1e-6), f2 = kRollingFraction * kRollingFraction;
    const double rolling = std::sqrt((d + vEnd * vEnd / (2.0 * a)) / ((1.0 - f2) / (2.0 * kSlidingDeceleration_mps2) + f2 / (2.0 * a)));
    if (vEnd <= kRollingFraction * rolling)
        return rolling;
    return std::sqrt(vEnd * vEnd + 2.0 * kSlidingDeceleration_mps2 * d);
}

} // namespace ssl::ai
