#pragma once

#include <Eigen/Core>

#include <cmath>

namespace ssl {

// One angle wrap and one frame rotation for the whole engine.

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// a wrapped to (−π, π].
inline double wrapAngle(double a_rad)
{
    return std::remainder(a_rad, kTwoPi);
}

// A field-frame vector seen from a robot heading `heading_rad` (robot frame:
// x forward, y left), and back.
inline Eigen::Vector2d toRobotFrame(const Eigen::Vector2d &field, double heading_rad)
{
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    return {c * field.x() + s * field.y(), -s * field.x() + c * field.y()};
}

inline Eigen::Vector2d toFieldFrame(const Eigen::Vector2d &robot, double heading_rad)
{
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    return {c * robot.x() - s * robot.y(), s * robot.x() + c * robot.y()};
}

} // namespace ssl
