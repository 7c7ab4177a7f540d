#pragma once
// hal::Watchdog on the CMSDK APB watchdog. On MPS2 its interrupt is the NMI;
// the NMI handler records the cause in a no-init word and requests a system
// reset, so the effective timeout is one LOAD period.
#include "firmware/hal/Watchdog.h"

#include <stdint.h>

namespace ssl::fw::mps2 {

class CmsdkWatchdog final : public hal::Watchdog
{
public:
    // Reads and clears the reset-cause word; call once at boot.
    void captureResetCause();
    void start(uint32_t timeoutMs) override;
    void refresh() override;
    bool causedLastReset() const override { return m_causedLastReset; }

    [[noreturn]] static void onExpired(); // from the NMI handler

private:
    uint32_t m_load = 0;
    bool m_causedLastReset = false;
};

} // namespace ssl::fw::mps2
