#pragma once

#include "core/Team.h"

#include <Eigen/Core>

namespace ssl::sim {

// Ground truth of one object a frame shows: where it really is, and the
// exact pixel of its 3-D centre (the pattern centre on the robot top at the
// robot's height, the ball's centre at its own height) through the full lens
// model — the pixel vision should measure.
struct ObjectTruth
{
    enum class Kind { Robot, Ball };

    Kind kind = Kind::Ball;
    RobotId robot;                    // robots only
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); // field frame
    double height_m = 0.0;            // of the centre above the floor
    double orientation_rad = 0.0;     // robots: front direction from +x
    bool occluded = false;            // centre hidden (by a robot or an occluder)
};

} // namespace ssl::sim
