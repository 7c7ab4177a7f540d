#pragma once

#include "core/FieldSide.h"
#include "core/RobotSpec.h"
#include "core/Team.h"
#include "loop/MotionMode.h"
#include "loop/PlannedDrive.h"
#include "loop/Playbook.h"
#include "loop/SafetyStage.h"
#include "motion/MotionLimits.h"
#include "motion/TrajectoryLimits.h"
#include "tracking/TrackerConfig.h"

#include <map>
#include <set>

namespace ssl::loop {

struct EngineConfig
{
    // The team the station plays: only its robots get tasks and commands;
    // the other team is tracked and treated as obstacles.
    Team ourTeam = Team::Blue;
    // Our goal's half until the referee says (blue_team_on_positive_half).
    FieldSide ourSide = FieldSide::Negative;
    // Our robots' body (radius for the keep-out, the guard and the boundary).
    RobotSpec robot;
    tracking::TrackerConfig tracker;
    // How go-to goals are driven (planned trajectories, or the thesis's go-to-point).
    MotionMode motionMode = MotionMode::Planned;
    // Who plays when the operator has not tasked a robot (see Playbook).
    Playbook playbook = Playbook::Operator;
    // Go-to-point's limits and both modes' arrival tolerances.
    motion::MotionLimits limits;
    // The planner's limits, for every robot of ours without its own entry.
    motion::TrajectoryLimits trajectoryLimits;
    std::map<RobotId, motion::TrajectoryLimits> robotLimits;
    // Our goalie until the referee names one (it may enter our defense area).
    int goalieId = 0;
    // A planned robot is told the plan's velocity this far ahead of the
    // predicted state, so its speed loop is already on the way when the
    // plan asks for a change (about the speed loop's response, robotResponse_s:
    // 0.05 s gave the least overshoot, < 10 mm, on the simulated robots).
    double planLookahead_s = 0.05;
    // The planner's obstacles, margins and checks (planned mode).
    PlannedDrive::Config plannedDrive;
    // The safety stage's guard and avoidance settings.
    SafetyStage::Config safety;
    // SSL rules: under STOP no robot may exceed 1.5 m/s.
    double stopSpeed_mps = 1.5;
    // … and every robot at least this far from the ball (its body: the centre
    // keeps robotRadius_m + stopBallMargin_m more; see motion::BallKeepOut).
    double stopBallDistance_m = 0.5;
    double stopBallMargin_m = 0.05; // tracking error, latency, firmware overshoot
    // Time from a command leaving the sink to the wheels acting on it (radio
    // one way + firmware period), added to the measured capture→send latency
    // to get the prediction horizon.
    double commandDelay_s = 0.006;
    // Velocity time constant of our robots (speed loop + body), used to
    // predict them across the latency with the commands already sent.
    double robotResponse_s = 0.05;
    // Robots driven in the thesis's mode: the station mixes to wheel speeds
    // (thesis eq. 5.29) instead of sending robot-frame velocities.
    std::set<RobotId> wheelSpeedRobots;
    // Ball positions kept for the field view's trail.
    int ballTrailLength = 120;
};

} // namespace ssl::loop
