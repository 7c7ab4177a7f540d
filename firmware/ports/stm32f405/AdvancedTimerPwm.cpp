#include "firmware/ports/stm32f405/AdvancedTimerPwm.h"

namespace ssl::fw::stm32 {

uint8_t AdvancedTimerPwm::deadTimeGenerator(uint32_t deadNs, uint32_t timerClockHz)
{
    // clocks, rounded up so the dead time is never shorter than asked
    const uint64_t t = (uint64_t(deadNs) * timerClockHz + 999999999ull) / 1000000000ull;
    if (t <= 127) {
        return uint8_t(t);
    }
    if (t <= 254) {
        return uint8_t(0x80u | uint32_t((t + 1) / 2 - 64));
    }
    if (t <= 504) {
        return uint8_t(0xC0u | uint32_t((t + 7) / 8 - 32));
    }
    if (t <= 1008) {
        return uint8_t(0xE0u | uint32_t((t + 15) / 16 - 32));
    }
    return 0xFFu;
}

uint32_t AdvancedTimerPwm::deadTimeClocks(uint8_t dtg)
{
    if ((dtg & 0x80u) == 0) {
        return dtg;
    }
    if ((dtg & 0xC0u) == 0x80u) {
        return (64u + (dtg & 0x3Fu)) * 2u;
    }
    if ((dtg & 0xE0u) == 0xC0u) {
        return (32u + (dtg & 0x1Fu)) * 8u;
    }
    return (32u + (dtg & 0x1Fu)) * 16u;
}

void AdvancedTimerPwm::initTimer(TimRegs& tim, uint8_t dtg)
{
    tim.CR1 = 0;
    tim.PSC = m_psc;
    tim.ARR = uint32_t(kMaxDuty);
    tim.RCR = 0;
    tim.CCR[0] = tim.CCR[1] = tim.CCR[2] = tim.CCR[3] = 0;
    // Main output on, idle/off states driven (OSSR/OSSI), dead time.
    tim.BDTR = tim::kBdtrMoe | tim::kBdtrOssr | tim::kBdtrOssi | dtg;
    tim.EGR = tim::kEgrUg; // load PSC/ARR/CCR now
    tim.CR1 = tim::kCr1CmsCenter1 | tim::kCr1Arpe | tim::kCr1Cen;
}

void AdvancedTimerPwm::initChannel(const PwmChannel& ch)
{
    TimRegs& tim = timer(ch.timer);
    const uint32_t c = ch.channel; // 1..4
    Reg& ccmr = c <= 2 ? tim.CCMR1 : tim.CCMR2;
    const uint32_t shift = (c == 2 || c == 4) ? 8u : 0u;
    ccmr = (ccmr & ~(tim::kOcByteMask << shift)) | ((tim::kOcModePwm1 | tim::kOcPreload) << shift);
    tim.CCER = tim.CCER | tim::kCcerCcE(c) | (c <= 3 ? tim::kCcerCcNE(c) : 0u);
    configureAlternate(m_gpio, ch.out);
    if (c <= 3) {
        configureAlternate(m_gpio, ch.outN);
    }
    configureOutput(m_gpio, ch.direction, false);
}

void AdvancedTimerPwm::init(const PwmConfig& config)
{
    m_config = config;
    // centre-aligned: f_pwm = f_tim / (PSC + 1) / (2 ARR)
    const uint32_t div = config.timerClockHz / (config.pwmHz * 2u * uint32_t(kMaxDuty));
    m_psc = div == 0 ? 0 : div - 1;
    const uint8_t dtg = deadTimeGenerator(config.deadTimeNs, config.timerClockHz); // dead time runs at t_DTS = 1/f_tim
    initTimer(m_tim1, dtg);
    initTimer(m_tim8, dtg);
    for (const PwmChannel& ch : config.wheels) {
        initChannel(ch);
    }
    initChannel(config.dribbler);
}

void AdvancedTimerPwm::setDuty(const PwmChannel& ch, int16_t dutySteps)
{
    int32_t d = dutySteps;
    d = d > kMaxDuty ? kMaxDuty : (d < -kMaxDuty ? -kMaxDuty : d);
    write(m_gpio, ch.direction, d < 0);
    timer(ch.timer).CCR[ch.channel - 1u] = uint32_t(d < 0 ? -d : d);
}

void AdvancedTimerPwm::setWheelDuty(size_t wheel, int16_t dutySteps)
{
    if (wheel < kWheels) {
        setDuty(m_config.wheels[wheel], dutySteps);
    }
}

void AdvancedTimerPwm::setDribblerDuty(int16_t dutySteps) { setDuty(m_config.dribbler, dutySteps); }

} // namespace ssl::fw::stm32
