#pragma once
// No valid command for timeoutMs -> engaged (motors to zero duty, telemetry
// flag). Checked every control tick, so the duty is zero at most one control
// period after the timeout. Engaged from boot until the first command.
// Times are firmware uptime [ms]; differences are taken modulo 2^32.
#include <stdint.h>

namespace ssl::fw {

class CommandFailsafe
{
public:
    static constexpr uint32_t kDefaultTimeoutMs = 100;

    explicit CommandFailsafe(uint32_t timeoutMs = kDefaultTimeoutMs) : m_timeoutMs(timeoutMs) {}

    void commandReceived(uint32_t nowMs)
    {
        m_lastCommandMs = nowMs;
        m_everCommanded = true;
        m_engaged = false;
    }

    // Returns true while engaged; records the time it engaged.
    bool update(uint32_t nowMs)
    {
        if (!m_engaged && (!m_everCommanded || nowMs - m_lastCommandMs >= m_timeoutMs)) {
            m_engaged = true;
            m_tripMs = nowMs;
            ++m_trips;
        }
        return m_engaged;
    }

    bool engaged() const { return m_engaged; }
    uint32_t lastCommandMs() const { return m_lastCommandMs; }
    uint32_t tripMs() const { return m_tripMs; }
    uint32_t trips() const { return m_trips; }
    uint32_t timeoutMs() const { return m_timeoutMs; }

private:
    uint32_t m_timeoutMs;
    uint32_t m_lastCommandMs = 0;
    uint32_t m_tripMs = 0;
    uint32_t m_trips = 0;
    bool m_everCommanded = false;
    bool m_engaged = true;
};

} // namespace ssl::fw
