#pragma once
// hal::MotorPwm on the advanced timers TIM1/TIM8: four wheels and the
// dribbler, each a PWM channel with its complementary output and dead time
// (a half bridge), plus a direction line (thesis 3.2.1: duty out of 600,
// sign = direction). Centre-aligned, so a period is 2 x 600 counts:
// 168 MHz / 7 / 1200 = 20 kHz.
#include "firmware/hal/MotorPwm.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/Gpio.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::stm32 {

struct PwmConfig
{
    uint32_t timerClockHz = 168000000; // APB2 timer clock
    uint32_t pwmHz = 20000;
    uint32_t deadTimeNs = 500;
    PwmChannel wheels[hal::MotorPwm::kWheels];
    PwmChannel dribbler;
};

class AdvancedTimerPwm final : public hal::MotorPwm
{
public:
    static constexpr int16_t kMaxDuty = 600;

    AdvancedTimerPwm(TimRegs& tim1, TimRegs& tim8, GpioBank& gpio) : m_tim1(tim1), m_tim8(tim8), m_gpio(gpio) {}

    void init(const PwmConfig& config);
    void setWheelDuty(size_t wheel, int16_t dutySteps) override;
    void setDribblerDuty(int16_t dutySteps) override;

    uint32_t prescaler() const { return m_psc; }

    // BDTR.DTG for at least deadNs at the timer clock (RM0090 17.4.18):
    // 0xxxxxxx: DTG x t; 10xxxxxx: (64 + x) 2t; 110xxxxx: (32 + x) 8t;
    // 111xxxxx: (32 + x) 16t. Saturates at 1008 t.
    static uint8_t deadTimeGenerator(uint32_t deadNs, uint32_t timerClockHz);
    // Dead time in timer clocks that a DTG value gives.
    static uint32_t deadTimeClocks(uint8_t dtg);

private:
    TimRegs& timer(uint8_t index) { return index == 8 ? m_tim8 : m_tim1; }
    void initTimer(TimRegs& tim, uint8_t dtg);
    void initChannel(const PwmChannel& ch);
    void setDuty(const PwmChannel& ch, int16_t dutySteps);

    TimRegs& m_tim1;
    TimRegs& m_tim8;
    GpioBank& m_gpio;
    PwmConfig m_config;
    uint32_t m_psc = 0;
};

} // namespace ssl::fw::stm32
