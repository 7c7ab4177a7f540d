#pragma once
// System clock: HSE (crystal) -> PLL -> 168 MHz, AHB 168, APB1 42 (timers
// 84), APB2 84 (timers 168) MHz. Every "ready" bit is polled with a bound;
// a board (or an emulator, QEMU models no RCC) that never sets one keeps the
// internal 16 MHz HSI and the report says which step failed.
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

enum class ClockStep : uint8_t {
    None = 0,       // all steps done: running on the PLL
    HseReady = 1,   // HSERDY never came: no crystal (or no RCC model)
    PllReady = 2,   // PLLRDY never came
    SwitchToPll = 3 // SWS never showed the PLL
};

struct ClockReport
{
    ClockStep failedAt = ClockStep::None;
    uint32_t sysclkHz = 16000000;
    uint32_t pclk1Hz = 16000000;
    uint32_t pclk2Hz = 16000000;
    uint32_t apb1TimerHz = 16000000; // TIM2..5: pclk1, x2 if APB1 is divided
    uint32_t apb2TimerHz = 16000000; // TIM1, TIM8
    uint32_t hseReadyPolls = 0;      // how long HSERDY took (or the bound)
    bool onPll() const { return failedAt == ClockStep::None; }
};

struct ClockConfig
{
    uint32_t hseHz = 8000000;
    bool hseBypass = false; // external oscillator instead of a crystal
    // PLL: VCO in = HSE / M (1 MHz), VCO = x N, SYSCLK = VCO / P, USB = VCO / Q
    uint32_t pllM = 8;
    uint32_t pllN = 336;
    uint32_t pllP = 2;
    uint32_t pllQ = 7;
    // Polls of each ready bit. A poll is at least 4 cycles of the 16 MHz HSI,
    // so 400 000 polls bound the wait at >= 100 ms (ST's HSE start-up budget).
    uint32_t readyPolls = 400000;
};

class ClockTree
{
public:
    static constexpr uint32_t kHsiHz = 16000000;
    static constexpr uint32_t kFlashWaitStates168MHz = 5; // RM0090 table 10, 2.7-3.6 V

    ClockTree(RccRegs& rcc, FlashRegs& flash) : m_rcc(rcc), m_flash(flash) {}

    ClockReport configure(const ClockConfig& config = {});

private:
    // Polls (reg & mask) == value at most polls times; returns the polls used,
    // or polls + 1 on timeout.
    static uint32_t waitFor(Reg& reg, uint32_t mask, uint32_t value, uint32_t polls);
    ClockReport fallBackToHsi(ClockStep failedAt, uint32_t hsePolls);

    RccRegs& m_rcc;
    FlashRegs& m_flash;
};

const char* clockStepName(ClockStep step);

} // namespace ssl::fw::stm32
