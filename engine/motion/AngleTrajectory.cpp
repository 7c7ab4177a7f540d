#include "motion/AngleTrajectory.h"

#include "core/Angle.h"

#include <cmath>

namespace ssl::motion {


double AngleTrajectory::wrap(double a)
{
    return wrapAngle(a); // (−π, π]
}

AngleTrajectory::AngleTrajectory(double theta0, double omega0, double target, const TrajectoryLimits &L)
    : m_profile(theta0, omega0, theta0 + wrap(target - theta0), L.maxAngularSpeed_radps,
                L.maxAngularAcceleration_radps2, L.maxAngularAcceleration_radps2)
{
}

} // namespace ssl::motion
