#include "motion/FieldBoundaryGuard.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

FieldBoundaryGuard::FieldBoundaryGuard(const FieldGeometry &field, double robotRadius_m, double margin_m)
    : m_limitX(std::max(0.0, field.wallX() - robotRadius_m - margin_m))
    , m_limitY(std::max(0.0, field.wallY() - robotRadius_m - margin_m))
{
}

double FieldBoundaryGuard::limitAxis(double p, double v, double limit, double a)
{
    const double outward = std::copysign(1.0, v);
    if (v == 0.0)
        return v;
    const double room = limit - outward * p; // distance left towards the wall v points at
    const double vMax = room > 0.0 ? std::sqrt(2.0 * a * room) : 0.0;
    return std::abs(v) > vMax ? outward * vMax : v;
}

Eigen::Vector2d FieldBoundaryGuard::limitVelocity(const Eigen::Vector2d &p, const Eigen::Vector2d &v, double a) const
{
    return {limitAxis(p.x(), v.x(), m_limitX, a), limitAxis(p.y(), v.y(), m_limitY, a)};
}

} // namespace ssl::motion
