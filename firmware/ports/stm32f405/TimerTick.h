#pragma once
// hal::TickSource on a general-purpose timer (TIM2..TIM5): update
// interrupt every period. 32-bit TIM2/TIM5 count at the full timer clock
// (PSC 0); 16-bit TIM3/TIM4 get the smallest prescaler that fits.
//
// QEMU 7.2 (hw/timer/stm32f2xx_timer.c) models these timers with a fixed
// 1 GHz clock and recomputes its alarm from the time CNT/PSC/EGR were last
// written; the period is right only if none of them is written after reset
// with PSC != 0 and if DIER/CEN are set before ARR (ARR arms the alarm; it is
// re-armed only while UIE and CEN are set). This driver's order satisfies both
// on a 32-bit timer and is also correct on silicon.
#include "firmware/hal/TickSource.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

class TimerTick final : public hal::TickSource
{
public:
    TimerTick(TimRegs& tim, NvicRegs& nvic, uint32_t irq, uint32_t timerClockHz, bool is32Bit)
        : m_tim(tim), m_nvic(nvic), m_irq(irq), m_clockHz(timerClockHz), m_is32Bit(is32Bit)
    {
    }

    // The timer clock is known only once the clock tree is up.
    void setClockHz(uint32_t timerClockHz) { m_clockHz = timerClockHz; }
    void start(uint32_t periodUs) override;
    // From the timer's interrupt: clears the update flag; true if it was set.
    bool acknowledge();

    uint32_t prescaler() const { return m_psc; }
    uint32_t reload() const { return m_arr; }

    static constexpr uint8_t kIrqPriority = 0x80; // below the UART RX (0x40)

private:
    TimRegs& m_tim;
    NvicRegs& m_nvic;
    uint32_t m_irq;
    uint32_t m_clockHz;
    bool m_is32Bit;
    uint32_t m_psc = 0;
    uint32_t m_arr = 0;
};

} // namespace ssl::fw::stm32
