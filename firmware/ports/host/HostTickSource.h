#pragma once
// Records the period the firmware asked for; HostRobot steps by it.
#include "firmware/hal/TickSource.h"

#include <stdint.h>

namespace ssl::fw {

class HostTickSource final : public hal::TickSource
{
public:
    void start(uint32_t periodUs) override { m_periodUs = periodUs; }
    uint32_t periodUs() const { return m_periodUs; }
    bool started() const { return m_periodUs != 0; }

private:
    uint32_t m_periodUs = 0;
};

} // namespace ssl::fw
