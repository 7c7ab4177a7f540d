#include "motion/AngleTrajectory.h"

#include <cmath>

namespace ssl::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double AngleTrajectory::wrap(double a)
{
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a <= 0.0)
        a += 2.0 * kPi;
    return a - kPi;
}

AngleTrajectory::AngleTrajectory(double theta0, double omega0, double target, const TrajectoryLimits &L)
    : m_profile(theta0, omega0, theta0 + wrap(target - theta0), L.maxAngularSpeed_radps,
                L.maxAngularAcceleration_radps2, L.maxAngularAcceleration_radps2)
{
}

} // namespace ssl::motion
