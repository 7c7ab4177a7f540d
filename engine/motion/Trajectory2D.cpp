#include "motion/Trajectory2D.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kEdge_rad = 1e-4; // keep both axes a sliver of the limits (no zero acceleration)
constexpr double kMinBracket_rad = 1e-4; // no root inside (a jump in tx − ty): stop here
} // namespace

Trajectory2D::Trajectory2D(const Eigen::Vector2d &p0, const Eigen::Vector2d &v0, const Eigen::Vector2d &target,
                           const TrajectoryLimits &L)
{
    const double vMax = L.maxSpeed_mps, aAcc = L.maxAcceleration_mps2, aDec = L.maxDeceleration_mps2;
    const double speed0 = v0.norm();
    const double vx0 = std::abs(v0.x()), vy0 = std::abs(v0.y());
    // The speed split β ∈ [βlo, βhi] keeps each axis's cap ≥ its start speed:
    // cos β ≥ |vx0|/v, sin β ≥ |vy0|/v (non-empty iff |v0| ≤ v). Faster than
    // v: the caps along v0's direction, so both axes only slow down.
    double betaLo = kEdge_rad, betaHi = kHalfPi - kEdge_rad, capSpeed = vMax;
    if (speed0 > vMax) {
        betaLo = betaHi = std::clamp(std::atan2(vy0, vx0), kEdge_rad, kHalfPi - kEdge_rad);
    } else if (speed0 > 0.0) {
        betaLo = std::max(betaLo, std::asin(std::min(1.0, vy0 / vMax)));
        betaHi = std::min(betaHi, std::acos(std::min(1.0, vx0 / vMax)));
        if (betaLo > betaHi)
            betaLo = betaHi = 0.5 * (betaLo + betaHi); // rounding at |v0| = v
    }
    auto times = [&](double alpha, double &tx, double &ty) {
        const double beta = std::clamp(alpha, betaLo, betaHi);
        const double c = std::cos(alpha), s = std::sin(alpha);
        tx = BangBang1D::duration(p0.x(), v0.x(), target.x(), capSpeed * std::cos(beta), aAcc * c, aDec * c);
        ty = BangBang1D::duration(p0.y(), v0.y(), target.y(), capSpeed * std::sin(beta), aAcc * s, aDec * s);
    };

    // Start where a move from rest is exact, then a safeguarded fixed-point
    // search on tx = ty: with T ∝ 1/share (speed-limited moves) the split
    // that equalises the times is tan α' = (ty/tx)·tan α; the proposal is
    // kept inside the bracket [lo, hi] of the sign change (tx grows with α,
    // ty shrinks), else bisected. The best split seen is kept (the
    // difference need not be monotonic for moving starts).
    const Eigen::Vector2d d = target - p0;
    double alpha = std::clamp(std::atan2(std::abs(d.y()), std::abs(d.x())), kEdge_rad, kHalfPi - kEdge_rad);
    double tx, ty;
    times(alpha, tx, ty);
    double best = alpha, bestTime = std::max(tx, ty);
    double lo = kEdge_rad, hi = kHalfPi - kEdge_rad;
    double prevAlpha = 0.0, prevF = 0.0;
    for (int i = 0; i < kMaxSyncIterations && std::abs(tx - ty) > kSyncTolerance_s && hi - lo > kMinBracket_rad; ++i) {
        const double f = tx - ty;
        if (f > 0.0)
            hi = alpha;
        else
            lo = alpha;
        // First the fixed point, then secant steps; bisect when they leave the bracket.
        double next = i == 0 || f == prevF ? std::atan2(ty * std::sin(alpha), tx * std::cos(alpha))
                                           : alpha - f * (alpha - prevAlpha) / (f - prevF);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        prevAlpha = alpha;
        prevF = f;
        alpha = next;
        times(alpha, tx, ty);
        if (std::max(tx, ty) < bestTime) {
            bestTime = std::max(tx, ty);
            best = alpha;
        }
    }
    m_alpha = best;
    const double beta = std::clamp(best, betaLo, betaHi);
    const double c = std::cos(best), s = std::sin(best);
    m_x = BangBang1D(p0.x(), v0.x(), target.x(), capSpeed * std::cos(beta), aAcc * c, aDec * c);
    m_y = BangBang1D(p0.y(), v0.y(), target.y(), capSpeed * std::sin(beta), aAcc * s, aDec * s);
}

Trajectory2D Trajectory2D::braking(const Eigen::Vector2d &p0, const Eigen::Vector2d &v0, const TrajectoryLimits &L)
{
    Trajectory2D t;
    const double speed = v0.norm();
    const double aDec = L.maxDeceleration_mps2;
    if (speed <= 0.0) {
        t.m_x = BangBang1D(p0.x(), 0.0, p0.x(), 1.0, 1.0, 1.0);
        t.m_y = BangBang1D(p0.y(), 0.0, p0.y(), 1.0, 1.0, 1.0);
        return t;
    }
    // Each axis brakes at aDec·|v_i|/|v|: both stop together after |v|/aDec,
    // on the stopping point p0 + v0·|v0|/2aDec.
    const Eigen::Vector2d stop = p0 + v0 * speed / (2.0 * aDec);
    const double cx = std::abs(v0.x()) / speed, cy = std::abs(v0.y()) / speed;
    const double vCap = std::max(speed, L.maxSpeed_mps);
    t.m_x = BangBang1D(p0.x(), v0.x(), stop.x(), vCap * cx, L.maxAcceleration_mps2 * cx, aDec * cx);
    t.m_y = BangBang1D(p0.y(), v0.y(), stop.y(), vCap * cy, L.maxAcceleration_mps2 * cy, aDec * cy);
    t.m_alpha = std::atan2(cy, cx);
    return t;
}

} // namespace ssl::motion
