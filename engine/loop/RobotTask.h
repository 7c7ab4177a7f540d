#pragma once

#include "motion/BallKeepOut.h"
#include "motion/GoToPoint.h"
#include "core/RobotCommand.h"
#include "loop/Intent.h"
#include "tracking/TrackedWorld.h"

#include <QString>

#include <optional>
#include <variant>
#include <vector>

namespace ssl::loop {

// The task one robot is carrying out and the controller state it needs:
// go to a pose, patrol waypoints, follow a trajectory, manual drive or idle.
// step() turns the robot's predicted state into this cycle's command.
class RobotTask
{
public:
    struct Output
    {
        RobotCommand command;
        bool arrived = false;
        std::optional<Pose> target;
        std::vector<Eigen::Vector2d> path;
        // Set when the AI chose the velocity (not manual/idle): the field-frame
        // velocity and the heading used to rotate it into the robot frame, so
        // the collision guard can change it afterwards.
        std::optional<Eigen::Vector2d> fieldVelocity_mps;
        double frameHeading_rad = 0.0;
    };

    explicit RobotTask(RobotId robot) : m_robot(robot) { m_command.robot = robot; }

    void assign(const GoToIntent &intent, double now_s);
    void assign(const PatrolIntent &intent, double now_s);
    void assign(const TrajectoryIntent &intent, double now_s);
    void assign(const ManualDriveIntent &intent, double now_s);
    void assign(const IdleIntent &intent, double now_s);

    // predicted: the robot at the moment the command takes effect (nullptr
    // when it is not tracked: it is then told to stand still).
    // keepOut (STOP with the ball tracked): goals inside the circle around
    // the ball are projected out of it, paths go around it, a robot inside
    // drives out — an idle one too; manual drive keeps the operator's
    // velocity minus what would carry the robot into the circle. The task's
    // own goals are kept, so after STOP they are reached unchanged.
    Output step(const tracking::TrackedRobot *predicted, double now_s, double dt_s,
                const motion::MotionLimits &limits, const motion::BallKeepOut *keepOut = nullptr);
    // After a HALT the commanded velocity restarts from zero.
    void resetMotion() { m_controller.reset(); }
    // The collision guard changed this cycle's velocity: rewrite the command
    // and let the controller continue from what was really sent.
    void overrideVelocity(Output &output, const Eigen::Vector2d &fieldVelocity_mps);

    QString name() const;
    RobotId robot() const { return m_robot; }

private:
    struct Idle {};
    struct GoTo { Pose target; };
    struct Patrol { std::vector<Pose> waypoints; size_t next = 0; double dwellUntil_s = -1.0; };
    struct Trajectory { TrajectoryIntent path; double start_s = 0.0; };
    struct Manual { ManualDriveIntent drive; double until_s = 0.0; };

    Output driveTo(const tracking::TrackedRobot &state, const Pose &target, double dt_s,
                   const motion::MotionLimits &limits, const motion::BallKeepOut *keepOut);

    RobotId m_robot;
    std::variant<Idle, GoTo, Patrol, Trajectory, Manual> m_task;
    motion::GoToPoint m_controller;
    std::optional<Eigen::Vector2d> m_stopSide; // under STOP: robot − ball when the task met the keep-out circle
    RobotCommand m_command;
};

} // namespace ssl::loop
