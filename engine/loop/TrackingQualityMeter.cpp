#include "loop/TrackingQualityMeter.h"

#include <cmath>

namespace ssl::loop {

namespace {
// Truth is recorded every physics step (1 ms); an estimate is compared with
// the record nearest in time, which must be this close.
constexpr double kTimeMatch_s = 0.0006;

const sim::RobotTruth *find(const sim::WorldTruth &w, RobotId id)
{
    for (const auto &r : w.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}
} // namespace

void TrackingQualityMeter::addTruth(const sim::WorldTruth &truth)
{
    m_truth.push_back(truth);
    while (!m_truth.empty() && m_truth.front().time_s < truth.time_s - m_history_s)
        m_truth.pop_front();
    score();
}

const sim::WorldTruth *TrackingQualityMeter::truthAt(double t) const
{
    const sim::WorldTruth *best = nullptr;
    double bestDt = kTimeMatch_s;
    for (auto it = m_truth.rbegin(); it != m_truth.rend(); ++it) {
        const double dt = std::abs(it->time_s - t);
        if (dt <= bestDt) {
            bestDt = dt;
            best = &*it;
        }
        if (it->time_s < t - kTimeMatch_s)
            break;
    }
    return best;
}

void TrackingQualityMeter::addEstimate(const std::vector<DetectionFrame> &frames, const tracking::TrackedWorld &tracked)
{
    for (const DetectionFrame &f : frames) {
        const sim::WorldTruth *truth = truthAt(f.captureTime_s);
        if (!truth)
            continue;
        for (const RobotDetection &d : f.robots)
            if (const auto *r = find(*truth, d.robot)) {
                m_raw2 += (d.position_m - r->position_m).squaredNorm();
                ++m_rawN;
            }
    }
    if (const sim::WorldTruth *truth = truthAt(tracked.time_s)) {
        for (const auto &t : tracked.robots)
            if (const auto *r = find(*truth, t.robot)) {
                m_tracked2 += (t.position_m - r->position_m).squaredNorm();
                ++m_trackedN;
            }
    }
}

void TrackingQualityMeter::addPrediction(const tracking::TrackedWorld &predicted)
{
    m_pending.push_back(predicted);
    score();
}

void TrackingQualityMeter::score()
{
    if (m_truth.empty())
        return;
    const double now = m_truth.back().time_s;
    while (!m_pending.empty() && m_pending.front().time_s <= now + kTimeMatch_s) {
        if (const sim::WorldTruth *truth = truthAt(m_pending.front().time_s)) {
            for (const auto &t : m_pending.front().robots)
                if (const auto *r = find(*truth, t.robot)) {
                    m_predicted2 += (t.position_m - r->position_m).squaredNorm();
                    ++m_predictedN;
                }
        }
        m_pending.pop_front();
    }
}

TrackingQualityMeter::Figures TrackingQualityMeter::figures() const
{
    Figures f;
    f.rawRmse_m = m_rawN ? std::sqrt(m_raw2 / static_cast<double>(m_rawN)) : 0.0;
    f.trackedRmse_m = m_trackedN ? std::sqrt(m_tracked2 / static_cast<double>(m_trackedN)) : 0.0;
    f.predictedRmse_m = m_predictedN ? std::sqrt(m_predicted2 / static_cast<double>(m_predictedN)) : 0.0;
    f.samples = m_rawN;
    f.predictions = m_predictedN;
    return f;
}

} // namespace ssl::loop
