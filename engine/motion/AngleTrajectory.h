#pragma once

#include "motion/BangBang1D.h"
#include "motion/TrajectoryLimits.h"

namespace ssl::motion {

// The heading's own time-optimal profile (|ω| ≤ maxAngularSpeed,
// |dω/dt| ≤ maxAngularAcceleration) the short way round: the target is
// taken within ±π of the start, so 170° → −170° turns 20°, not 340°.
// angle() is wrapped to (−π, π].
class AngleTrajectory
{
public:
    AngleTrajectory() = default;
    AngleTrajectory(double theta0_rad, double omega0_radps, double target_rad, const TrajectoryLimits &limits);

    double angle(double t_s) const { return wrap(m_profile.position(t_s)); }
    double angularVelocity(double t_s) const { return m_profile.velocity(t_s); }
    double angularAcceleration(double t_s) const { return m_profile.acceleration(t_s); }
    double totalTime() const { return m_profile.totalTime(); }
    // The unwrapped turn from the start (|·| ≤ π plus any overshoot of a moving start).
    const BangBang1D &profile() const { return m_profile; }

    static double wrap(double a_rad);

private:
    BangBang1D m_profile;
};

} // namespace ssl::motion
