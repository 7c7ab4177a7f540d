#pragma once

#include "motion/Trajectory2D.h"

#include <Eigen/Core>

#include <limits>

namespace ssl::motion {

// What the planner hands out: either one Trajectory2D to the goal (direct,
// or braking), or a detour: a Trajectory2D towards a sub-destination
// followed, from its state at the switch time, by a Trajectory2D on to the
// goal. Sample-able at any t ≥ 0 (t = 0: the planning instant); after
// totalTime() it rests at its final position.
class PlannedTrajectory
{
public:
    PlannedTrajectory() = default;
    explicit PlannedTrajectory(const Trajectory2D &direct) : m_first(direct) {}
    PlannedTrajectory(const Trajectory2D &first, double switch_s, const Trajectory2D &second)
        : m_first(first), m_switch_s(switch_s), m_second(second), m_twoLegs(true)
    {
    }

    Eigen::Vector2d position(double t_s) const
    {
        return t_s < m_switch_s ? m_first.position(t_s) : m_second.position(t_s - m_switch_s);
    }
    Eigen::Vector2d velocity(double t_s) const
    {
        return t_s < m_switch_s ? m_first.velocity(t_s) : m_second.velocity(t_s - m_switch_s);
    }
    Eigen::Vector2d acceleration(double t_s) const
    {
        return t_s < m_switch_s ? m_first.acceleration(t_s) : m_second.acceleration(t_s - m_switch_s);
    }
    double totalTime() const { return m_twoLegs ? m_switch_s + m_second.totalTime() : m_first.totalTime(); }
    Eigen::Vector2d finalPosition() const { return m_twoLegs ? m_second.finalPosition() : m_first.finalPosition(); }

    // An axis-aligned box the trajectory stays in (for a detour, the union of
    // both legs' whole moves: conservative).
    void bounds(Eigen::Vector2d &lo, Eigen::Vector2d &hi) const
    {
        m_first.bounds(lo, hi);
        if (m_twoLegs) {
            Eigen::Vector2d lo2, hi2;
            m_second.bounds(lo2, hi2);
            lo = lo.cwiseMin(lo2);
            hi = hi.cwiseMax(hi2);
        }
    }

    bool hasTwoLegs() const { return m_twoLegs; }
    double switchTime_s() const { return m_switch_s; } // +inf for one leg
    const Trajectory2D &first() const { return m_first; }
    const Trajectory2D &second() const { return m_second; }

private:
    Trajectory2D m_first;
    double m_switch_s = std::numeric_limits<double>::infinity();
    Trajectory2D m_second;
    bool m_twoLegs = false;
};

} // namespace ssl::motion
