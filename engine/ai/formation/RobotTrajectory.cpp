#include "RobotTrajectory.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

RobotTrajectory::RobotTrajectory(Points2 waypoints, double startTime, double maxSpeed, double maxAcceleration)
    : m_waypoints(std::move(waypoints)), m_startTime(startTime), m_vMax(maxSpeed), m_aMax(maxAcceleration)
{
    double t = startTime;
    for (size_t k = 0; k + 1 < m_waypoints.size(); ++k) {
        m_segmentStart.push_back(t);
        t += duration((m_waypoints[k + 1] - m_waypoints[k]).norm());
    }
    m_endTime = t;
}

double RobotTrajectory::duration(double L) const
{
    if (L <= 0.0)
        return 0.0;
    if (L >= m_vMax * m_vMax / m_aMax) // reaches top speed
        return 2.0 * m_vMax / m_aMax + (L - m_vMax * m_vMax / m_aMax) / m_vMax;
    return 2.0 * std::sqrt(L / m_aMax);
}

void RobotTrajectory::profile(double L, double tau, double &s, double &v) const
{
    const double T = duration(L);
    tau = std::clamp(tau, 0.0, T);
    const double vPeak = std::min(m_vMax, std::sqrt(L * m_aMax));
    const double tAcc = vPeak / m_aMax;
    if (tau < tAcc) {
        s = 0.5 * m_aMax * tau * tau;
        v = m_aMax * tau;
    } else if (tau <= T - tAcc) {
        s = 0.5 * m_aMax * tAcc * tAcc + vPeak * (tau - tAcc);
        v = vPeak;
    } else {
        const double r = T - tau;
        s = L - 0.5 * m_aMax * r * r;
        v = m_aMax * r;
    }
}

Eigen::Vector2d RobotTrajectory::positionAt(double t) const
{
    if (m_waypoints.empty())
        return Eigen::Vector2d::Zero();
    if (t <= m_startTime || m_segmentStart.empty())
        return m_waypoints.front();
    for (size_t k = m_segmentStart.size(); k-- > 0;) {
        if (t >= m_segmentStart[k]) {
            const Eigen::Vector2d d = m_waypoints[k + 1] - m_waypoints[k];
            const double L = d.norm();
            if (L <= 0.0)
                return m_waypoints[k + 1];
            double s = 0, v = 0;
            profile(L, t - m_segmentStart[k], s, v);
            return m_waypoints[k] + d * (s / L);
        }
    }
    return m_waypoints.front();
}

Eigen::Vector2d RobotTrajectory::velocityAt(double t) const
{
    if (m_segmentStart.empty() || t <= m_startTime || t >= m_endTime)
        return Eigen::Vector2d::Zero();
    for (size_t k = m_segmentStart.size(); k-- > 0;) {
        if (t >= m_segmentStart[k]) {
            const Eigen::Vector2d d = m_waypoints[k + 1] - m_waypoints[k];
            const double L = d.norm();
            if (L <= 0.0)
                return Eigen::Vector2d::Zero();
            double s = 0, v = 0;
            profile(L, t - m_segmentStart[k], s, v);
            return d * (v / L);
        }
    }
    return Eigen::Vector2d::Zero();
}

double RobotTrajectory::speedBoundAfter(double t, double dt) const
{
    if (t + dt <= m_startTime || t >= m_endTime)
        return 0.0;
    return std::min(m_vMax, velocityAt(t).norm() + m_aMax * dt);
}

double RobotTrajectory::length() const
{
    double s = 0.0;
    for (size_t k = 0; k + 1 < m_waypoints.size(); ++k)
        s += (m_waypoints[k + 1] - m_waypoints[k]).norm();
    return s;
}

} // namespace ssl::ai
