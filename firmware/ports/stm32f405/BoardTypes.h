#pragma once
// The vocabulary of a board header (boards/*.h): pins, timer channels,
// DMA streams. A board header is only constexpr data of these types.
#include <stdint.h>

namespace ssl::fw::stm32 {

enum Port : uint8_t { PortA, PortB, PortC, PortD, PortE, PortF, PortG, PortH, PortI };

struct GpioPin
{
    uint8_t port = PortA;
    uint8_t pin = 0; // 0..15
};

struct AfPin
{
    GpioPin pin;
    uint8_t af = 0; // alternate function number (datasheet table 9)
};

// One PWM output on an advanced timer: CHx + CHxN (complementary, dead
// time) into a half bridge, and a direction line to the motor driver.
struct PwmChannel
{
    uint8_t timer = 1;   // 1 (TIM1) or 8 (TIM8)
    uint8_t channel = 1; // 1..3 have complementary outputs
    AfPin out;
    AfPin outN;
    GpioPin direction;
};

struct HallLines
{
    GpioPin a, b, c; // the three lines of one wheel; pin numbers must be distinct
};

struct DmaStream
{
    uint8_t controller = 1; // DMA1 or DMA2
    uint8_t stream = 0;     // 0..7
    uint8_t channel = 4;    // request channel (RM0090 tables 42/43)
};

enum class RxMode : uint8_t {
    Interrupt, // RXNE interrupt moves each byte into the ring (QEMU: no DMA model)
    Dma        // DMA in circular mode writes the ring; no interrupt per byte
};

} // namespace ssl::fw::stm32
