#pragma once
// Battery and kicker for a robot without them: a fixed 4S battery voltage
// and a capacitor that charges towards kChargeVolts with a first-order
// time constant and is emptied by a kick. Freestanding.
#include "firmware/hal/Adc.h"
#include "firmware/hal/Kicker.h"

#include <stdint.h>

namespace ssl::fw {

class SimulatedPower final : public hal::Adc, public hal::Kicker
{
public:
    static constexpr float kChargeVolts = 220.0f;
    static constexpr float kChargeTauS = 0.8f;

    void advance(uint32_t us);

    uint16_t batteryMillivolts() override { return m_batteryMillivolts; }
    uint16_t kickerVolts() override { return static_cast<uint16_t>(m_capVolts); }
    void fire(uint16_t pulseUs, bool chip) override;

    void setBatteryMillivolts(uint16_t mv) { m_batteryMillivolts = mv; }
    void setKickerVolts(float v) { m_capVolts = v; }
    uint32_t kicks() const { return m_kicks; }
    uint16_t lastPulseUs() const { return m_lastPulseUs; }
    bool lastChip() const { return m_lastChip; }

private:
    uint16_t m_batteryMillivolts = 16200;
    float m_capVolts = 0.0f;
    uint32_t m_kicks = 0;
    uint16_t m_lastPulseUs = 0;
    bool m_lastChip = false;
};

} // namespace ssl::fw
