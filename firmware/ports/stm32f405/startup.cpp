// Reset handler and vector table for the STM32F405 (Cortex-M4F): FPU on,
// .data copied, .bss zeroed (SRAM), .ccm zeroed (64 KiB core-coupled RAM:
// stack and CPU-only data; no DMA can reach it), constructors, main().
#include "firmware/ports/stm32f405/IrqTable.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <stdint.h>

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sccm, _eccm, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void Default_Handler();
void HardFault_Handler();
void Irq_Dispatch();
}

namespace {
using Vector = void (*)();
using ssl::fw::stm32::kIrqCount;

struct VectorTable
{
    uint32_t* initialSp;
    Vector core[15];
    Vector irq[kIrqCount];
};

ssl::fw::stm32::IrqHandler g_handlers[kIrqCount];
} // namespace

// 82 peripheral vectors, all into the dispatcher.
#define SSL_D4 Irq_Dispatch, Irq_Dispatch, Irq_Dispatch, Irq_Dispatch
#define SSL_D16 SSL_D4, SSL_D4, SSL_D4, SSL_D4
extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = {
    &_estack,
    {
        Reset_Handler,
        Default_Handler,   // NMI
        HardFault_Handler,
        Default_Handler,   // MemManage
        Default_Handler,   // BusFault
        Default_Handler,   // UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Default_Handler,   // SVCall
        Default_Handler,   // DebugMon
        nullptr,
        Default_Handler,   // PendSV
        Default_Handler,   // SysTick (unused: the tick is a timer)
    },
    {SSL_D16, SSL_D16, SSL_D16, SSL_D16, SSL_D16, Irq_Dispatch, Irq_Dispatch},
};
#undef SSL_D4
#undef SSL_D16
static_assert(5 * 16 + 2 == kIrqCount);

namespace ssl::fw::stm32 {
void attachIrq(uint32_t irq, IrqHandler handler)
{
    if (irq < kIrqCount) {
        g_handlers[irq] = handler;
    }
}
} // namespace ssl::fw::stm32

extern "C" void Irq_Dispatch()
{
    const uint32_t vect = ssl::fw::stm32::reg32(ssl::fw::stm32::addr::kScbIcsr) & 0x1FFu;
    const uint32_t irq = vect - 16u;
    if (irq < kIrqCount && g_handlers[irq] != nullptr) {
        g_handlers[irq]();
    } else {
        Default_Handler();
    }
}

extern "C" void Reset_Handler()
{
    using namespace ssl::fw::stm32;
    reg32(addr::kScbCpacr) = reg32(addr::kScbCpacr) | kCpacrCp10Cp11Full; // FPU first
    dsb();
    isb();
    for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t* dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0;
    }
    for (uint32_t* dst = &_sccm; dst < &_eccm;) {
        *dst++ = 0;
    }
    for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) {
        (*ctor)();
    }
    main();
    for (;;) {
    }
}

// Anything unexpected: stop here; the IWDG then resets the MCU (motors off).
extern "C" void HardFault_Handler()
{
    for (;;) {
    }
}
extern "C" void Default_Handler()
{
    for (;;) {
    }
}

extern "C" void __cxa_pure_virtual()
{
    for (;;) {
    }
}
extern "C" {
void* __dso_handle = nullptr;
}
