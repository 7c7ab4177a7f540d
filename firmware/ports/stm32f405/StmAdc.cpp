#include "firmware/ports/stm32f405/StmAdc.h"

namespace ssl::fw::stm32 {

namespace {
void setSampleTime(AdcRegs& adc, uint8_t channel, uint32_t code)
{
    if (channel < 10) {
        const uint32_t shift = 3u * channel;
        adc.SMPR2 = (adc.SMPR2 & ~(7u << shift)) | (code << shift);
    } else {
        const uint32_t shift = 3u * (channel - 10u);
        adc.SMPR1 = (adc.SMPR1 & ~(7u << shift)) | (code << shift);
    }
}
} // namespace

void StmAdc::init(const AdcConfig& config)
{
    m_config = config;
    m_ccr = adc::kCcrAdcpreDiv4; // 84 MHz APB2 / 4 = 21 MHz (max 36)
    m_adc.CR1 = 0;               // 12 bit, no scan
    m_adc.SQR1 = 0;              // one conversion per sequence
    setSampleTime(m_adc, config.battery.channel, adc::kSmp84Cycles);
    setSampleTime(m_adc, config.kicker.channel, adc::kSmp84Cycles);
    m_adc.CR2 = adc::kCr2Adon;
    m_current = 0;
    m_started = false;
    startConversion(m_config.battery.channel);
}

void StmAdc::startConversion(uint8_t channel)
{
    m_adc.SQR3 = channel;
    m_adc.CR2 = adc::kCr2Adon | adc::kCr2Swstart;
    m_started = true;
}

void StmAdc::service()
{
    if (!m_started) {
        return;
    }
    if ((m_adc.SR & adc::kSrEoc) == 0) {
        ++m_eocMissing;
    }
    const uint16_t raw = uint16_t(m_adc.DR & 0xFFFu); // also clears EOC
    ++m_conversions;
    m_raw[m_current] = raw;
    if (m_current == 0) {
        const uint32_t mv = toMillivolts(raw, m_config.vrefMillivolts, m_config.battery);
        m_batteryMv = uint16_t(mv > 0xFFFFu ? 0xFFFFu : mv);
        m_current = 1;
        startConversion(m_config.kicker.channel);
    } else {
        const uint32_t v = toMillivolts(raw, m_config.vrefMillivolts, m_config.kicker) / 1000u;
        m_kickerV = uint16_t(v);
        m_current = 0;
        startConversion(m_config.battery.channel);
    }
}

} // namespace ssl::fw::stm32
