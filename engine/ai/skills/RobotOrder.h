#pragma once

#include "ai/roles/Role.h"
#include "ai/skills/SkillKind.h"
#include "core/Team.h"

#include <Eigen/Core>

#include <optional>

namespace ssl::ai {

// What a skill asks of one robot this frame, for the motion stage: a goal
// the planner drives to (or stand / halt), what to keep clear of, and the
// kicker and dribbler. loop::StrategyStage turns it into a SkillRequest.
struct RobotOrder
{
    enum class Motion { Stand, GoTo, Halt };

    RobotId robot;
    Motion motion = Motion::Stand;
    Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
    std::optional<double> heading_rad;
    // Keep the robot's centre at least this far from the ball while driving
    // (0: the ball is not an obstacle — the skill means to touch it).
    double ballClearance_m = 0.0;
    std::optional<double> maxSpeed_mps; // slower than the planner's limit (approach, dribbling)
    double kickSpeed_mps = 0.0;         // > 0: kick now (the firmware fires once per arming)
    bool chip = false;
    double dribbler_rpm = 0.0;
    // The goal is held, not reached (a goalie tracking the ball never "arrives").
    bool arrivalCounts = true;
    // Both defense areas are open to it (the ball placer: the rules allow
    // entering them during ball placement).
    bool mayEnterDefenseAreas = false;
    Role role = Role::None;
    SkillKind skill = SkillKind::None;

    static RobotOrder stand(RobotId id, SkillKind skill = SkillKind::Stand)
    {
        RobotOrder o;
        o.robot = id;
        o.skill = skill;
        return o;
    }
};

} // namespace ssl::ai
