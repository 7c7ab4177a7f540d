#pragma once

namespace ssl {

// The body of our robots as the station plans for it: one value passed down
// from configuration (EngineConfig::robot) instead of the radius written in
// every module. SSL rules: a robot fits in a 0.18 m diameter, 0.15 m high.
struct RobotSpec
{
    static constexpr double kSslRadius_m = 0.09;

    double radius_m = kSslRadius_m;
    double height_m = 0.15;
    double kickerWidth_m = 0.07;   // flat front where the ball is kicked
    double frontDistance_m = 0.073; // centre to the flat front
};

} // namespace ssl
