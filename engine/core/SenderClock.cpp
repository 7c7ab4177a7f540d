#include "core/SenderClock.h"

#include <algorithm>
#include <cmath>

namespace ssl {

namespace {
constexpr double kPpm = 1e-6;
constexpr std::size_t kMinBinsForDrift = 4;
constexpr double kMinute_s = 60.0;
constexpr double kHour_s = 3600.0;
constexpr double kDay_s = 86400.0;
constexpr double kYear_s = 365.25 * kDay_s;
} // namespace

void SenderClock::reset()
{
    *this = SenderClock(m_params);
}

SenderClock::Sample SenderClock::observe(double stamp_s, double received_s)
{
    ++m_samples;
    m_lastStamp_s = stamp_s;
    m_lastReceived_s = received_s;
    if (!std::isfinite(stamp_s) || !std::isfinite(received_s)) {
        ++m_suspectCount;
        m_lastSuspect = true;
        return Sample::Suspect;
    }
    const Point p{stamp_s, received_s - stamp_s, received_s};
    if (!m_locked) {
        lock(p);
        m_lastSuspect = false;
        return Sample::Locked;
    }
    if (std::abs(p.d_s - predicted(stamp_s)) <= m_params.jumpThreshold_s) {
        m_suspects.clear();
        add(p);
        m_lastSuspect = false;
        return Sample::Used;
    }
    ++m_suspectCount;
    m_lastSuspect = true;
    if (!m_suspects.empty() && std::abs(p.d_s - m_suspects.front().d_s) > m_params.jumpAgreement_s)
        m_suspects.clear();
    m_suspects.push_back(p);
    // Agreeing suspects over a stretch of our own time: the sender's clock
    // (or ours) moved. A burst of late packets arrives within moments.
    if (m_suspects.size() >= 2 && m_suspects.back().received_s - m_suspects.front().received_s >= m_params.jumpConfirm_s) {
        const std::deque<Point> pending = std::move(m_suspects);
        m_suspects.clear();
        lock(pending.front());
        for (std::size_t i = 1; i < pending.size(); ++i)
            add(pending[i]);
        ++m_jumps;
        m_lastSuspect = false;
        return Sample::Jump;
    }
    return Sample::Suspect;
}

void SenderClock::lock(const Point &p)
{
    m_locked = true;
    m_window.clear();
    m_bins.clear();
    m_suspects.clear();
    m_stampRef_s = p.stamp_s;
    m_slope = 0.0;
    add(p);
}

void SenderClock::add(const Point &p)
{
    m_window.push_back(p);
    while (m_window.size() > 1 && m_window.front().received_s < p.received_s - m_params.window_s)
        m_window.pop_front();
    if (m_bins.empty() || p.received_s >= m_bins.back().startReceived_s + m_params.bin_s)
        m_bins.push_back({p.received_s, p});
    else if (p.d_s < m_bins.back().min.d_s)
        m_bins.back().min = p;
    while (m_bins.size() > 1 && m_bins.front().startReceived_s < p.received_s - m_params.fitSpan_s)
        m_bins.pop_front();
    refit();
}

void SenderClock::refit()
{
    // Drift: least squares through the bins' minima (x about the reference
    // stamp, which keeps the sums precise with Unix-sized stamps).
    m_slope = 0.0;
    m_slopeKnown = false;
    if (m_bins.size() >= kMinBinsForDrift &&
        m_bins.back().min.stamp_s - m_bins.front().min.stamp_s >= m_params.minDriftSpan_s) {
        double sx = 0.0, sy = 0.0;
        for (const Bin &b : m_bins) {
            sx += b.min.stamp_s - m_stampRef_s;
            sy += b.min.d_s;
        }
        const double n = static_cast<double>(m_bins.size());
        const double mx = sx / n, my = sy / n;
        double sxx = 0.0, sxy = 0.0;
        for (const Bin &b : m_bins) {
            const double dx = b.min.stamp_s - m_stampRef_s - mx;
            sxx += dx * dx;
            sxy += dx * (b.min.d_s - my);
        }
        if (sxx > 0.0) {
            const double limit = m_params.maxDrift_ppm * kPpm;
            m_slope = std::clamp(sxy / sxx, -limit, limit);
            m_slopeKnown = true;
        }
    }
    // Level: the delay floor over the window, with the drift taken out.
    auto residual = [this](const Point &q) { return q.d_s - m_slope * (q.stamp_s - m_stampRef_s); };
    double floor = std::numeric_limits<double>::infinity();
    for (const Point &q : m_window)
        floor = std::min(floor, residual(q));
    m_floor_s = floor;
    // Jitter about the floor (d is ~1e9 s for a grSim: squares of it would cancel).
    double sum = 0.0, sum2 = 0.0;
    for (const Point &q : m_window) {
        const double r = residual(q) - floor;
        sum += r;
        sum2 += r * r;
    }
    const double n = static_cast<double>(m_window.size());
    const double mean = sum / n;
    m_jitter_s = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

double SenderClock::predicted(double stamp_s) const
{
    return m_floor_s + m_slope * (stamp_s - m_stampRef_s);
}

double SenderClock::toLocal(double stamp_s) const
{
    return m_locked ? stamp_s + predicted(stamp_s) : stamp_s;
}

double SenderClock::lastToLocal(double stamp_s) const
{
    // A suspect: as if it had arrived without delay (the sender's own
    // capture → send time is kept).
    if (m_lastSuspect)
        return m_lastReceived_s - (m_lastStamp_s - stamp_s);
    return toLocal(stamp_s);
}

SenderClock::Status SenderClock::status() const
{
    Status s;
    s.locked = m_locked;
    s.samples = m_samples;
    s.jumps = m_jumps;
    s.suspects = m_suspectCount;
    if (!m_locked)
        return s;
    const double at = m_window.empty() ? m_stampRef_s : m_window.back().stamp_s;
    s.offset_s = -predicted(at);
    s.drift_ppm = -m_slope / kPpm;
    s.driftKnown = m_slopeKnown;
    s.jitter_s = m_jitter_s;
    s.absurd = std::abs(s.offset_s) > m_params.absurdOffset_s;
    return s;
}

QString SenderClock::formatOffset(double seconds)
{
    const QString sign = seconds < 0.0 ? QStringLiteral("\u2212") : QStringLiteral("+");
    const double a = std::abs(seconds);
    if (a < 1.0)
        return sign + QString::number(a * 1e3, 'f', 1) + QStringLiteral(" ms");
    if (a < 2.0 * kMinute_s)
        return sign + QString::number(a, 'f', 2) + QStringLiteral(" s");
    if (a < 2.0 * kHour_s)
        return sign + QString::number(a / kMinute_s, 'f', 1) + QStringLiteral(" min");
    if (a < 2.0 * kDay_s)
        return sign + QString::number(a / kHour_s, 'f', 1) + QStringLiteral(" h");
    if (a < 2.0 * kYear_s)
        return sign + QString::number(a / kDay_s, 'f', 1) + QStringLiteral(" days");
    return sign + QString::number(a / kYear_s, 'f', 1) + QStringLiteral(" years");
}

} // namespace ssl
