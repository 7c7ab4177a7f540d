#pragma once

#include "loop/MotionCommand.h"
#include "loop/MotionMode.h"
#include "loop/PlannedDrive.h"
#include "loop/SkillRequest.h"
#include "loop/World.h"
#include "motion/BallKeepOut.h"
#include "motion/GoToPoint.h"
#include "motion/MotionLimits.h"
#include "motion/TrajectoryLimits.h"

#include <map>
#include <optional>
#include <vector>

namespace ssl::loop {

// Stage 3, skills → motion: each robot's request becomes a field-frame
// velocity. A go-to is, by MotionMode:
//  - Planned: a time-optimal trajectory around everything it must avoid,
//    replanned every frame (PlannedDrive); the command is the plan's
//    velocity at the lookahead. The last centimetres of an approach are
//    the go-to-point controller's (its arrival hysteresis and its floor
//    above the Hall sensors' dead band), with the planner's limits.
//  - Thesis: the go-to-point controller (thesis 5.1 with braking and
//    acceleration limits); under STOP, goals inside the circle around the
//    ball are projected out of it and paths go round it (the circle's side
//    is latched when STOP meets a task, so the goal does not follow every
//    nudge of the robot); a goal on another robot is moved out of it.
class MotionStage
{
public:
    struct Input
    {
        const World *world = nullptr;
        const std::vector<SkillRequest> *requests = nullptr;
        motion::MotionLimits limits;                 // already capped for STOP
        const motion::BallKeepOut *keepOut = nullptr; // STOP with the ball tracked
        MotionMode mode = MotionMode::Planned;
        // Planned: each robot's limits (robotLimits, else trajectoryLimits),
        // capped by the stage under STOP (TrajectoryLimits::forStop).
        motion::TrajectoryLimits trajectoryLimits;
        const std::map<RobotId, motion::TrajectoryLimits> *robotLimits = nullptr;
        std::optional<int> goalieId;
        double lookahead_s = 0.0;
    };
    // Within this distance of its goal a planned robot finishes with the
    // go-to-point controller (unless the planner must brake).
    static constexpr double kFinalApproach_m = 0.12;

    std::vector<MotionCommand> step(const Input &input);
    // What the safety stage finally sent: the controllers continue from it.
    void commit(const std::vector<MotionCommand> &sent);
    // A new goal for this robot (a new task or a robot placed by hand).
    void retarget(RobotId robot);
    // After a HALT or a robot placed by hand the velocity restarts from zero.
    void resetMotion(RobotId robot);
    void resetAll();
    // The planner's obstacles and checks (forgets every robot's plan).
    void setPlannedConfig(const PlannedDrive::Config &config) { m_planned = PlannedDrive(config); }
    void clear()
    {
        m_robots.clear();
        m_planned.clear();
    }

private:
    struct RobotMotion
    {
        motion::GoToPoint controller;
        std::optional<Eigen::Vector2d> stopSide; // under STOP: robot − ball when the task met the circle
        std::optional<double> heldHeading;       // planned, a goal without a heading: the one it had when given
        std::optional<Eigen::Vector2d> freeGoal; // thesis: the point chosen beside a robot standing on the goal
    };

    MotionCommand driveTo(RobotMotion &m, const World &world, const SkillRequest &request, const tracking::TrackedRobot &state,
                          const Pose &target, double dt_s, const motion::MotionLimits &limits,
                          const motion::BallKeepOut *keepOut);
    MotionCommand followPlan(RobotMotion &m, const SkillRequest &request, const tracking::TrackedRobot &state,
                             const PlannedDrive::Result &result, const Input &in);
    motion::TrajectoryLimits limitsFor(RobotId robot, const Input &in) const;
    // Thesis mode: a goal on another tracked robot, moved out of it (true when moved).
    static bool moveOffRobots(const World &world, RobotId self, const Eigen::Vector2d &from_m, Eigen::Vector2d &goal_m,
                              std::optional<Eigen::Vector2d> &latched);

    std::map<RobotId, RobotMotion> m_robots;
    PlannedDrive m_planned;
};

} // namespace ssl::loop
