#pragma once
// The periodic interrupt that calls RobotFirmware::controlTick().
#include <stdint.h>

namespace ssl::fw::hal {

class TickSource
{
public:
    // Starts calling the control tick every periodUs microseconds.
    virtual void start(uint32_t periodUs) = 0;

protected:
    ~TickSource() = default;
};

} // namespace ssl::fw::hal
