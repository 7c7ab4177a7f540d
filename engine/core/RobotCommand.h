#pragma once

#include "core/Team.h"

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

    static RobotCommand stop(RobotId id)
    {
        RobotCommand c;
        c.robot = id;
        return c;
    }
};

} // namespace ssl
