#pragma once
// Pin set-up and output on GPIO register blocks.
#include "firmware/ports/stm32f405/BoardTypes.h"
#include "firmware/ports/stm32f405/Registers.h"

namespace ssl::fw::stm32 {

// Resolves a port letter to its register block; the image uses the real
// addresses, host tests a table of fakes.
class GpioBank
{
public:
    virtual GpioRegs& port(uint8_t index) = 0;

protected:
    ~GpioBank() = default;
};

class McuGpioBank final : public GpioBank
{
public:
    GpioRegs& port(uint8_t index) override { return periph<GpioRegs>(addr::kGpioA + 0x400u * index); }
};

inline void setMode(GpioRegs& g, uint8_t pin, uint32_t mode)
{
    const uint32_t shift = 2u * pin;
    g.MODER = (g.MODER & ~(3u << shift)) | (mode << shift);
}

inline void setPull(GpioRegs& g, uint8_t pin, uint32_t pull)
{
    const uint32_t shift = 2u * pin;
    g.PUPDR = (g.PUPDR & ~(3u << shift)) | (pull << shift);
}

inline void configureAlternate(GpioBank& bank, const AfPin& p)
{
    GpioRegs& g = bank.port(p.pin.port);
    const uint32_t shift = 4u * (p.pin.pin & 7u);
    Reg& afr = g.AFR[p.pin.pin >> 3];
    afr = (afr & ~(0xFu << shift)) | (uint32_t(p.af) << shift);
    g.OSPEEDR = (g.OSPEEDR & ~(3u << (2u * p.pin.pin))) | (gpio::kSpeedHigh << (2u * p.pin.pin));
    setMode(g, p.pin.pin, gpio::kModeAlternate);
}

inline void configureOutput(GpioBank& bank, const GpioPin& p, bool level)
{
    GpioRegs& g = bank.port(p.port);
    g.BSRR = level ? (1u << p.pin) : (1u << (p.pin + 16u));
    setMode(g, p.pin, gpio::kModeOutput);
}

inline void write(GpioBank& bank, const GpioPin& p, bool level)
{
    bank.port(p.port).BSRR = level ? (1u << p.pin) : (1u << (p.pin + 16u));
}

inline bool read(GpioBank& bank, const GpioPin& p) { return ((bank.port(p.port).IDR >> p.pin) & 1u) != 0; }

} // namespace ssl::fw::stm32
