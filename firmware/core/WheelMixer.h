#pragma once
// Robot-frame velocity -> wheel speeds with the wheel velocity coupling
// matrix kappa (thesis eqs. 5.29, 5.30):
//
//   w_v,n = cos(Psi_n) vx + sin(Psi_n) vy + R omega      [m/s, wheel rim]
//
// then rim speed -> Hall frequency: wheel rev/s = w_v / (2 pi r), motor rev/s
// = gear x wheel rev/s, Hall Hz = pole pairs x motor rev/s (eq. 3.4).
#include "firmware/core/RobotGeometry.h"

namespace ssl::fw {

class WheelMixer
{
public:
    static constexpr int kWheels = RobotGeometry::kWheels;

    explicit WheelMixer(const RobotGeometry& geometry = {});

    // eq. 5.29. vx, vy [m/s], omega [rad/s] -> rim speeds [m/s].
    void rimSpeeds(float vx, float vy, float omega, float outMps[kWheels]) const;
    // rimSpeeds converted to Hall Hz and scaled down uniformly if any wheel
    // exceeds maxHallHz. Returns true if it had to scale.
    bool hallSetpoints(float vx, float vy, float omega, float outHz[kWheels]) const;

    float rimSpeedToHallHz(float rimMps) const { return rimMps * m_hallHzPerMps; }
    float hallHzToRimSpeed(float hallHz) const { return hallHz / m_hallHzPerMps; }
    // kappa row n = (cos Psi_n, sin Psi_n, 1); third column multiplies R omega.
    float kappa(int wheel, int column) const { return m_kappa[wheel][column]; }
    const RobotGeometry& geometry() const { return m_geometry; }

private:
    RobotGeometry m_geometry;
    float m_kappa[kWheels][3] = {};
    float m_hallHzPerMps = 0.0f;
};

} // namespace ssl::fw
