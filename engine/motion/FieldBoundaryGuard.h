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
    FieldBoundaryGuard(const FieldGeometry &field, double robotRadius_m, double margin_m = 0.05);

    Eigen::Vector2d limitVelocity(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps,
                                  double deceleration_mps2) const;
    double limitX() const { return m_limitX; }
    double limitY() const { return m_limitY; }

private:
    static double limitAxis(double position, double velocity, double limit, double deceleration);
    double m_limitX, m_limitY;
};

} // namespace ssl::motion
