#include "net/SimulationTime.h"

#include <cmath>

namespace ssl::net {

namespace {
constexpr double kPpm = 1e-6;
constexpr std::size_t kMinBins = 4;
} // namespace

bool SimulationTime::isSimulated(const SenderClock::Status &s)
{
    return s.locked && s.driftKnown && std::abs(s.drift_ppm) > SenderClock::Params{}.maxDrift_ppm;
}

void SimulationTime::observe(double stamp_s, double received_s)
{
    if (!std::isfinite(stamp_s) || !std::isfinite(received_s))
        return;
    const double d = received_s - stamp_s;
    if (!m_any || std::abs(d - m_lastD_s) > kRestartStep_s) {
        if (m_any)
            ++m_restarts;
        m_bins.clear();
        m_stampRef_s = stamp_s;
        m_any = true;
    }
    m_lastD_s = d;
    m_lastStamp_s = stamp_s;
    m_lastReceived_s = received_s;
    if (m_bins.empty() || received_s >= m_bins.back().start_s + kBin_s)
        m_bins.push_back({received_s, stamp_s, d, received_s});
    else if (d < m_bins.back().d_s) {
        m_bins.back().stamp_s = stamp_s;
        m_bins.back().d_s = d;
        m_bins.back().received_s = received_s;
    }
    while (m_bins.size() > 1 && m_bins.front().start_s < received_s - kFitSpan_s)
        m_bins.pop_front();
    refit();
}

void SimulationTime::refit()
{
    if (m_bins.size() < kMinBins || m_bins.back().received_s - m_bins.front().received_s < kCheckSpan_s)
        return;
    // Least squares of the bins' minimum delay against the sender's stamp.
    double sx = 0.0, sy = 0.0;
    for (const Bin &b : m_bins) {
        sx += b.stamp_s - m_stampRef_s;
        sy += b.d_s;
    }
    const double n = static_cast<double>(m_bins.size());
    const double mx = sx / n, my = sy / n;
    double sxx = 0.0, sxy = 0.0;
    for (const Bin &b : m_bins) {
        const double dx = b.stamp_s - m_stampRef_s - mx;
        sxx += dx * dx;
        sxy += dx * (b.d_s - my);
    }
    if (!(sxx > 0.0))
        return;
    m_drift_ppm = -(sxy / sxx) / kPpm; // the delay grows as fast as the sender's time is slow
    m_checked = true;
    const double enter_ppm = m_simulated ? kEnter_ppm / 2.0 : kEnter_ppm;
    m_simulated = std::abs(m_drift_ppm) > enter_ppm;
}

} // namespace ssl::net
