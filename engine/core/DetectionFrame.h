#pragma once

#include "core/Team.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ssl {

// What one camera saw in one frame, shaped like the league's SSL-Vision
// detection frame but in field metres and seconds. Produced by the vision
// pipeline, the SSL-Vision receiver, log replay and the simulator.
struct BallDetection
{
    double confidence = 1.0;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    double height_m = 0.0;  // assumed/estimated height of the centre
    double area_px = 0.0;
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

struct RobotDetection
{
    RobotId robot;
    double confidence = 1.0;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    double orientation_rad = 0.0;
    bool hasOrientation = true;
    double height_m = 0.15;
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

struct DetectionFrame
{
    std::uint32_t frameNumber = 0;
    int cameraId = 0;
    double captureTime_s = 0.0; // when the image was exposed
    double sentTime_s = 0.0;    // when the detections left the vision stage
    std::vector<BallDetection> balls;
    std::vector<RobotDetection> robots;
};

} // namespace ssl
