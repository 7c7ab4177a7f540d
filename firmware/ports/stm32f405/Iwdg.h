#pragma once
// hal::Watchdog on the independent watchdog (LSI, ~32 kHz). Once started it
// cannot be stopped; the reset cause is RCC_CSR.IWDGRSTF.
// QEMU 7.2 has no IWDG model (writes ignored): the image then simply never
// resets.
#include "firmware/hal/Watchdog.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

namespace ssl::fw::stm32 {

class Iwdg final : public hal::Watchdog
{
public:
    Iwdg(IwdgRegs& iwdg, RccRegs& rcc) : m_iwdg(iwdg), m_rcc(rcc) {}

    // Reads and clears the reset flags; call once at boot.
    void captureResetCause();
    void start(uint32_t timeoutMs) override;
    void refresh() override { m_iwdg.KR = iwdg::kKeyRefresh; }
    bool causedLastReset() const override { return m_causedLastReset; }

    // PR code (divider 4 << code) and reload for a timeout, at nominal LSI.
    struct Setting
    {
        uint32_t prescalerCode;
        uint32_t reload;
    };
    static Setting settingFor(uint32_t timeoutMs);

private:
    IwdgRegs& m_iwdg;
    RccRegs& m_rcc;
    bool m_causedLastReset = false;
};

} // namespace ssl::fw::stm32
