#pragma once
// Hall sensor capture: a free-running 16-bit counter at captureHz latches
// its value at every change of a wheel's three Hall lines and queues
// (new state, count). The firmware drains the queue every control tick.
#include <stddef.h>
#include <stdint.h>

namespace ssl::fw::hal {

struct HallEdge
{
    uint8_t state = 0;         // Hall lines after the change: bit0 A, bit1 B, bit2 C
    uint16_t captureCount = 0; // counter value at the change (wraps at 65536)
};

class HallCapture
{
public:
    // Moves up to max queued edges of wheel (oldest first) to out; returns how many.
    virtual size_t drainEdges(size_t wheel, HallEdge* out, size_t max) = 0;
    // Current level of the Hall lines.
    virtual uint8_t hallState(size_t wheel) const = 0;
    // Current value of the capture counter.
    virtual uint16_t captureNow() const = 0;

protected:
    ~HallCapture() = default;
};

} // namespace ssl::fw::hal
