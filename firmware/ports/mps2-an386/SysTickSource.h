#pragma once
// hal::TickSource on the Cortex-M SysTick (processor clock, 25 MHz).
#include "firmware/hal/TickSource.h"

namespace ssl::fw::mps2 {

class SysTickSource final : public hal::TickSource
{
public:
    void start(uint32_t periodUs) override;
};

} // namespace ssl::fw::mps2
