#pragma once
// Everything a robot's firmware is configured with, in one struct.
#include "firmware/core/CommandFailsafe.h"
#include "firmware/core/HallSpeedEstimator.h"
#include "firmware/core/LoopWatchdog.h"
#include "firmware/core/RobotGeometry.h"
#include "firmware/core/SpeedController.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

struct FirmwareConfig
{
    RobotAddress address;
    RobotGeometry geometry;
    HallConfig hall;
    SpeedControllerGains gains;
    uint32_t failsafeTimeoutMs = CommandFailsafe::kDefaultTimeoutMs;
    uint32_t watchdogTimeoutMs = LoopWatchdog::kDefaultTimeoutMs;
    uint32_t telemetryPeriodMs = 10;
    // Standstill: once all four setpoints have been zero this long, the speed
    // loops are reset and the motors get zero duty. Four speed-controlled
    // wheels on a three-degree-of-freedom body otherwise keep fighting each
    // other through their integrators when stopped (wheels spin against the
    // carpet while the body dithers). 0 disables. [control ticks of 2 ms]
    uint32_t standstillAfterTicks = 25;
    // Telemetry is thinned out while a step test streams its samples, so
    // both fit into a 115200 baud link.
    uint32_t telemetryPeriodDuringStepTestMs = 100;
    // Dribbler: open-loop duty proportional to the commanded rpm.
    uint16_t dribblerMaxRpm = 10000;
    // Kicker: fires only above this capacitor voltage [V] ...
    uint16_t kickerReadyVolts = 180;
    // ... with a solenoid pulse of kickPulseUsPerMmPerS x kick speed [us].
    float kickPulseUsPerMmPerS = 1.0f;
    uint16_t kickMaxPulseUs = 10000;
};

} // namespace ssl::fw
