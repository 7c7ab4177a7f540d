// Reset handler and vector table for the MPS2 AN386 (Cortex-M4F).
#include "firmware/ports/mps2-an386/CmsdkWatchdog.h"
#include "firmware/ports/mps2-an386/Registers.h"

#include <stdint.h>

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void Default_Handler();
void NMI_Handler();
void HardFault_Handler();
void SysTick_Handler();   // ports/mps2-an386/main.cpp
void Uart0Rx_Handler();   // ports/mps2-an386/main.cpp
}

namespace {
constexpr int kExternalIrqs = 32;
using Vector = void (*)();

struct VectorTable
{
    uint32_t* initialSp;
    Vector core[15];
    Vector irq[kExternalIrqs];
};
} // namespace

extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = {
    &_estack,
    {
        Reset_Handler,
        NMI_Handler,
        HardFault_Handler,
        Default_Handler, // MemManage
        Default_Handler, // BusFault
        Default_Handler, // UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Default_Handler, // SVCall
        Default_Handler, // DebugMon
        nullptr,
        Default_Handler, // PendSV
        SysTick_Handler,
    },
    {
        Uart0Rx_Handler, // IRQ 0: UART0 RX
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler,
    },
};

extern "C" void Reset_Handler()
{
    // The FPU first: constructors and main() may use float.
    ssl::fw::mps2::scbCpacr() |= ssl::fw::mps2::kCpacrCp10Cp11Full;
    ssl::fw::mps2::dsb();
    ssl::fw::mps2::isb();

    for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t* dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0;
    }
    for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) {
        (*ctor)();
    }
    main();
    for (;;) {
    }
}

extern "C" void NMI_Handler()
{
    ssl::fw::mps2::CmsdkWatchdog::onExpired();
}

// Anything unexpected: stop driving (the watchdog then resets the MCU).
extern "C" void HardFault_Handler()
{
    for (;;) {
    }
}

// C++ ABI hooks (there is no libsupc++ in the image): a call through a
// pure virtual slot is a bug, and there are no shared objects.
extern "C" void __cxa_pure_virtual()
{
    for (;;) {
    }
}
extern "C" {
void* __dso_handle = nullptr;
}

extern "C" void Default_Handler()
{
    for (;;) {
    }
}
