#pragma once

#include "core/RobotSpec.h"

#include <Eigen/Core>

#include <vector>

namespace ssl::motion {

// Keeps the robots we drive from running into each other or into anyone
// else, one cycle at a time: each commanded field velocity loses the part
// that closes in on a nearby robot faster than the gap allows (the gap would
// reach the minimum separation in `reactionTime`), and gains a sideways part
// so two robots meeting head-on pass each other on the right instead of
// stopping nose to nose. Every driven robot applies it against every other
// robot (reciprocal), so each only has to give way half.
class CollisionGuard
{
public:
    struct Params
    {
        double robotRadius_m = RobotSpec::kSslRadius_m;
        double margin_m = 0.04;       // extra clearance between two robot bodies
        double reactionTime_s = 0.35; // gap / this = the closing speed still allowed
        double sidestepGain = 0.6;    // share of the removed speed turned sideways
    };
    struct Body
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero(); // commanded for driven robots, estimated for others
        bool driven = false;                                    // ours: its velocity may be changed
    };

    explicit CollisionGuard(const Params &params) : m_params(params) {}
    CollisionGuard() : CollisionGuard(Params{}) {}

    // Adjusts the velocities of the driven bodies in place. Returns how many
    // were changed.
    int apply(std::vector<Body> &bodies) const;
    double minimumSeparation() const { return 2.0 * m_params.robotRadius_m + m_params.margin_m; }

private:
    Params m_params;
};

} // namespace ssl::motion
