#include "sim/SimBall.h"

#include "sim/GoalWalls.h"

#include <cmath>

namespace ssl::sim {

namespace {
// The centre slows at μs g, the rolling speed ω r grows at (5/2) μs g
// (torque μs m g r on I = 2/5 m r²): the slip closes at 7/2 μs g.
constexpr double kSpinUpPerDeceleration = 2.5;
} // namespace

void SimBall::place(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity)
{
    m_position = position;
    m_position.z() = std::max(position.z(), kRadius_m);
    m_velocity = velocity;
    m_rolling = velocity.head<2>();
}

void SimBall::kick(const Eigen::Vector3d &velocity)
{
    m_velocity = velocity;
    m_rolling = Eigen::Vector2d::Zero();
}

void SimBall::slide(double dt)
{
    const Eigen::Vector2d v0 = m_velocity.head<2>();
    const Eigen::Vector2d slip = v0 - m_rolling;
    const double a = m_params.slidingDeceleration_mps2;
    const double closing = (1.0 + kSpinUpPerDeceleration) * a; // d|slip|/dt
    const double slipSpeed = slip.norm();
    if (!(a > 0.0)) { // no sliding phase: it rolls on at the speed it has
        m_rolling = v0;
        roll(dt);
        return;
    }
    if (slipSpeed <= closing * dt) {
        // The slip ends within this step: the common speed conserves the
        // angular momentum about the contact point, v = (5 v + 2 u) / 7.
        const double tSlide = slipSpeed / closing;
        const Eigen::Vector2d dir = slipSpeed > 0.0 ? Eigen::Vector2d(slip / slipSpeed) : Eigen::Vector2d::Zero();
        const Eigen::Vector2d vMatch = v0 - dir * a * tSlide; // = (5 v0 + 2 u0) / 7
        m_position.head<2>() += 0.5 * (v0 + vMatch) * tSlide;
        m_velocity.head<2>() = vMatch;
        m_rolling = vMatch;
        roll(dt - tSlide);
        return;
    }
    const Eigen::Vector2d dir = slip / slipSpeed;
    const Eigen::Vector2d v = v0 - dir * a * dt;
    m_position.head<2>() += 0.5 * (v0 + v) * dt; // exact for a constant deceleration
    m_velocity.head<2>() = v;
    m_rolling += dir * kSpinUpPerDeceleration * a * dt;
}

void SimBall::roll(double dt)
{
    // Constant deceleration against the direction of motion, to rest.
    Eigen::Vector2d v = m_velocity.head<2>();
    const double speed = v.norm();
    const double dv = m_params.rollingDeceleration_mps2 * dt;
    v = speed <= dv ? Eigen::Vector2d::Zero() : Eigen::Vector2d(v * (1.0 - dv / speed));
    if (speed > 0.0 && speed <= dv) // stops within the step: v²/(2a), not a full step's travel
        m_position.head<2>() += 0.5 * m_velocity.head<2>() * (speed / m_params.rollingDeceleration_mps2);
    else
        m_position.head<2>() += 0.5 * (m_velocity.head<2>() + v) * dt; // trapezoidal: exact v²/(2a)
    m_velocity.head<2>() = v;
    m_rolling = v;
}

void SimBall::step(double dt, double wallX, double wallY, const GoalWalls *goals)
{
    if (m_position.z() > kRadius_m + 1e-9 || m_velocity.z() > 0.0) {
        // In the air: ballistic; the spin stays as it was.
        m_velocity.z() -= kGravity_mps2 * dt;
        m_position += m_velocity * dt;
        if (m_position.z() < kRadius_m) {
            m_position.z() = kRadius_m;
            m_velocity.z() = -m_velocity.z() * m_params.floorRestitution;
            if (m_velocity.z() < 0.3) // too small a hop to fly again: it slides, then rolls
                m_velocity.z() = 0.0;
        }
    } else {
        m_velocity.z() = 0.0;
        m_position.z() = kRadius_m;
        if ((m_velocity.head<2>() - m_rolling).norm() > 0.0)
            slide(dt);
        else
            roll(dt);
    }
    // Walls: the normal component reverses times the restitution, and so
    // does the spin's (the wall's own friction is not modelled).
    const double limX = wallX - kRadius_m, limY = wallY - kRadius_m;
    if (std::abs(m_position.x()) > limX) {
        m_position.x() = std::copysign(limX, m_position.x());
        if (m_velocity.x() * m_position.x() > 0.0) {
            m_velocity.x() = -m_velocity.x() * m_params.wallRestitution;
            m_rolling.x() = -m_rolling.x() * m_params.wallRestitution;
        }
    }
    if (std::abs(m_position.y()) > limY) {
        m_position.y() = std::copysign(limY, m_position.y());
        if (m_velocity.y() * m_position.y() > 0.0) {
            m_velocity.y() = -m_velocity.y() * m_params.wallRestitution;
            m_rolling.y() = -m_rolling.y() * m_params.wallRestitution;
        }
    }
    if (goals && m_position.z() - kRadius_m < goals->height_m()) {
        Eigen::Vector2d p = m_position.head<2>(), v = m_velocity.head<2>();
        if (goals->push(p, kRadius_m, m_params.goalRestitution, {&v, &m_rolling})) {
            m_position.head<2>() = p;
            m_velocity.head<2>() = v;
        }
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
