#include "motion/OmniKinematics.h"

#include "core/Angle.h"

#include <Eigen/LU>

#include <cmath>

namespace ssl::motion {

namespace {
constexpr double kSecondsPerMinute = 60.0;
} // namespace

OmniKinematics::OmniKinematics(const fw::RobotGeometry &geometry)
    : m_geometry(geometry)
{
    for (int n = 0; n < 4; ++n) {
        const double psi = static_cast<double>(geometry.wheelAngleDeg[n]) * kPi / 180.0;
        m_kappa(n, 0) = std::cos(psi);
        m_kappa(n, 1) = std::sin(psi);
        m_kappa(n, 2) = 1.0;
    }
    m_kappaPinv = (m_kappa.transpose() * m_kappa).inverse() * m_kappa.transpose();
}

OmniKinematics::WheelVector OmniKinematics::rimSpeeds(const BodyVelocity &v) const
{
    const double R = static_cast<double>(m_geometry.wheelDistanceM);
    return m_kappa * Eigen::Vector3d(v.x(), v.y(), R * v.z());
}

OmniKinematics::BodyVelocity OmniKinematics::bodyVelocity(const WheelVector &rim_mps) const
{
    Eigen::Vector3d v = m_kappaPinv * rim_mps;
    v.z() /= static_cast<double>(m_geometry.wheelDistanceM);
    return v;
}

double OmniKinematics::slipResidual(const WheelVector &rim_mps) const
{
    const Eigen::Vector3d vr = m_kappaPinv * rim_mps;
    return (rim_mps - m_kappa * vr).norm();
}

double OmniKinematics::rimSpeedToMotorRpm(double rim_mps) const
{
    const double wheelRevPerS = rim_mps / (2.0 * kPi * static_cast<double>(m_geometry.wheelRadiusM));
    return wheelRevPerS * static_cast<double>(m_geometry.gearRatio) * kSecondsPerMinute;
}

double OmniKinematics::motorRpmToRimSpeed(double rpm) const
{
    return rpm / kSecondsPerMinute / static_cast<double>(m_geometry.gearRatio) * 2.0 * kPi *
           static_cast<double>(m_geometry.wheelRadiusM);
}

double OmniKinematics::hallHzToRimSpeed(double hallHz) const
{
    // Hall Hz = pole pairs × motor rev/s (thesis eq. 3.3).
    return motorRpmToRimSpeed(hallHz / static_cast<double>(m_geometry.polePairs) * kSecondsPerMinute);
}

OmniKinematics::WheelVector OmniKinematics::motorRpm(const BodyVelocity &v) const
{
    WheelVector rim = rimSpeeds(v);
    for (int n = 0; n < 4; ++n)
        rim[n] = rimSpeedToMotorRpm(rim[n]);
    return rim;
}

OmniKinematics::BodyVelocity OmniKinematics::bodyVelocityFromHall(const WheelVector &hallHz) const
{
    WheelVector rim;
    for (int n = 0; n < 4; ++n)
        rim[n] = hallHzToRimSpeed(hallHz[n]);
    return bodyVelocity(rim);
}

} // namespace ssl::motion
