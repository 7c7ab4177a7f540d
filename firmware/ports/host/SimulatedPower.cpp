#include "firmware/ports/host/SimulatedPower.h"

namespace ssl::fw {

void SimulatedPower::advance(uint32_t us)
{
    // Forward Euler is plenty for a 0.8 s time constant stepped in ms.
    const float h = static_cast<float>(us) * 1.0e-6f;
    m_capVolts += (kChargeVolts - m_capVolts) * (h / kChargeTauS);
}

void SimulatedPower::fire(uint16_t pulseUs, bool chip)
{
    ++m_kicks;
    m_lastPulseUs = pulseUs;
    m_lastChip = chip;
    m_capVolts = 0.0f;
}

} // namespace ssl::fw
