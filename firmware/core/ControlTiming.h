#pragma once
#include <stdint.h>

namespace ssl::fw {

// Speed-loop sampling period Ts (thesis 3.3.6: "Ts = 2 msec").
constexpr uint32_t kControlPeriodUs = 2000;
constexpr uint32_t kControlPeriodMs = kControlPeriodUs / 1000;
constexpr float kControlPeriodS = 0.002f;

// Hall capture counter frequency f_c of thesis eq. 3.2.
constexpr uint32_t kCaptureHz = 1000000;

} // namespace ssl::fw
