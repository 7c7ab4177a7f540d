#pragma once

#include "motion/BangBang1D.h"
#include "motion/TrajectoryLimits.h"

#include <Eigen/Core>

namespace ssl::motion {

// A time-optimal-in-practice 2-D move to rest at a target: two BangBang1D
// profiles, x and y, synchronised to arrive together. The acceleration is
// split between the axes by an angle α (x gets a·cos α, y gets a·sin α) found
// by bisection on the difference of the axes' arrival times; the speed limit
// is split by an angle β (v·cos β, v·sin β) kept as close to α as the start
// velocity allows (each axis's cap at least its start speed), so in the
// plane |v| ≤ v_max whenever the start is within it (no √2 over v_max), and
// never more than the start speed otherwise; |a| ≤ maxDeceleration and the
// speed-increasing part of a ≤ maxAcceleration (Cauchy–Schwarz on the split).
// From rest the split is exact: α = atan2(|Δy|, |Δx|) and the move takes the
// 1-D time-optimal time of the straight line.
class Trajectory2D
{
public:
    Trajectory2D() = default; // at rest at the origin
    Trajectory2D(const Eigen::Vector2d &p0_m, const Eigen::Vector2d &v0_mps, const Eigen::Vector2d &target_m,
                 const TrajectoryLimits &limits);
    // Straight full braking to rest along the current velocity (|a| = maxDeceleration).
    static Trajectory2D braking(const Eigen::Vector2d &p0_m, const Eigen::Vector2d &v0_mps,
                                const TrajectoryLimits &limits);

    Eigen::Vector2d position(double t_s) const { return {m_x.position(t_s), m_y.position(t_s)}; }
    Eigen::Vector2d velocity(double t_s) const { return {m_x.velocity(t_s), m_y.velocity(t_s)}; }
    Eigen::Vector2d acceleration(double t_s) const { return {m_x.acceleration(t_s), m_y.acceleration(t_s)}; }
    double totalTime() const { return std::max(m_x.totalTime(), m_y.totalTime()); }
    Eigen::Vector2d finalPosition() const { return {m_x.target(), m_y.target()}; }
    // The axis-aligned box the whole move stays in.
    void bounds(Eigen::Vector2d &lo, Eigen::Vector2d &hi) const
    {
        m_x.range(lo.x(), hi.x());
        m_y.range(lo.y(), hi.y());
    }
    const BangBang1D &x() const { return m_x; }
    const BangBang1D &y() const { return m_y; }
    double accelerationSplit_rad() const { return m_alpha; }

    // Bisection steps of the synchronisation (each: two 1-D durations) and its tolerance.
    static constexpr int kMaxSyncIterations = 20;
    static constexpr double kSyncTolerance_s = 1e-4;

private:
    BangBang1D m_x, m_y;
    double m_alpha = 0.0;
};

} // namespace ssl::motion
