#pragma once

#include "core/RobotSpec.h"

#include "core/Team.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::sim {

// The simulated world as it really is at one instant (field frame, SI units):
// what the synthetic camera renders and what accuracy is measured against.
struct RobotTruth
{
    RobotId robot;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); // centre, on the floor
    double orientation_rad = 0.0;                         // front direction, from +x
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double angularVelocity_radps = 0.0;
    double radius_m = RobotSpec::kSslRadius_m;
    double height_m = 0.15; // the pattern is on top, at this height
};

struct BallTruth
{
    Eigen::Vector3d position_m = Eigen::Vector3d(0.0, 0.0, 0.0215); // centre (radius above the floor when rolling)
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
    double radius_m = 0.0215;
};

struct WorldTruth
{
    double time_s = 0.0;
    std::vector<RobotTruth> robots;
    std::optional<BallTruth> ball;
};

} // namespace ssl::sim
