#include "firmware/ports/stm32f405/CycleCounter.h"

namespace ssl::fw::stm32 {

void CycleCounter::init(Reg* fallback)
{
    m_fallback = fallback;
    reg32(addr::kDemcr) = reg32(addr::kDemcr) | kDemcrTrcena;
    const uint32_t ctrl = reg32(addr::kDwtCtrl);
    m_dwt = false;
    if ((ctrl & kDwtCtrlNoCyccnt) == 0) {
        reg32(addr::kDwtCyccnt) = 0;
        reg32(addr::kDwtCtrl) = ctrl | kDwtCtrlCyccntEna;
        const uint32_t a = reg32(addr::kDwtCyccnt);
        for (volatile int i = 0; i < 10; i = i + 1) {
        }
        m_dwt = reg32(addr::kDwtCyccnt) != a; // an emulator without DWT reads 0
    }
}

} // namespace ssl::fw::stm32
