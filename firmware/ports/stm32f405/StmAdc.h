#pragma once
// hal::Adc on ADC1: battery and kicker capacitor through resistor dividers.
// Non-blocking: service() (every control tick) reads the conversion started
// by the previous call (12 bit, 84 + 12 ADC cycles at 21 MHz = 4.6 us, far
// less than a tick), then starts the other channel. The getters return the
// last results, scaled.
//
// QEMU 7.2 (hw/adc/stm32f2xx_adc.c) never sets EOC and returns a ramp (+7
// per DR read) while SWSTART is set; service() reads DR anyway and counts the
// missing EOC (eocMissing()).
#include "firmware/hal/Adc.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

struct AdcChannelScale
{
    uint8_t channel = 0;
    // volts at the pin = raw / 4095 x vref; at the source x (top + bottom) / bottom
    uint32_t dividerTopOhm = 100000;
    uint32_t dividerBottomOhm = 10000;
};

struct AdcConfig
{
    uint32_t vrefMillivolts = 3300;
    AdcChannelScale battery;
    AdcChannelScale kicker;
};

class StmAdc final : public hal::Adc
{
public:
    StmAdc(AdcRegs& adc, Reg& commonCcr) : m_adc(adc), m_ccr(commonCcr) {}

    void init(const AdcConfig& config);
    void service();

    uint16_t batteryMillivolts() override { return m_batteryMv; }
    uint16_t kickerVolts() override { return m_kickerV; }

    uint16_t rawBattery() const { return m_raw[0]; }
    uint16_t rawKicker() const { return m_raw[1]; }
    uint32_t eocMissing() const { return m_eocMissing; }
    uint32_t conversions() const { return m_conversions; }

    static uint32_t toMillivolts(uint16_t raw, uint32_t vrefMv, const AdcChannelScale& s)
    {
        return uint32_t(uint64_t(raw) * vrefMv * (s.dividerTopOhm + s.dividerBottomOhm)
                        / (4095ull * s.dividerBottomOhm));
    }

private:
    void startConversion(uint8_t channel);

    AdcRegs& m_adc;
    Reg& m_ccr;
    AdcConfig m_config;
    uint8_t m_current = 0; // 0 battery, 1 kicker
    bool m_started = false;
    uint16_t m_raw[2] = {0, 0};
    uint16_t m_batteryMv = 0;
    uint16_t m_kickerV = 0;
    uint32_t m_eocMissing = 0;
    uint32_t m_conversions = 0;
};

} // namespace ssl::fw::stm32
