#include "firmware/ports/mps2-an386/SysTickSource.h"

#include "firmware/ports/mps2-an386/Registers.h"

namespace ssl::fw::mps2 {

void SysTickSource::start(uint32_t periodUs)
{
    systCsr() = 0;
    systRvr() = kSystemClockHz / 1000000u * periodUs - 1u; // 49999 for 2 ms
    systCvr() = 0;
    scbShpr3() = (scbShpr3() & 0x00FFFFFFu) | (0x80u << 24); // SysTick priority below UART RX
    systCsr() = kSystCsrEnable | kSystCsrTickInt | kSystCsrProcessorClock;
}

} // namespace ssl::fw::mps2
