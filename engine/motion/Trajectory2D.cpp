#include "motion/Trajectory2D.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kEdge_rad = 1e-4; // keep both axes a sliver of the limits (no zero acceleration)
constexpr double kMinBracket = 1e-4; // in cos α: no root inside (a jump in tx − ty), stop here
} // namespace

Trajectory2D::Trajectory2D(const Eigen::Vector2d &p0, const Eigen::Vector2d &v0, const Eigen::Vector2d &target,
                           const TrajectoryLimits &L)
{
    // Everything in c = cos α (s = sin α = √(1 − c²)): no trigonometry in the search.
    const double vMax = L.maxSpeed_mps, aAcc = L.maxAcceleration_mps2, aDec = L.maxDeceleration_mps2;
    const double speed0 = v0.norm();
    const double vx0 = std::abs(v0.x()), vy0 = std::abs(v0.y());
    const double cEdgeLo = std::sin(kEdge_rad), cEdgeHi = std::cos(kEdge_rad);
    // The speed split β: cos β ∈ [cbLo, cbHi] keeps each axis's cap ≥ its
    // start speed: cos β ≥ |vx0|/v, sin β ≥ |vy0|/v (non-empty iff |v0| ≤ v).
    // Faster than v: the caps along v0's direction, so both axes only slow down.
    double cbLo = cEdgeLo, cbHi = cEdgeHi;
    if (speed0 > vMax) {
        cbLo = cbHi = std::clamp(vx0 / speed0, cEdgeLo, cEdgeHi);
    } else if (speed0 > 0.0) {
        cbLo = std::max(cbLo, vx0 / vMax);
        cbHi = std::min(cbHi, std::sqrt(std::max(0.0, 1.0 - (vy0 / vMax) * (vy0 / vMax))));
        if (cbLo > cbHi)
            cbLo = cbHi = 0.5 * (cbLo + cbHi); // rounding at |v0| = v
    }
    auto sine = [](double c) { return std::sqrt(std::max(0.0, 1.0 - c * c)); };
    auto times = [&](double c, double &tx, double &ty) {
        const double cb = std::clamp(c, cbLo, cbHi), s = sine(c);
        tx = BangBang1D::duration(p0.x(), v0.x(), target.x(), vMax * cb, aAcc * c, aDec * c);
        ty = BangBang1D::duration(p0.y(), v0.y(), target.y(), vMax * sine(cb), aAcc * s, aDec * s);
    };

    // Start where a move from rest is exact (cos α = |Δx|/|Δ|), then a
    // safeguarded search on tx = ty: first the fixed point of T ∝ 1/share
    // (speed-limited moves: tan α' = (ty/tx)·tan α), then secant steps, kept
    // inside the bracket of the sign change (tx shrinks as c grows, ty
    // grows), else bisected. The best split seen is kept (the difference
    // need not be monotonic for moving starts).
    const Eigen::Vector2d d = target - p0;
    const double distance = d.norm();
    double c = std::clamp(distance > 0.0 ? std::abs(d.x()) / distance : std::sqrt(0.5), cEdgeLo, cEdgeHi);
    double tx, ty;
    times(c, tx, ty);
    double best = c, bestTime = std::max(tx, ty);
    double lo = cEdgeLo, hi = cEdgeHi, prevC = 0.0, prevF = 0.0;
    for (int i = 0; i < kMaxSyncIterations && std::abs(tx - ty) > kSyncTolerance_s && hi - lo > kMinBracket; ++i) {
        const double f = tx - ty;
        if (f > 0.0)
            lo = c; // x too slow: more for x
        else
            hi = c;
        double next;
        if (i == 0 || f == prevF) {
            const double a = tx * c, b = ty * sine(c);
            next = a / std::sqrt(a * a + b * b);
        } else {
            next = c - f * (c - prevC) / (f - prevF);
        }
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        prevC = c;
        prevF = f;
        c = next;
        times(c, tx, ty);
        if (std::max(tx, ty) < bestTime) {
            bestTime = std::max(tx, ty);
            best = c;
        }
    }
    m_alpha = std::atan2(sine(best), best);
    const double cb = std::clamp(best, cbLo, cbHi), s = sine(best);
    m_x = BangBang1D(p0.x(), v0.x(), target.x(), vMax * cb, aAcc * best, aDec * best);
    m_y = BangBang1D(p0.y(), v0.y(), target.y(), vMax * sine(cb), aAcc * s, aDec * s);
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
