#include "sim/SimBall.h"

#include <cmath>

namespace ssl::sim {

void SimBall::place(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity)
{
    m_position = position;
    m_position.z() = std::max(position.z(), kRadius_m);
    m_velocity = velocity;
}

void SimBall::step(double dt, double wallX, double wallY)
{
    if (m_position.z() > kRadius_m + 1e-9 || m_velocity.z() > 0.0) {
        // In the air: ballistic.
        m_velocity.z() -= kGravity_mps2 * dt;
        m_position += m_velocity * dt;
        if (m_position.z() < kRadius_m) {
            m_position.z() = kRadius_m;
            m_velocity.z() = -m_velocity.z() * m_params.floorRestitution;
            if (m_velocity.z() < 0.3) // too small a hop to fly again: it rolls
                m_velocity.z() = 0.0;
        }
    } else {
        // Rolling: constant deceleration against the direction of motion, to rest.
        Eigen::Vector2d v = m_velocity.head<2>();
        const double speed = v.norm();
        const double dv = m_params.rollingDeceleration_mps2 * dt;
        v = speed <= dv ? Eigen::Vector2d::Zero() : Eigen::Vector2d(v * (1.0 - dv / speed));
        // Trapezoidal position update keeps the stopping distance exact: v²/(2a).
        m_position.head<2>() += 0.5 * (m_velocity.head<2>() + v) * dt;
        m_velocity.head<2>() = v;
        m_velocity.z() = 0.0;
        m_position.z() = kRadius_m;
    }
    // Walls.
    const double limX = wallX - kRadius_m, limY = wallY - kRadius_m;
    if (std::abs(m_position.x()) > limX) {
        m_position.x() = std::copysign(limX, m_position.x());
        if (m_velocity.x() * m_position.x() > 0.0)
            m_velocity.x() = -m_velocity.x() * m_params.wallRestitution;
    }
    if (std::abs(m_position.y()) > limY) {
        m_position.y() = std::copysign(limY, m_position.y());
        if (m_velocity.y() * m_position.y() > 0.0)
            m_velocity.y() = -m_velocity.y() * m_params.wallRestitution;
    }
}

BallTruth SimBall::truth() const
{
    BallTruth b;
    b.position_m = m_position;
    b.velocity_mps = m_velocity;
    b.radius_m = kRadius_m;
    return b;
}

} // namespace ssl::sim
