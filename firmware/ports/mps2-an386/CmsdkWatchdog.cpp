#include "firmware/ports/mps2-an386/CmsdkWatchdog.h"

#include "firmware/ports/mps2-an386/Registers.h"

namespace ssl::fw::mps2 {

namespace {
constexpr uint32_t kResetCauseWatchdog = 0x57D0617Eu;
// Survives a system reset: .noinit is neither loaded nor zeroed.
__attribute__((section(".noinit"))) volatile uint32_t g_resetCause;
}

void CmsdkWatchdog::captureResetCause()
{
    m_causedLastReset = g_resetCause == kResetCauseWatchdog;
    g_resetCause = 0;
}

void CmsdkWatchdog::start(uint32_t timeoutMs)
{
    m_load = kWatchdogClockHz / 1000u * timeoutMs;
    wdogLock() = kWdogUnlockKey;
    wdogLoad() = m_load;
    wdogCtrl() = kWdogCtrlIntEnable | kWdogCtrlResetEnable;
    wdogLock() = 0; // lock
}

void CmsdkWatchdog::refresh()
{
    wdogLock() = kWdogUnlockKey;
    wdogIntClr() = 1; // also reloads the counter from LOAD
    wdogLock() = 0;
}

void CmsdkWatchdog::onExpired()
{
    g_resetCause = kResetCauseWatchdog;
    systemReset();
}

} // namespace ssl::fw::mps2
