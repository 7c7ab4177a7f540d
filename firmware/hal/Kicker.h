#pragma once
// Kicker solenoid driver: discharges the capacitor for pulseUs.
#include <stdint.h>

namespace ssl::fw::hal {

class Kicker
{
public:
    virtual void fire(uint16_t pulseUs, bool chip) = 0;

protected:
    ~Kicker() = default;
};

} // namespace ssl::fw::hal
