#pragma once
// Every peripheral interrupt of the vector table enters Irq_Dispatch, which
// calls the handler attached to the active IRQ number (SCB ICSR.VECTACTIVE),
// so the board header, not the vector table, decides which timer, USART
// and EXTI lines are used. Costs ~10 cycles per interrupt.
#include <stdint.h>

namespace ssl::fw::stm32 {

constexpr uint32_t kIrqCount = 82; // STM32F405 (RM0090 table 61)
using IrqHandler = void (*)();

void attachIrq(uint32_t irq, IrqHandler handler);

} // namespace ssl::fw::stm32
