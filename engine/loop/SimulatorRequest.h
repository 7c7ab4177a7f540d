#pragma once

#include "core/Team.h"

#include <Eigen/Core>

#include <variant>

namespace ssl::loop {

// The window's simulator controls as values (Engine::simulator), applied to
// whichever SimulatorControl the engine has.
struct SimPause { bool paused = true; };
struct SimStep {};
struct SimSpeed { double factor = 1.0; };
struct SimPlaceRobot { RobotId robot; Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); double orientation_rad = 0.0; };
struct SimPlaceBall { Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero(); };
struct SimReset {};

using SimulatorRequest = std::variant<SimPause, SimStep, SimSpeed, SimPlaceRobot, SimPlaceBall, SimReset>;

} // namespace ssl::loop
