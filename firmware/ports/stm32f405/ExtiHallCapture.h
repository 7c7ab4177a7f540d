#pragma once
// hal::HallCapture on GPIO + EXTI (thesis 3.1-3.4): every Hall line of the
// four wheels is an EXTI line on both edges; the EXTI interrupt stamps each
// change with a free-running 16-bit timer at 1 MHz (f_c of eq. 3.2) and
// queues (new state, stamp) per wheel. The twelve lines need twelve distinct
// pin numbers (EXTI line n serves pin n of one port).
#include "firmware/hal/HallCapture.h"
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/Gpio.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::stm32 {

struct HallPinConfig
{
    HallLines wheels[4];
    uint32_t captureTimerClockHz = 84000000; // APB1 timer clock of the capture timer
    uint32_t captureHz = 1000000;
};

class ExtiHallCapture final : public hal::HallCapture
{
public:
    static constexpr size_t kWheels = 4;
    static constexpr size_t kQueue = 32; // power of two; 540 Hz x 6 edges = 6.5 per 2 ms tick
    static constexpr uint8_t kIrqPriority = 0x20; // above everything: a late stamp is a wrong speed

    ExtiHallCapture(ExtiRegs& exti, SyscfgRegs& syscfg, TimRegs& captureTimer, GpioBank& gpio)
        : m_exti(exti), m_syscfg(syscfg), m_timer(captureTimer), m_gpio(gpio)
    {
    }

    // Configures pins, EXTI routing and edges, starts the capture timer.
    // The caller enables the EXTI IRQs in the NVIC (extiIrqs()).
    void init(const HallPinConfig& config);
    // From every EXTI interrupt the Hall lines use.
    void onExtiInterrupt();

    size_t drainEdges(size_t wheel, hal::HallEdge* out, size_t max) override;
    uint8_t hallState(size_t wheel) const override;
    uint16_t captureNow() const override { return uint16_t(m_timer.CNT & 0xFFFFu); }

    uint32_t lineMask() const { return m_lineMask; }
    uint32_t queueOverflows() const { return m_overflows; }

private:
    ExtiRegs& m_exti;
    SyscfgRegs& m_syscfg;
    TimRegs& m_timer;
    GpioBank& m_gpio;
    HallPinConfig m_config;
    uint32_t m_lineMask = 0;
    uint32_t m_wheelMask[kWheels] = {0, 0, 0, 0};
    hal::HallEdge m_queue[kWheels][kQueue];
    volatile uint32_t m_head[kWheels] = {0, 0, 0, 0}; // written by the ISR
    volatile uint32_t m_tail[kWheels] = {0, 0, 0, 0}; // written by drainEdges()
    uint8_t m_lastState[kWheels] = {0, 0, 0, 0};
    uint32_t m_overflows = 0;
};

// EXTI IRQ numbers (RM0090 table 61) for a line.
constexpr uint32_t extiIrqForLine(uint32_t line)
{
    return line <= 4 ? 6u + line : (line <= 9 ? 23u : 40u);
}

} // namespace ssl::fw::stm32
