#pragma once

#include "core/Team.h"

#include <array>
#include <optional>

namespace ssl {

// What the station asks one robot to do, in SI units and the robot's own
// frame (x forward, y left): the output of the AI, the input of every
// CommandSink (radio, grSim, simulator).
struct RobotCommand
{
    RobotId robot;
    double vx_mps = 0.0;
    double vy_mps = 0.0;
    double omega_radps = 0.0;
    double kickSpeed_mps = 0.0; // 0: no kick
    bool chip = false;
    double dribbler_rpm = 0.0;
    bool halt = false;          // stop the motors now
    // Set for robots driven in the thesis's mode (the station mixes with κ,
    // thesis eq. 5.29): motor shaft speed per wheel [rpm]; vx/vy/ω are then
    // informational only. Unset: the robot mixes on board.
    std::optional<std::array<double, 4>> wheelRpm;

    static RobotCommand stop(RobotId id)
    {
        RobotCommand c;
        c.robot = id;
        return c;
    }
};

} // namespace ssl
