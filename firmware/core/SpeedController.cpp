#include "firmware/core/SpeedController.h"

namespace ssl::fw {

SpeedController::SpeedController(const SpeedControllerGains& gains, float dutyLimit, float periodS)
    : m_gains(gains), m_limit(dutyLimit), m_periodS(periodS)
{
}

float SpeedController::update(float setpointHz, float measuredHz)
{
    const float error = setpointHz - measuredHz;
    const float cs = m_gains.kpDis * error + m_gains.kdDis * (error - m_previousError) / m_periodS; // eq. 3.40
    m_previousError = error;
    float gamma = m_gamma + cs; // eq. 3.41
    m_saturated = false;
    if (gamma > m_limit) {
        gamma = m_limit;
        m_saturated = true;
    } else if (gamma < -m_limit) {
        gamma = -m_limit;
        m_saturated = true;
    }
    m_gamma = gamma;
    return m_gamma;
}

void SpeedController::reset()
{
    m_gamma = 0.0f;
    m_previousError = 0.0f;
    m_saturated = false;
}

int16_t SpeedController::dutySteps() const
{
    const float rounded = m_gamma >= 0.0f ? m_gamma + 0.5f : m_gamma - 0.5f;
    return static_cast<int16_t>(rounded);
}

bool SpeedController::gainsStable(const SpeedControllerGains& gains, float periodS)
{
    // Plant pole and gain of eq. 3.39, 0.036 / Ts = 18 per second of Ts.
    constexpr float kPlantPole = 0.96f;
    constexpr float kPlantGain = 0.036f;
    const float b = kPlantGain / periodS; // 18 at Ts = 2 ms
    const float a1 = -(1.0f + kPlantPole) + b * (periodS * gains.kpDis + gains.kdDis);
    const float a0 = kPlantPole - b * gains.kdDis;
    // Jury for z^2 + a1 z + a0: |a0| < 1, P(1) > 0, P(-1) > 0.
    const bool ok = (a0 < 1.0f) && (a0 > -1.0f) && (1.0f + a1 + a0 > 0.0f) && (1.0f - a1 + a0 > 0.0f);
    return ok;
}

} // namespace ssl::fw
