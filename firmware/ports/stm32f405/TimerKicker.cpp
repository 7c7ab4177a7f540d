#include "firmware/ports/stm32f405/TimerKicker.h"

namespace ssl::fw::stm32 {

void TimerKicker::setChannelMode(uint8_t channel, uint32_t mode)
{
    Reg& ccmr = channel <= 2 ? m_tim.CCMR1 : m_tim.CCMR2;
    const uint32_t shift = (channel == 2 || channel == 4) ? 8u : 0u;
    ccmr = (ccmr & ~(tim::kOcByteMask << shift)) | (mode << shift);
}

void TimerKicker::init(const KickerConfig& config)
{
    m_config = config;
    m_tim.CR1 = 0;
    m_tim.PSC = config.timerClockHz / 1000000u - 1u; // 1 us per count
    setChannelMode(config.kickChannel, tim::kOcModeForcedInactive);
    setChannelMode(config.chipChannel, tim::kOcModeForcedInactive);
    m_tim.CCER = tim::kCcerCcE(config.kickChannel) | tim::kCcerCcE(config.chipChannel);
    configureAlternate(m_gpio, config.kickPin);
    configureAlternate(m_gpio, config.chipPin);
    configureOutput(m_gpio, config.chargeEnable, true);
    m_charging = true;
}

void TimerKicker::fire(uint16_t pulseUs, bool chip)
{
    if (pulseUs == 0 || pulseRunning()) {
        return;
    }
    write(m_gpio, m_config.chargeEnable, false);
    m_charging = false;
    const uint8_t on = chip ? m_config.chipChannel : m_config.kickChannel;
    const uint8_t off = chip ? m_config.kickChannel : m_config.chipChannel;
    setChannelMode(off, tim::kOcModeForcedInactive);
    setChannelMode(on, tim::kOcModePwm2);
    m_tim.CCR[on - 1u] = 1;
    m_tim.ARR = uint32_t(pulseUs) + 1u; // high from count 1 to ARR: pulseUs
    m_tim.EGR = tim::kEgrUg;
    m_tim.SR = 0;
    m_tim.CR1 = tim::kCr1Opm | tim::kCr1Cen; // stops itself at the update event
    ++m_pulses;
}

void TimerKicker::service()
{
    if (!m_charging && !pulseRunning()) {
        setChannelMode(m_config.kickChannel, tim::kOcModeForcedInactive);
        setChannelMode(m_config.chipChannel, tim::kOcModeForcedInactive);
        write(m_gpio, m_config.chargeEnable, true);
        m_charging = true;
    }
}

} // namespace ssl::fw::stm32
