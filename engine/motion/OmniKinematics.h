#pragma once

#include "firmware/core/RobotGeometry.h"

#include <Eigen/Core>

namespace ssl::motion {

// Kinematics of the four-wheel omni robot (thesis 5.2). The wheel velocity
// coupling matrix κ (eq. 5.29/5.30) maps the robot-frame velocity
// (vx, vy, Rω) to the four wheel rim speeds; its pseudo-inverse estimates the
// body velocity from measured wheel speeds in the least-squares sense (four
// wheels, three degrees of freedom: the residual shows wheel slip).
// Uses the firmware's RobotGeometry, so station and robot mix identically.
class OmniKinematics
{
public:
    using WheelVector = Eigen::Vector4d;
    using BodyVelocity = Eigen::Vector3d; // vx [m/s], vy [m/s], ω [rad/s], robot frame

    explicit OmniKinematics(const fw::RobotGeometry &geometry = {});

    // κ, rows (cos Ψn, sin Ψn, 1): eq. 5.29. The third column multiplies Rω.
    const Eigen::Matrix<double, 4, 3> &kappa() const { return m_kappa; }
    // (κᵀκ)⁻¹κᵀ: wheel rim speeds → (vx, vy, Rω).
    const Eigen::Matrix<double, 3, 4> &kappaPseudoInverse() const { return m_kappaPinv; }

    WheelVector rimSpeeds(const BodyVelocity &v) const;         // [m/s]
    BodyVelocity bodyVelocity(const WheelVector &rim_mps) const; // least squares
    // |w − κ v̂|: how far the four measured wheels are from any rigid motion.
    double slipResidual(const WheelVector &rim_mps) const;

    // Rim speed ↔ motor shaft speed and Hall frequency (thesis eqs. 3.3–3.4).
    double rimSpeedToMotorRpm(double rim_mps) const;
    double motorRpmToRimSpeed(double rpm) const;
    double hallHzToRimSpeed(double hallHz) const;
    WheelVector motorRpm(const BodyVelocity &v) const;
    BodyVelocity bodyVelocityFromHall(const WheelVector &hallHz) const;

    const fw::RobotGeometry &geometry() const { return m_geometry; }

private:
    fw::RobotGeometry m_geometry;
    Eigen::Matrix<double, 4, 3> m_kappa;
    Eigen::Matrix<double, 3, 4> m_kappaPinv;
};

} // namespace ssl::motion
