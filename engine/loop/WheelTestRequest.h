#pragma once

#include "core/Team.h"

#include <QMetaType>

#include <optional>
#include <variant>
#include <vector>

namespace ssl::loop {

// What the operator asks of the wheel workflow (thesis ch. 3), as plain
// values the engine thread receives through a queued call
// (Engine::wheelTest). Answers come back as WheelTestReport.

// A step on one wheel of a lifted robot, its Hall frequency sampled every
// 1 ms and streamed back. Open loop: a duty step (identification, Fig. 3.6).
// Closed loop (setpoint_hz set): a speed-setpoint step through the robot's
// speed controller with the gains it has (verification, Figs. 3.14/3.16).
struct WheelStepRequest
{
    static constexpr double kDefaultDuration_s = 0.3;
    RobotId robot;
    int wheel = 0;               // 0–3
    int dutySteps = 300;         // open loop: −600…600, not 0 [PWM duty steps]
    std::optional<double> setpoint_hz; // closed loop: the step [Hall Hz], |·| ≤ 540
    double duration_s = kDefaultDuration_s; // 0.001–1 s (one sample per ms)
    bool robotLifted = false;    // the operator confirmed the wheels are off the ground
};

// New speed-controller gains (thesis eqs. 3.40–3.44) for one robot or all
// that report (robots empty).
struct WheelGainsRequest
{
    std::vector<RobotId> robots;
    double kpDis = 0.21;  // [duty steps per Hall Hz]
    double kdDis = 0.004; // [duty steps × s per Hall Hz]
};

// Stop the running step test (the robot gets a halt, its wheel stops).
struct WheelTestAbort {};

using WheelRequest = std::variant<WheelStepRequest, WheelGainsRequest, WheelTestAbort>;

} // namespace ssl::loop

Q_DECLARE_METATYPE(ssl::loop::WheelRequest)
