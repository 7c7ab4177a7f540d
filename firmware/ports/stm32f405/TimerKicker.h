#pragma once
// hal::Kicker: the charger is switched by a GPIO (enable line of the flyback
// charger IC); a kick is one pulse of a general-purpose timer in one-pulse
// mode at 1 us resolution on the kick or the chip channel (PWM mode 2: low
// until CCR = 1, high until ARR). The charger is paused during the pulse and
// re-enabled by service() once the timer has stopped itself.
#include "firmware/hal/Kicker.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/Gpio.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

struct KickerConfig
{
    uint32_t timerClockHz = 84000000;
    uint8_t kickChannel = 1; // 1..4 of the pulse timer
    uint8_t chipChannel = 2;
    AfPin kickPin;
    AfPin chipPin;
    GpioPin chargeEnable;
};

class TimerKicker final : public hal::Kicker
{
public:
    TimerKicker(TimRegs& tim, GpioBank& gpio) : m_tim(tim), m_gpio(gpio) {}

    void init(const KickerConfig& config);
    void fire(uint16_t pulseUs, bool chip) override;
    // From the main loop.
    void service();

    bool pulseRunning() const { return (m_tim.CR1 & tim::kCr1Cen) != 0; }
    bool charging() const { return m_charging; }
    uint32_t pulses() const { return m_pulses; }

private:
    void setChannelMode(uint8_t channel, uint32_t mode);

    TimRegs& m_tim;
    GpioBank& m_gpio;
    KickerConfig m_config;
    bool m_charging = false;
    uint32_t m_pulses = 0;
};

} // namespace ssl::fw::stm32
