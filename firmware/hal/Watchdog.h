#pragma once
// Independent hardware watchdog: resets the MCU unless refreshed in time.
#include <stdint.h>

namespace ssl::fw::hal {

class Watchdog
{
public:
    virtual void start(uint32_t timeoutMs) = 0;
    virtual void refresh() = 0;
    // true if the last reset was caused by this watchdog expiring
    virtual bool causedLastReset() const = 0;

protected:
    ~Watchdog() = default;
};

} // namespace ssl::fw::hal
