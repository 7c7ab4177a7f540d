#pragma once

#include "core/Team.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::tracking {

// The tracker's estimate of one robot at TrackedWorld::time_s (field frame).
struct TrackedRobot
{
    RobotId robot;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    double orientation_rad = 0.0;
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double angularVelocity_radps = 0.0;
    double positionStd_m = 0.0;  // √ of the mean position variance: grows while coasting
    double lastSeen_s = 0.0;     // capture time of the last detection used
    bool visible = false;        // updated within TrackerConfig::visibleWithin_s
};

struct TrackedBall
{
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double positionStd_m = 0.0;
    double lastSeen_s = 0.0;
    bool visible = false;
};

struct TrackedWorld
{
    double time_s = 0.0;
    std::vector<TrackedRobot> robots; // sorted by RobotId
    std::optional<TrackedBall> ball;

    const TrackedRobot *robot(RobotId id) const
    {
        for (const auto &r : robots)
            if (r.robot == id)
                return &r;
        return nullptr;
    }
};

} // namespace ssl::tracking
