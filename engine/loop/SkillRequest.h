#pragma once

#include "core/Team.h"
#include "loop/Intent.h"
#include "loop/TaskKind.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::loop {

// Stage 2's output for one robot: what the strategy wants it to do this
// frame, for the skills → motion stage to carry out.
struct SkillRequest
{
    enum class Skill {
        Idle,   // stand still (and, under STOP, leave the ball's circle)
        Halt,   // motors off now
        GoTo,   // drive to `target` (go-to-point / planner)
        Manual  // the operator's robot-frame velocity, as given
    };

    RobotId robot;
    Skill skill = Skill::Idle;
    TaskKind task = TaskKind::Idle; // what the operator or the play asked for
    Pose target;                    // GoTo: where to be now
    std::optional<Pose> shownTarget; // Idle: a goal to show without driving (an untracked go-to robot)
    // GoTo: whether reaching target counts as the task being done (a patrol
    // never ends; a trajectory only at its last sample).
    bool arrivalCounts = true;
    bool avoidBall = false; // GoTo, planned: keep clear of the ball (a skill that must not touch it)
    std::vector<Eigen::Vector2d> pathAhead; // for the field view (patrol waypoints, trajectory samples)
    Eigen::Vector2d manualVelocity_mps = Eigen::Vector2d::Zero(); // Manual: robot frame
    double manualOmega_radps = 0.0;
};

} // namespace ssl::loop
