#pragma once
// Parameters of one simulated wheel drive (thesis 3.2, 3.3.4).
#include <stdint.h>

namespace ssl::fw {

struct WheelPlantParams
{
    float actuatorGainVPerStep = 0.02f; // K_act = 12 V / 600 steps (eq. 3.19)
    float actuatorTauS = 0.00025f;      // tau_act = 0.25 ms (eq. 3.20)
    float motorGainHzPerV = 45.0f;      // K_m = 540 Hz / 12 V (eq. 3.21)
    float motorTauS = 0.0465f;          // tau_m = 46.5 ms (eq. 3.22)
    // Pure response delay between PWM and actuator (thesis Fig. 3.6 shows
    // 25 ms); 0 = the delay-free model of eqs. 3.20-3.22 [s].
    float deadTimeS = 0.0f;
    // Load: a torque disturbance expressed as the steady-state change of the
    // Hall frequency it causes, added at the motor input [Hz].
    float loadHz = 0.0f;
    uint32_t substepUs = 10;       // integration step [us]
    uint32_t captureHz = 1000000;  // Hall capture counter frequency [Hz]
};

} // namespace ssl::fw
