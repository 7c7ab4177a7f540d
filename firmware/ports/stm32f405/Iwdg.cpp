#include "firmware/ports/stm32f405/Iwdg.h"

namespace ssl::fw::stm32 {

void Iwdg::captureResetCause()
{
    m_causedLastReset = (m_rcc.CSR & rcc::kCsrIwdgRstf) != 0;
    m_rcc.CSR = m_rcc.CSR | rcc::kCsrRmvf;
}

Iwdg::Setting Iwdg::settingFor(uint32_t timeoutMs)
{
    for (uint32_t code = 0; code <= 6; ++code) {
        const uint64_t counts = uint64_t(iwdg::kLsiHz) * timeoutMs / (1000ull * (4u << code));
        if (counts <= 0x1000u) {
            return {code, uint32_t(counts == 0 ? 0 : counts - 1)};
        }
    }
    return {6, 0xFFFu}; // longest: 256 x 4096 / 32 kHz = 32.8 s
}

void Iwdg::start(uint32_t timeoutMs)
{
    const Setting s = settingFor(timeoutMs);
    m_iwdg.KR = iwdg::kKeyStart; // starts the LSI and the counter
    m_iwdg.KR = iwdg::kKeyUnlock;
    for (uint32_t i = 0; i < 100000 && (m_iwdg.SR & 3u) != 0; ++i) {
        // a previous PR/RLR update still in the LSI domain (bounded)
    }
    m_iwdg.PR = s.prescalerCode;
    m_iwdg.RLR = s.reload;
    m_iwdg.KR = iwdg::kKeyRefresh; // loads RLR, locks PR/RLR again
}

} // namespace ssl::fw::stm32
