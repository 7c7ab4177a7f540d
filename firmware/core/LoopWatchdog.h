#pragma once
// Refreshes the hardware watchdog from the main loop, but only if the
// control interrupt has run since the last refresh: a hung main loop and a
// dead control tick both let the watchdog reset the MCU.
#include "firmware/hal/Watchdog.h"

#include <stdint.h>

namespace ssl::fw {

class LoopWatchdog
{
public:
    static constexpr uint32_t kDefaultTimeoutMs = 50; // 25 control periods

    explicit LoopWatchdog(hal::Watchdog& watchdog) : m_watchdog(watchdog) {}

    void start(uint32_t timeoutMs = kDefaultTimeoutMs)
    {
        m_watchdog.start(timeoutMs);
        m_refreshedAt = __atomic_load_n(&m_ticks, __ATOMIC_RELAXED);
    }
    // From the control interrupt.
    void controlTickAlive()
    {
        // Only the control interrupt writes; a plain aligned 32-bit store is atomic on Cortex-M.
        __atomic_store_n(&m_ticks, __atomic_load_n(&m_ticks, __ATOMIC_RELAXED) + 1u, __ATOMIC_RELAXED);
    }
    // From the main loop. Returns true if it refreshed.
    bool mainLoopService()
    {
        const uint32_t ticks = __atomic_load_n(&m_ticks, __ATOMIC_RELAXED);
        if (ticks == m_refreshedAt) {
            return false;
        }
        m_refreshedAt = ticks;
        m_watchdog.refresh();
        return true;
    }

private:
    hal::Watchdog& m_watchdog;
    uint32_t m_ticks = 0; // written by the control tick, read by the main loop
    uint32_t m_refreshedAt = 0;
};

} // namespace ssl::fw
