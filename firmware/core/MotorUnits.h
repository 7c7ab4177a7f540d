#pragma once
// Hall frequency <-> motor speed (thesis eqs. 3.3-3.4): the mechanical
// period is pole_pairs electrical periods, so S_m = f_hall / pole_pairs rev/s
// = 60 f_hall / pole_pairs rpm. 540 Hz <-> 4050 rpm for 8 pole pairs. (The
// thesis prints "60/8 x (1/540) = 4050 rpm"; it means 60 x 540 / 8.)
#include <stdint.h>

namespace ssl::fw {

constexpr float kMotorPolePairs = 8.0f; // Maxon EC-45 flat
constexpr float kSecondsPerMinute = 60.0f;

constexpr float hallHzToMotorRpm(float hallHz, float polePairs = kMotorPolePairs)
{
    return kSecondsPerMinute * hallHz / polePairs;
}

constexpr float motorRpmToHallHz(float rpm, float polePairs = kMotorPolePairs)
{
    return rpm * polePairs / kSecondsPerMinute;
}

// Hall frequency [Hz] -> wire units [0.1 Hz], rounded, saturated to int16.
constexpr int16_t hzToDeciHz(float hz)
{
    constexpr float kInt16Max = 32767.0f;
    float d = hz * 10.0f;
    d = d > kInt16Max ? kInt16Max : (d < -kInt16Max ? -kInt16Max : d);
    return static_cast<int16_t>(d >= 0.0f ? d + 0.5f : d - 0.5f);
}

constexpr float deciHzToHz(int16_t deciHz) { return static_cast<float>(deciHz) / 10.0f; }

} // namespace ssl::fw
