#pragma once

#include <algorithm>

namespace ssl::motion {

// What a planned trajectory may ask of one robot (a value type, one per
// robot, from configuration). Speeding up is limited by the drive's
// acceleration, slowing down by the (harder) braking deceleration; in the
// plane the speed never exceeds maxSpeed_mps and the acceleration never
// exceeds maxDeceleration_mps2 (its tangential part never maxAcceleration_mps2).
struct TrajectoryLimits
{
    // The SSL rule during STOP: at most 1.5 m/s; we keep 0.2 m/s of margin.
    static constexpr double kStopSpeedLimit_mps = 1.5;
    static constexpr double kStopSpeedMargin_mps = 0.2;

    double maxSpeed_mps = 3.0;
    double maxAcceleration_mps2 = 4.0;
    double maxDeceleration_mps2 = 5.0;
    double maxAngularSpeed_radps = 10.0;
    double maxAngularAcceleration_radps2 = 30.0;

    // The same limits with the speed capped .
    TrajectoryLimits capped(double speedCap_mps) const
    {
        TrajectoryLimits l = *this;
        l.maxSpeed_mps = std::min(maxSpeed_mps, speedCap_mps);
        return l;
    }
    // The same limits under STOP: 1.5 − 0.2 = 1.3 m/s.
    TrajectoryLimits forStop() const { return capped(kStopSpeedLimit_mps - kStopSpeedMargin_mps); }
    bool valid() const
    {
        return maxSpeed_mps > 0.0 && maxAcceleration_mps2 > 0.0 && maxDeceleration_mps2 > 0.0 &&
               maxAngularSpeed_radps > 0.0 && maxAngularAcceleration_radps2 > 0.0;
    }
};

} // namespace ssl::motion
