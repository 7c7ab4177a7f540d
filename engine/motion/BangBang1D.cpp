#include "motion/BangBang1D.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

namespace {
constexpr double kMinRate = 1e-9; // accelerations and speeds are clamped above this (no division by zero)
// A stopping distance this much past the target is rounding, not an overshoot.
constexpr double kStopSlack_m = 1e-9;

struct Builder
{
    std::array<double, 4> *durations;
    std::array<double, 4> *accelerations;
    int count = 0;
    void push(double duration, double acceleration)
    {
        if (duration <= 0.0 || count >= 4)
            return;
        (*durations)[static_cast<size_t>(count)] = duration;
        (*accelerations)[static_cast<size_t>(count)] = acceleration;
        ++count;
    }
};

// Forward move over distance d ≥ 0 from speed u0 ≥ 0 that can stop in time
// (u0² / 2aDec ≤ d). sign flips the accelerations (coming back).
void forward(Builder &b, double d, double u0, double vMax, double aAcc, double aDec, double sign)
{
    if (u0 > vMax) {
        // Overspeed: brake to vMax, cruise, brake to rest (the cruise is the
        // slack between the stopping distance and d).
        const double cruise = std::max(0.0, d - u0 * u0 / (2.0 * aDec));
        b.push((u0 - vMax) / aDec, -sign * aDec);
        b.push(cruise / vMax, 0.0);
        b.push(vMax / aDec, -sign * aDec);
        return;
    }
    // Triangle: (vp² − u0²)/2aAcc + vp²/2aDec = d.
    const double vp2 = (2.0 * aAcc * aDec * d + aDec * u0 * u0) / (aAcc + aDec);
    const double vp = std::sqrt(std::max(vp2, u0 * u0));
    if (vp <= vMax) {
        b.push((vp - u0) / aAcc, sign * aAcc);
        b.push(vp / aDec, -sign * aDec);
        return;
    }
    // Trapezoid: up to vMax, cruise, down to rest.
    const double cruise = std::max(0.0, d - (vMax * vMax - u0 * u0) / (2.0 * aAcc) - vMax * vMax / (2.0 * aDec));
    b.push((vMax - u0) / aAcc, sign * aAcc);
    b.push(cruise / vMax, 0.0);
    b.push(vMax / aDec, -sign * aDec);
}
} // namespace

int BangBang1D::phases(double distance, double v0, double vMax, double aAcc, double aDec, Phases &out)
{
    vMax = std::max(vMax, kMinRate);
    aAcc = std::max(aAcc, kMinRate);
    aDec = std::max(aDec, kMinRate);
    // Work with the target ahead (d ≥ 0); s restores the sign.
    const double s = distance < 0.0 ? -1.0 : 1.0;
    double d = s * distance;
    const double u0 = s * v0;
    std::array<double, 4> durations{}, accelerations{};
    Builder b{&durations, &accelerations};
    if (u0 < 0.0) {
        // Moving away: brake to rest (travelling u0²/2aDec further away), then the move from rest.
        b.push(-u0 / aDec, aDec);
        d += u0 * u0 / (2.0 * aDec);
        forward(b, d, 0.0, vMax, aAcc, aDec, 1.0);
    } else {
        const double stopping = u0 * u0 / (2.0 * aDec);
        if (stopping > d + kStopSlack_m) {
            // Cannot stop in time: brake to rest past the target, come back from rest.
            b.push(u0 / aDec, -aDec);
            forward(b, stopping - d, 0.0, vMax, aAcc, aDec, -1.0);
        } else {
            forward(b, d, u0, vMax, aAcc, aDec, 1.0);
        }
    }
    for (int i = 0; i < b.count; ++i)
        out[static_cast<size_t>(i)] = {durations[static_cast<size_t>(i)], s * accelerations[static_cast<size_t>(i)]};
    return b.count;
}

// The same cases as phases(), summing the durations only (the hot path of
// the 2-D synchronisation).
double BangBang1D::duration(double x0, double v0, double target, double vMax, double aAcc, double aDec)
{
    vMax = std::max(vMax, kMinRate);
    aAcc = std::max(aAcc, kMinRate);
    aDec = std::max(aDec, kMinRate);
    const double distance = target - x0;
    const double s = distance < 0.0 ? -1.0 : 1.0;
    double d = s * distance, u0 = s * v0, t = 0.0;
    if (u0 < 0.0) {
        t = -u0 / aDec;
        d += u0 * u0 / (2.0 * aDec);
        u0 = 0.0;
    } else {
        const double stopping = u0 * u0 / (2.0 * aDec);
        if (stopping > d + kStopSlack_m) {
            t = u0 / aDec;
            d = stopping - d;
            u0 = 0.0;
        }
    }
    if (u0 > vMax)
        return t + (u0 - vMax) / aDec + std::max(0.0, d - u0 * u0 / (2.0 * aDec)) / vMax + vMax / aDec;
    const double vp2 = (2.0 * aAcc * aDec * d + aDec * u0 * u0) / (aAcc + aDec);
    const double vp = std::sqrt(std::max(vp2, u0 * u0));
    if (vp <= vMax)
        return t + (vp - u0) / aAcc + vp / aDec;
    return t + (vMax - u0) / aAcc +
           std::max(0.0, d - (vMax * vMax - u0 * u0) / (2.0 * aAcc) - vMax * vMax / (2.0 * aDec)) / vMax + vMax / aDec;
}

BangBang1D::BangBang1D(double x0, double v0, double target, double vMax, double aAcc, double aDec)
    : m_target(target)
{
    Phases p;
    m_count = phases(target - x0, v0, vMax, aAcc, aDec, p);
    double t = 0.0, x = x0, v = v0;
    for (int i = 0; i < m_count; ++i) {
        const Phase &ph = p[static_cast<size_t>(i)];
        m_segments[static_cast<size_t>(i)] = {t, x, v, ph.acceleration};
        x += v * ph.duration_s + 0.5 * ph.acceleration * ph.duration_s * ph.duration_s;
        v += ph.acceleration * ph.duration_s;
        t += ph.duration_s;
    }
    m_total_s = t;
    if (m_count == 0) {
        // Nothing to do (at rest on the target, or v0 = 0 with zero distance).
        m_segments[0] = {0.0, x0, 0.0, 0.0};
    }
}

void BangBang1D::range(double &lo, double &hi) const
{
    lo = hi = m_segments[0].x0;
    auto note = [&](double x) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    };
    for (int i = 0; i < m_count; ++i) {
        const Segment &s = m_segments[static_cast<size_t>(i)];
        const double length = (i + 1 < m_count ? m_segments[static_cast<size_t>(i + 1)].t0_s : m_total_s) - s.t0_s;
        note(s.x0 + s.v0 * length + 0.5 * s.a * length * length);
        if (s.a != 0.0) { // a turning point inside the phase
            const double tTurn = -s.v0 / s.a;
            if (tTurn > 0.0 && tTurn < length)
                note(s.x0 + 0.5 * s.v0 * tTurn);
        }
    }
    if (m_count > 0)
        note(m_target);
}

int BangBang1D::find(double t_s) const
{
    int i = 0;
    while (i + 1 < m_count && t_s >= m_segments[static_cast<size_t>(i + 1)].t0_s)
        ++i;
    return i;
}

double BangBang1D::position(double t_s) const
{
    if (t_s >= m_total_s)
        return m_count == 0 ? m_segments[0].x0 : m_target;
    t_s = std::max(t_s, 0.0);
    const Segment &s = m_segments[static_cast<size_t>(find(t_s))];
    const double dt = t_s - s.t0_s;
    return s.x0 + s.v0 * dt + 0.5 * s.a * dt * dt;
}

double BangBang1D::velocity(double t_s) const
{
    if (t_s >= m_total_s)
        return 0.0;
    t_s = std::max(t_s, 0.0);
    const Segment &s = m_segments[static_cast<size_t>(find(t_s))];
    return s.v0 + s.a * (t_s - s.t0_s);
}

double BangBang1D::acceleration(double t_s) const
{
    if (t_s >= m_total_s)
        return 0.0;
    return m_segments[static_cast<size_t>(find(std::max(t_s, 0.0)))].a;
}

} // namespace ssl::motion
