#include "firmware/core/WheelMixer.h"

#include <math.h>

namespace ssl::fw {

namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kDegToRad = kPi / 180.0f;
}

WheelMixer::WheelMixer(const RobotGeometry& geometry)
    : m_geometry(geometry)
{
    for (int n = 0; n < kWheels; ++n) {
        const float psi = m_geometry.wheelAngleDeg[n] * kDegToRad;
        m_kappa[n][0] = cosf(psi);
        m_kappa[n][1] = sinf(psi);
        m_kappa[n][2] = 1.0f;
    }
    m_hallHzPerMps = m_geometry.gearRatio * m_geometry.polePairs / (2.0f * kPi * m_geometry.wheelRadiusM);
}

void WheelMixer::rimSpeeds(float vx, float vy, float omega, float outMps[kWheels]) const
{
    const float rOmega = m_geometry.wheelDistanceM * omega;
    for (int n = 0; n < kWheels; ++n) {
        outMps[n] = m_kappa[n][0] * vx + m_kappa[n][1] * vy + m_kappa[n][2] * rOmega; // eq. 5.29
    }
}

bool WheelMixer::hallSetpoints(float vx, float vy, float omega, float outHz[kWheels]) const
{
    float rim[kWheels];
    rimSpeeds(vx, vy, omega, rim);
    float largest = 0.0f;
    for (int n = 0; n < kWheels; ++n) {
        outHz[n] = rimSpeedToHallHz(rim[n]);
        const float magnitude = fabsf(outHz[n]);
        if (magnitude > largest) {
            largest = magnitude;
        }
    }
    if (largest <= m_geometry.maxHallHz) {
        return false;
    }
    const float scale = m_geometry.maxHallHz / largest;
    for (int n = 0; n < kWheels; ++n) {
        outHz[n] *= scale;
    }
    return true;
}

} // namespace ssl::fw
