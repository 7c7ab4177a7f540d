#pragma once

#include "core/Team.h"

#include "firmware/protocol/Telemetry.h"

namespace ssl {

// One telemetry report from a robot, as the firmware sent it, with when and
// over which link the station received it.
struct RobotTelemetry
{
    RobotId robot;
    double receivedAt_s = 0.0;
    fw::Telemetry report; // wheel speeds, duties, battery, flags … (units in protocol/Telemetry.h)

    bool failsafe() const { return (report.status & fw::kStatusFailsafe) != 0; }
    bool hallFault() const { return (report.status & fw::kStatusHallFault) != 0; }
};

} // namespace ssl
