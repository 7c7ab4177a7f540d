#include "firmware/ports/stm32f405/ClockTree.h"

namespace ssl::fw::stm32 {

uint32_t ClockTree::waitFor(Reg& reg, uint32_t mask, uint32_t value, uint32_t polls)
{
    for (uint32_t i = 0; i < polls; ++i) {
        if ((reg & mask) == value) {
            return i;
        }
    }
    return polls + 1;
}

ClockReport ClockTree::fallBackToHsi(ClockStep failedAt, uint32_t hsePolls)
{
    // Back to the reset state: HSI as SYSCLK, PLL and HSE off, no dividers.
    m_rcc.CR = m_rcc.CR | rcc::kCrHsiOn;
    m_rcc.CFGR = (m_rcc.CFGR & ~(rcc::kCfgrSwMask | rcc::kCfgrHpreMask | rcc::kCfgrPpre1Mask | rcc::kCfgrPpre2Mask))
                 | rcc::kCfgrSwHsi;
    m_rcc.CR = m_rcc.CR & ~(rcc::kCrPllOn | rcc::kCrHseOn | rcc::kCrHseBypass);
    ClockReport r;
    r.failedAt = failedAt;
    r.hseReadyPolls = hsePolls;
    return r; // defaults: 16 MHz everywhere
}

ClockReport ClockTree::configure(const ClockConfig& c)
{
    // 1. HSE on, wait for it.
    m_rcc.CR = m_rcc.CR | rcc::kCrHseOn | (c.hseBypass ? rcc::kCrHseBypass : 0u);
    const uint32_t hsePolls = waitFor(m_rcc.CR, rcc::kCrHseRdy, rcc::kCrHseRdy, c.readyPolls);
    if (hsePolls > c.readyPolls) {
        return fallBackToHsi(ClockStep::HseReady, hsePolls);
    }
    // 2. PLL from HSE.
    m_rcc.CR = m_rcc.CR & ~rcc::kCrPllOn;
    m_rcc.PLLCFGR = c.pllM | (c.pllN << 6) | (((c.pllP / 2u) - 1u) << 16) | rcc::kPllcfgrSrcHse | (c.pllQ << 24);
    m_rcc.CR = m_rcc.CR | rcc::kCrPllOn;
    if (waitFor(m_rcc.CR, rcc::kCrPllRdy, rcc::kCrPllRdy, c.readyPolls) > c.readyPolls) {
        return fallBackToHsi(ClockStep::PllReady, hsePolls);
    }
    // 3. Flash wait states before the clock goes up; then bus dividers; then switch.
    m_flash.ACR = kFlashWaitStates168MHz | flash::kAcrPrefetch | flash::kAcrICache | flash::kAcrDCache;
    m_rcc.CFGR = (m_rcc.CFGR & ~(rcc::kCfgrHpreMask | rcc::kCfgrPpre1Mask | rcc::kCfgrPpre2Mask))
                 | rcc::kCfgrPpre1Div4 | rcc::kCfgrPpre2Div2;
    m_rcc.CFGR = (m_rcc.CFGR & ~rcc::kCfgrSwMask) | rcc::kCfgrSwPll;
    if (waitFor(m_rcc.CFGR, rcc::kCfgrSwsMask, rcc::kCfgrSwsPll, c.readyPolls) > c.readyPolls) {
        m_flash.ACR = m_flash.ACR & ~flash::kAcrLatencyMask;
        return fallBackToHsi(ClockStep::SwitchToPll, hsePolls);
    }
    ClockReport r;
    r.sysclkHz = c.hseHz / c.pllM * c.pllN / c.pllP; // 168 MHz
    r.pclk1Hz = r.sysclkHz / 4;
    r.pclk2Hz = r.sysclkHz / 2;
    r.apb1TimerHz = r.pclk1Hz * 2; // RM0090 6.2: timers run at 2x a divided APB clock
    r.apb2TimerHz = r.pclk2Hz * 2;
    r.hseReadyPolls = hsePolls;
    return r;
}

const char* clockStepName(ClockStep step)
{
    switch (step) {
    case ClockStep::None: return "none";
    case ClockStep::HseReady: return "HSE ready";
    case ClockStep::PllReady: return "PLL ready";
    case ClockStep::SwitchToPll: return "switch to PLL";
    }
    return "?";
}

} // namespace ssl::fw::stm32
