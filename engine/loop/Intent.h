#pragma once

#include "ai/formation/FormationIntent.h"
#include "core/GameMode.h"
#include "core/Team.h"

#include <Eigen/Core>

#include <optional>
#include <variant>
#include <vector>

namespace ssl::loop {

// What the operator (GUI, CLI) or the referee wants, as plain values the
// engine thread receives through a queued call. Robot intents replace the
// robot's previous task; game intents change what every robot may do.

// Game state: HALT — every robot stops now (motors off by the halt flag);
// STOP — robots keep their tasks but under 1.5 m/s and 0.5 m from the ball
// (SSL rules; goals inside the circle are moved out of it, paths go around);
// Resume — back to normal play.
struct HaltIntent {};
struct StopIntent {};
struct ResumeIntent {};

struct Pose
{
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    std::optional<double> orientation_rad; // unset: keep the heading
};

// Drive to a pose and hold it.
struct GoToIntent
{
    RobotId robot;
    Pose target;
};

// Visit waypoints in a loop (the demo the window opens with).
struct PatrolIntent
{
    RobotId robot;
    std::vector<Pose> waypoints;
};

// Follow a time-parameterised path (formation execution): position at
// time t after the intent starts is the linear interpolation of the samples;
// the last one is held.
struct TrajectoryIntent
{
    RobotId robot;
    std::vector<double> times_s;
    std::vector<Eigen::Vector2d> positions_m;
    std::optional<double> finalOrientation_rad;
};

// Direct velocity in the robot frame (keyboard, gamepad); lapses after
// ManualDriveIntent::kHold_s unless repeated, so a lost key-up cannot run a
// robot into the wall.
struct ManualDriveIntent
{
    static constexpr double kHold_s = 0.3;
    RobotId robot;
    double vx_mps = 0.0;
    double vy_mps = 0.0;
    double omega_radps = 0.0;
};

// No task: the robot gets zero velocity.
struct IdleIntent
{
    RobotId robot;
};

// Formations (ai::FormationIntent, ai::CancelFormationIntent) are planned by
// the engine from the robots' tracked state when it receives them.
using FormationIntent = ai::FormationIntent;
using CancelFormationIntent = ai::CancelFormationIntent;

using Intent = std::variant<HaltIntent, StopIntent, ResumeIntent, GoToIntent, PatrolIntent, TrajectoryIntent,
                            ManualDriveIntent, IdleIntent, FormationIntent, CancelFormationIntent>;

using GameMode = ssl::GameMode;

} // namespace ssl::loop
