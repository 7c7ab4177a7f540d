#pragma once
// Register blocks in RAM for the STM32F405 drivers: a driver is pointed at
// these instead of the peripheral addresses. A fake only stores what is
// written; a test presets the bits the hardware would set (ready flags,
// RXNE, IDR, NDTR) and checks what the driver wrote.
#include "firmware/ports/stm32f405/Gpio.h"
#include "firmware/ports/stm32f405/Registers.h"

#include <cstring>

namespace fwtest {

template <class T>
struct Fake
{
    T regs;
    Fake() { std::memset(const_cast<void*>(static_cast<const volatile void*>(&regs)), 0, sizeof(T)); }
    T& operator*() { return regs; }
    T* operator->() { return &regs; }
};

class FakeGpioBank final : public ssl::fw::stm32::GpioBank
{
public:
    ssl::fw::stm32::GpioRegs& port(uint8_t index) override { return *m_ports[index]; }

private:
    Fake<ssl::fw::stm32::GpioRegs> m_ports[9];
};

// BSRR value that sets (level true) or resets a pin
constexpr uint32_t bsrr(uint8_t pin, bool level) { return level ? (1u << pin) : (1u << (pin + 16u)); }

} // namespace fwtest
