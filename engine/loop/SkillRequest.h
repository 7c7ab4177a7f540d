#pragma once

#include "ai/roles/Role.h"
#include "ai/skills/SkillKind.h"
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
    bool mayEnterDefenseAreas = false; // GoTo, planned: both defense areas are open (the ball placer)
    // avoidBall: the robot's centre keeps at least this far from the ball's
    // (0: the planner's own small circle; a set piece asks for the rule's 0.5 m + radius).
    double ballClearance_m = 0.0;
    std::optional<double> maxSpeed_mps; // GoTo: below the planner's limit (approaching the ball, dribbling)
    // Passed through to the robot (the match AI's kicks and dribbling).
    double kickSpeed_mps = 0.0; // > 0: kick (straight) or chip at this speed
    bool chip = false;
    double dribbler_rpm = 0.0;
    // The match AI's role and skill for this robot (the snapshot shows them; None for the operator's tasks).
    ai::Role role = ai::Role::None;
    ai::SkillKind aiSkill = ai::SkillKind::None;
    std::vector<Eigen::Vector2d> pathAhead; // for the field view (patrol waypoints, trajectory samples)
    Eigen::Vector2d manualVelocity_mps = Eigen::Vector2d::Zero(); // Manual: robot frame
    double manualOmega_radps = 0.0;
};

} // namespace ssl::loop
