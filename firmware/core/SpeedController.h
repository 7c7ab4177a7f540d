#pragma once
// Wheel speed controller: the thesis's incremental PD (eqs. 3.40-3.44)
//
//   CS(k)    = Kp_dis * e(k) + Kd_dis * (e(k) - e(k-1)) / Ts      (3.40)
//   gamma(k) = gamma(k-1) + CS(k)                                  (3.41)
//
// with e = setpoint - measured Hall frequency [Hz] and gamma the PWM duty
// [duty steps, -600..600, sign = direction]. Its z-transform is
// C(z) = Kd_dis/Ts + Kp_dis z/(z-1) (3.45): a discrete PI with proportional
// gain Kd_dis/Ts and integral gain Kp_dis/Ts. The defaults map the thesis's
// continuous design Kp = 2, Ki = 105 (3.3.4): Kd_dis = 2 Ts = 0.004,
// Kp_dis = 105 Ts = 0.21.
//
// Anti wind-up: gamma is clamped to the duty range after every step, so at
// the clamp it is held there and never integrates past it; the first step
// with an error of the other sign leaves the clamp immediately.
#include "firmware/core/ControlTiming.h"

#include <stdint.h>

namespace ssl::fw {

struct SpeedControllerGains
{
    float kpDis = 0.21f;  // [duty steps per Hall Hz]
    float kdDis = 0.004f; // [duty steps x s per Hall Hz]
};

class SpeedController
{
public:
    static constexpr float kDefaultDutyLimit = 600.0f; // thesis 3.2.1

    explicit SpeedController(const SpeedControllerGains& gains = {},
                             float dutyLimit = kDefaultDutyLimit,
                             float periodS = kControlPeriodS);

    // One control period; returns the new duty gamma(k) [duty steps].
    float update(float setpointHz, float measuredHz);
    // gamma = 0 and e(k-1) = 0, as from rest.
    void reset();
    // Takes effect at the next update; gamma is kept (bumpless).
    void setGains(const SpeedControllerGains& gains) { m_gains = gains; }

    const SpeedControllerGains& gains() const { return m_gains; }
    float output() const { return m_gamma; }
    // gamma rounded to the nearest duty step
    int16_t dutySteps() const;
    bool saturated() const { return m_saturated; }

    // Jury stability of the closed loop with the thesis's discrete plant
    // G(z) = 0.036/(z - 0.96) (eq. 3.39). Characteristic polynomial (3.46):
    // z^2 + (-1.96 + 18 (Ts Kp + Kd)) z + 0.96 - 18 Kd. Jury: Kp > 0 and
    // -0.00222 < Kd < 0.10889 - 0.001 Kp. (The thesis, eq. 3.47, prints
    // -0.04 as the lower bound: it forgot to divide 0.04 by 18.)
    static bool gainsStable(const SpeedControllerGains& gains, float periodS = kControlPeriodS);

private:
    SpeedControllerGains m_gains;
    float m_limit;
    float m_periodS;
    float m_gamma = 0.0f;
    float m_previousError = 0.0f;
    bool m_saturated = false;
};

} // namespace ssl::fw
