#pragma once
// Time stamps for measuring code on the MCU: the DWT cycle counter where the
// core has one that runs (silicon), else a fallback counter (QEMU 7.2 models
// no DWT: the image then uses TIM2's CNT, which QEMU's timer model derives
// from the virtual clock at 1 GHz, i.e. with -icount shift=0 one count per
// guest instruction).
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

class CycleCounter
{
public:
    // Enables DWT CYCCNT and checks that it advances; else uses fallback.
    void init(Reg* fallback);
    uint32_t now() const { return m_dwt ? reg32(addr::kDwtCyccnt) : (m_fallback ? *m_fallback : 0u); }
    bool usesDwt() const { return m_dwt; }

private:
    bool m_dwt = false;
    Reg* m_fallback = nullptr;
};

// max / last / mean of a measured section
struct CostStats
{
    uint32_t last = 0;
    uint32_t max = 0;
    uint64_t sum = 0;
    uint32_t count = 0;
    void add(uint32_t v)
    {
        last = v;
        max = v > max ? v : max;
        sum += v;
        ++count;
    }
    uint32_t mean() const { return count == 0 ? 0u : uint32_t(sum / count); }
};

} // namespace ssl::fw::stm32
