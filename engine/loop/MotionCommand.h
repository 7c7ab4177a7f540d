#pragma once

#include "core/Team.h"
#include "loop/Intent.h"
#include "loop/PlanStatus.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::loop {

// Stage 3's output for one robot, in the field frame: what the safety stage
// may still change and the output stage turns into a RobotCommand.
struct MotionCommand
{
    RobotId robot;
    bool halt = false;
    // The velocity the skill chose, field frame. Unset for manual drive and
    // idle robots, whose velocity is robotVelocity_mps (robot frame) as given.
    std::optional<Eigen::Vector2d> fieldVelocity_mps;
    Eigen::Vector2d robotVelocity_mps = Eigen::Vector2d::Zero();
    double omega_radps = 0.0;
    // The heading used for the field → robot rotation (half-way through the cycle).
    double frameHeading_rad = 0.0;
    double kickSpeed_mps = 0.0;
    bool chip = false;
    double dribbler_rpm = 0.0;
    // For the snapshot.
    bool arrived = false;  // the task is done (a patrol never is; a trajectory at its end)
    bool atTarget = false; // on this frame's target, whatever the task
    std::optional<Pose> target;
    std::vector<Eigen::Vector2d> path;
    // The goal lay on another robot or in an area it may not enter: the
    // robot goes as near as it may and the task does not count as arrived.
    bool goalBlocked = false;
    std::optional<PlanStatus> plan; // Planned mode, robots with a goal
};

} // namespace ssl::loop
