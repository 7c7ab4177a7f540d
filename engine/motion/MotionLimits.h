#pragma once

namespace ssl::motion {

// What the go-to-point controller may ask of a robot. Defaults suit an SSL
// robot on carpet (thesis 1.2.1: about 3 m/s and 10 m/s² at the limit); the
// deceleration is kept below the acceleration so a robot stops on its target
// even when the tyres slip a little.
struct MotionLimits
{
    double maxSpeed_mps = 2.0;
    double maxAcceleration_mps2 = 3.0;
    double maxDeceleration_mps2 = 2.0;
    double maxAngularSpeed_radps = 6.0;
    double maxAngularAcceleration_radps2 = 15.0;
    double positionTolerance_m = 0.005; // "arrived" inside this distance …
    double angleTolerance_rad = 0.0175; // … and this heading error (1°)
    // Below this distance the speed falls linearly to zero instead of along
    // the √(2ad) braking curve, whose slope is infinite at the target.
    double linearZone_m = 0.04;
    double linearZone_rad = 0.25;
    // Until arrived, never ask for less than this: slower wheels turn below
    // the Hall sensors' speed floor (5.6 Hz ≈ 0.04 m/s at the rim), where the
    // firmware's speed loop cannot see them move and the robot stalls a few
    // millimetres or degrees short.
    double minSpeed_mps = 0.05;
    double minAngularSpeed_radps = 0.5;
};

} // namespace ssl::motion
