#pragma once

#include "lti/StateSpace.h"
#include "lti/TimeSeries.h"

namespace ssl::lti {

// Time-domain simulation of the wheel speed loop with what the linear
// analysis leaves out: PWM saturation (thesis 3.2.1) and a pure response
// delay (thesis Fig. 3.6). The plant is advanced exactly (ZOH on a fine grid
// of dt), so between controller samples the output is the true continuous one.
struct LoopSimulationSpec
{
    enum class Controller {
        ContinuousPi, // u = Kp·e + Ki∫e, integrated on the fine grid, clamped with conditional integration
        IncrementalPd // the firmware: every Ts, γ += Kp_dis·e + Kd_dis·(e − e_prev)/Ts, γ clamped
    };

    StateSpace plant;           // continuous; input PWM duty steps, output Hall frequency Hz
    Controller controller = Controller::ContinuousPi;
    double gain1 = 0.0;         // Kp or Kp_dis
    double gain2 = 0.0;         // Ki or Kd_dis
    double ts_s = 0.002;        // controller period (IncrementalPd)
    double reference = 200.0;   // step applied at t = 0, Hz
    double dutyMin = 0.0;       // saturation, duty steps
    double dutyMax = 600.0;
    double delay_s = 0.0;       // pure delay between duty command and plant input
    double duration_s = 0.3;
    double dt_s = 1e-4;         // plant grid; rounded so that Ts is a whole number of steps
};

struct LoopSimulation
{
    TimeSeries output;  // Hz, on the fine grid
    TimeSeries duty;    // commanded duty (before the delay), on the fine grid
    bool saturated = false; // the clamp was active at some time
};

LoopSimulation simulateLoop(const LoopSimulationSpec &spec);

} // namespace ssl::lti
