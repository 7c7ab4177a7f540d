#pragma once
// Memory-mapped registers of the MPS2 AN386 (Cortex-M4F) that this port
// uses: CMSDK APB UART0, CMSDK APB watchdog, SysTick, NVIC, SCB.
// Only this folder touches registers.
#include <stdint.h>

namespace ssl::fw::mps2 {

constexpr uint32_t kSystemClockHz = 25000000; // MPS2 FPGA SYSCLK (QEMU: 25 MHz)

template <uint32_t Address>
inline volatile uint32_t& reg()
{
    return *reinterpret_cast<volatile uint32_t*>(Address);
}

// CMSDK APB UART0
constexpr uint32_t kUart0 = 0x40004000u;
inline volatile uint32_t& uartData() { return reg<kUart0 + 0x00u>(); }
inline volatile uint32_t& uartState() { return reg<kUart0 + 0x04u>(); }
inline volatile uint32_t& uartCtrl() { return reg<kUart0 + 0x08u>(); }
inline volatile uint32_t& uartIntStatus() { return reg<kUart0 + 0x0Cu>(); } // write 1 to clear
inline volatile uint32_t& uartBaudDiv() { return reg<kUart0 + 0x10u>(); }
constexpr uint32_t kUartStateTxFull = 1u << 0;
constexpr uint32_t kUartStateRxFull = 1u << 1;
constexpr uint32_t kUartCtrlTxEnable = 1u << 0;
constexpr uint32_t kUartCtrlRxEnable = 1u << 1;
constexpr uint32_t kUartCtrlRxIntEnable = 1u << 3;
constexpr uint32_t kUartIntRx = 1u << 1;
constexpr uint32_t kUart0RxIrq = 0; // UART0 RX is IRQ 0, TX IRQ 1

// CMSDK APB watchdog (its interrupt is wired to NMI on MPS2)
constexpr uint32_t kWatchdog = 0x40008000u;
inline volatile uint32_t& wdogLoad() { return reg<kWatchdog + 0x000u>(); }
inline volatile uint32_t& wdogCtrl() { return reg<kWatchdog + 0x008u>(); }
inline volatile uint32_t& wdogIntClr() { return reg<kWatchdog + 0x00Cu>(); }
inline volatile uint32_t& wdogLock() { return reg<kWatchdog + 0xC00u>(); }
constexpr uint32_t kWdogCtrlIntEnable = 1u << 0;
constexpr uint32_t kWdogCtrlResetEnable = 1u << 1;
constexpr uint32_t kWdogUnlockKey = 0x1ACCE551u;
constexpr uint32_t kWatchdogClockHz = kSystemClockHz;

// SysTick
inline volatile uint32_t& systCsr() { return reg<0xE000E010u>(); }
inline volatile uint32_t& systRvr() { return reg<0xE000E014u>(); }
inline volatile uint32_t& systCvr() { return reg<0xE000E018u>(); }
constexpr uint32_t kSystCsrEnable = 1u << 0;
constexpr uint32_t kSystCsrTickInt = 1u << 1;
constexpr uint32_t kSystCsrProcessorClock = 1u << 2;

// NVIC and SCB
inline volatile uint32_t& nvicIser0() { return reg<0xE000E100u>(); }
inline volatile uint8_t& nvicIpr(uint32_t irq)
{
    return *reinterpret_cast<volatile uint8_t*>(0xE000E400u + irq);
}
inline volatile uint32_t& scbAircr() { return reg<0xE000ED0Cu>(); }
inline volatile uint32_t& scbShpr3() { return reg<0xE000ED20u>(); }
inline volatile uint32_t& scbCpacr() { return reg<0xE000ED88u>(); }
constexpr uint32_t kAircrVectKey = 0x05FAu << 16;
constexpr uint32_t kAircrSysResetReq = 1u << 2;
constexpr uint32_t kCpacrCp10Cp11Full = 0xFu << 20;

inline void dsb() { __asm volatile("dsb 0xF" ::: "memory"); }
inline void isb() { __asm volatile("isb 0xF" ::: "memory"); }
inline void wfi() { __asm volatile("wfi"); }
inline void disableIrq() { __asm volatile("cpsid i" ::: "memory"); }
inline void enableIrq() { __asm volatile("cpsie i" ::: "memory"); }

[[noreturn]] inline void systemReset()
{
    dsb();
    scbAircr() = kAircrVectKey | kAircrSysResetReq;
    dsb();
    for (;;) {
    }
}

} // namespace ssl::fw::mps2
