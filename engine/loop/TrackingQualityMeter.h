#pragma once

#include "core/DetectionFrame.h"
#include "sim/WorldTruth.h"
#include "tracking/TrackedWorld.h"

#include <deque>
#include <vector>

namespace ssl::loop {

// Measures the tracker against the simulator's ground truth: position error
// of the raw detections and of the tracked estimate at the capture time, and
// of the predictions made for `horizon` seconds ahead once the truth for that
// moment exists. Feed it the truth every physics step and the estimates as
// they are made.
class TrackingQualityMeter
{
public:
    struct Figures
    {
        double rawRmse_m = 0.0;
        double trackedRmse_m = 0.0;
        double predictedRmse_m = 0.0;
        std::size_t samples = 0;
        std::size_t predictions = 0;
    };

    explicit TrackingQualityMeter(double truthHistory_s = 1.0) : m_history_s(truthHistory_s) {}

    void addTruth(const sim::WorldTruth &truth);
    // Detections and the tracked world at the same capture time.
    void addEstimate(const std::vector<DetectionFrame> &frames, const tracking::TrackedWorld &tracked);
    // A prediction for time predicted.time_s; scored when the truth reaches it.
    void addPrediction(const tracking::TrackedWorld &predicted);
    Figures figures() const;

private:
    const sim::WorldTruth *truthAt(double time_s) const;
    void score();

    double m_history_s;
    std::deque<sim::WorldTruth> m_truth;
    std::deque<tracking::TrackedWorld> m_pending;
    double m_raw2 = 0.0, m_tracked2 = 0.0, m_predicted2 = 0.0;
    std::size_t m_rawN = 0, m_trackedN = 0, m_predictedN = 0;
};

} // namespace ssl::loop
