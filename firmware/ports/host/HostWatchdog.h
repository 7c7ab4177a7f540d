#pragma once
// A watchdog on virtual time: expires when advance() passes the deadline
// that start()/refresh() set.
#include "firmware/hal/Watchdog.h"

#include <stdint.h>

namespace ssl::fw {

class HostWatchdog final : public hal::Watchdog
{
public:
    void start(uint32_t timeoutMs) override
    {
        m_timeoutUs = static_cast<uint64_t>(timeoutMs) * 1000u;
        m_deadlineUs = m_nowUs + m_timeoutUs;
        m_running = true;
    }
    void refresh() override
    {
        m_deadlineUs = m_nowUs + m_timeoutUs;
        ++m_refreshes;
    }
    bool causedLastReset() const override { return m_causedLastReset; }

    // Returns true if the watchdog expired during this advance.
    bool advance(uint64_t us)
    {
        m_nowUs += us;
        if (m_running && m_nowUs > m_deadlineUs) {
            m_running = false;
            ++m_expiries;
            return true;
        }
        return false;
    }
    void markReset() { m_causedLastReset = true; }

    bool running() const { return m_running; }
    uint32_t expiries() const { return m_expiries; }
    uint32_t refreshes() const { return m_refreshes; }

private:
    uint64_t m_nowUs = 0;
    uint64_t m_timeoutUs = 0;
    uint64_t m_deadlineUs = 0;
    bool m_running = false;
    bool m_causedLastReset = false;
    uint32_t m_expiries = 0;
    uint32_t m_refreshes = 0;
};

} // namespace ssl::fw
