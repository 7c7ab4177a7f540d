#include "firmware/ports/stm32f405/TimerTick.h"

namespace ssl::fw::stm32 {

void TimerTick::start(uint32_t periodUs)
{
    const uint64_t counts = uint64_t(m_clockHz) * periodUs / 1000000u; // 168 000 at 84 MHz, 2 ms
    const uint64_t maxCounts = m_is32Bit ? 0x100000000ull : 0x10000ull;
    const uint64_t psc = (counts + maxCounts - 1) / maxCounts; // prescaler divisor
    m_psc = uint32_t(psc == 0 ? 0 : psc - 1);
    m_arr = uint32_t(counts / (m_psc + 1u)) - 1u;

    m_tim.CR1 = 0;
    if (m_psc != 0) {
        m_tim.PSC = m_psc;
        m_tim.EGR = tim::kEgrUg; // load PSC now, not at the first overflow
    }
    m_tim.SR = 0;
    m_tim.DIER = tim::kDierUie;
    nvicEnable(m_nvic, m_irq, kIrqPriority);
    m_tim.CR1 = tim::kCr1Cen;
    m_tim.ARR = m_arr; // ARPE = 0: takes effect at once
}

bool TimerTick::acknowledge()
{
    const bool pending = (m_tim.SR & tim::kSrUif) != 0;
    m_tim.SR = ~tim::kSrUif; // rc_w0: writing 0 clears, 1 leaves
    return pending;
}

} // namespace ssl::fw::stm32
