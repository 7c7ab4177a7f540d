#pragma once

#include "loop/MotionCommand.h"
#include "loop/SkillRequest.h"
#include "loop/World.h"
#include "motion/BallKeepOut.h"
#include "motion/GoToPoint.h"
#include "motion/MotionLimits.h"

#include <map>
#include <optional>
#include <vector>

namespace ssl::loop {

// Stage 3, skills → motion: each robot's request becomes a field-frame
// velocity. Today a go-to is the go-to-point controller (thesis 5.1 with
// braking and acceleration limits); under STOP, goals inside the circle
// around the ball are projected out of it and paths go round it (the
// circle's side is latched when STOP meets a task, so the goal does not
// follow every nudge of the robot).
class MotionStage
{
public:
    struct Input
    {
        const World *world = nullptr;
        const std::vector<SkillRequest> *requests = nullptr;
        motion::MotionLimits limits;                 // already capped for STOP
        const motion::BallKeepOut *keepOut = nullptr; // STOP with the ball tracked
    };

    std::vector<MotionCommand> step(const Input &input);
    // What the safety stage finally sent: the controllers continue from it.
    void commit(const std::vector<MotionCommand> &sent);
    // A new goal for this robot (a new task or a robot placed by hand).
    void retarget(RobotId robot);
    // After a HALT or a robot placed by hand the velocity restarts from zero.
    void resetMotion(RobotId robot);
    void resetAll();
    void clear() { m_robots.clear(); }

private:
    struct RobotMotion
    {
        motion::GoToPoint controller;
        std::optional<Eigen::Vector2d> stopSide; // under STOP: robot − ball when the task met the circle
    };

    MotionCommand driveTo(RobotMotion &m, const SkillRequest &request, const tracking::TrackedRobot &state,
                          const Pose &target, double dt_s, const motion::MotionLimits &limits,
                          const motion::BallKeepOut *keepOut);

    std::map<RobotId, RobotMotion> m_robots;
};

} // namespace ssl::loop
