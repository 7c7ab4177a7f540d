#pragma once

#include "lti/TransferFunction.h"

namespace ssl::lti {

// One robot wheel's drive as thesis ch. 3 models it, and its speed
// controller gains. Input: PWM duty steps; output: Hall signal frequency (Hz).
//   actuator  G_act(s) = K_act / (τ_act s + 1)   (eq. 3.20; V per duty step)
//   motor     G_mot(s) = K_m / (τ_m s + 1)       (eq. 3.22; Hz per V)
// Defaults are the thesis's own figures; see docs/thesis-errata.md for
// where the thesis's arithmetic with them goes wrong.
struct WheelMotorConfig
{
    double actuatorGain_VPerStep = 0.02;   // 12 V / 600 steps (eq. 3.19)
    double actuatorTau_s = 0.00025;        // pulse width of the speed-controller IC (3.3.4)
    double motorGain_HzPerV = 45.0;        // 540 Hz / 12 V (eq. 3.21)
    double motorTau_s = 0.0465;            // 63 % point of Fig. 3.7
    double responseDelay_s = 0.025;        // dead time at the start of Fig. 3.6
    bool includeActuator = true;           // false: the ideal case of 3.3.1
    double ts_s = 0.002;                   // control period of the firmware
    int pwmSteps = 600;                    // duty resolution and saturation (3.2.1)

    // Continuous PI design (3.3.4: Kp = 2, Ki = 105).
    double kp = 2.0;
    double ki = 105.0;
    // Firmware incremental PD (eqs. 3.40–3.44). Its C(z) = Kd_dis/Ts + Kp_dis·z/(z−1)
    // is the PI above discretised with Kp = Kd_dis/Ts, Ki = Kp_dis/Ts.
    double kpDis = 0.21;
    double kdDis = 0.004;

    double dcGain_HzPerStep() const { return actuatorGain_VPerStep * motorGain_HzPerV; }
    // Duty → Hall Hz, with or without the actuator lag as configured.
    TransferFunction plant() const;
    // The motor alone with the actuator folded into its gain (eq. 3.9).
    TransferFunction firstOrderPlant() const;
    // Same plant (everything but the gains): what a stability region depends on.
    bool samePlant(const WheelMotorConfig &o) const;
    bool operator==(const WheelMotorConfig &o) const;
    bool operator!=(const WheelMotorConfig &o) const { return !(*this == o); }
};

} // namespace ssl::lti
