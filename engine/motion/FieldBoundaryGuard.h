#pragma once

#include "core/FieldGeometry.h"

#include <Eigen/Core>

namespace ssl::motion {

// Keeps a robot inside the field plus its run-off: the part of a velocity
// that carries the robot towards the wall is limited to what it can still
// brake away before its body reaches limit_m from the centre line
// (wall minus radius minus margin), v ≤ √(2·a·d); outside that box nothing
// outward is left. Velocities inward or along the wall are untouched.
class FieldBoundaryGuard
{
public:
    // Body to wall: small enough that a ball resting at the wall can be
    // taken straight on (the robot's centre then 0.116 m from the wall).
    static constexpr double kDefaultMargin_m = 0.015;

    FieldBoundaryGuard(const FieldGeometry &field, double robotRadius_m, double margin_m = kDefaultMargin_m);

    Eigen::Vector2d limitVelocity(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps,
                                  double deceleration_mps2) const;
    double limitX() const { return m_limitX; }
    double limitY() const { return m_limitY; }

private:
    static double limitAxis(double position, double velocity, double limit, double deceleration);
    double m_limitX, m_limitY;
};

} // namespace ssl::motion
