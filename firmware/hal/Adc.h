#pragma once
// Analog inputs, already scaled through their dividers.
#include <stdint.h>

namespace ssl::fw::hal {

class Adc
{
public:
    virtual uint16_t batteryMillivolts() = 0;
    virtual uint16_t kickerVolts() = 0; // kicker capacitor

protected:
    ~Adc() = default;
};

} // namespace ssl::fw::hal
