#pragma once
// Motor speed from Hall capture timestamps (thesis eqs. 3.1-3.4).
//
// Thesis: a counter runs between two rising edges of one Hall line; the count
// difference dC over the counter frequency f_c is the electrical period
// P_e = dC / f_c (3.1, 3.2), and f_hall = 1 / P_e. Here every one of the six
// transitions per electrical period is timestamped, and the estimate is
//     f_hall = n * f_c / (6 * sum of the last n inter-transition counts)
// with n = transitionsPerEstimate (6 = exactly one electrical period, which
// is the thesis's rising-to-rising measurement but updated six times as
// often; sensor placement errors cancel over a full period).
//
// - Counter wrap-around: each delta is taken modulo 2^16, which is exact as
//   long as one gap is shorter than a counter period (65.5 ms at 1 MHz); the
//   stall timeout (< 65.5 ms) guarantees it.
// - Direction: from the transition table; a reversal restarts the average.
// - Invalid transitions (states 0/7, no change, a skipped step) are counted,
//   restart the average and keep the last estimate.
// - Stall: no transition for stallTimeoutUs -> speed 0.
#include "firmware/core/ControlTiming.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

struct HallConfig
{
    uint32_t captureHz = kCaptureHz;
    uint8_t transitionsPerEstimate = 6; // 1..6
    uint32_t stallTimeoutUs = 30000;    // whole ms; must stay below 65536 counts
};

class HallSpeedEstimator
{
public:
    explicit HallSpeedEstimator(const HallConfig& config = {});

    // Forget history; state = current Hall lines, now = capture counter.
    void reset(uint8_t hallState, uint16_t captureNow);
    // One queued capture, oldest first.
    void onEdge(uint8_t newState, uint16_t captureCount);
    // Once per control tick after the tick's edges, with the counter's current value.
    void update(uint16_t captureNow);

    // Signed electrical (Hall) frequency [Hz]; positive = forward sequence.
    float hallHz() const { return m_hallHz; }
    bool stalled() const { return m_stalled; }
    uint32_t invalidTransitions() const { return m_invalid; }
    uint8_t state() const { return m_state; }

private:
    void restartAverage(uint16_t captureCount);

    static constexpr size_t kMaxGaps = 6;

    HallConfig m_config;
    uint8_t m_state = 0;
    int m_direction = 0;
    uint16_t m_gaps[kMaxGaps] = {};
    size_t m_gapCount = 0; // valid gaps in m_gaps (<= transitionsPerEstimate)
    size_t m_gapHead = 0;  // next slot to write
    bool m_haveEdge = false;    // m_lastEdgeCount is meaningful
    bool m_edgeSinceUpdate = false;
    uint16_t m_lastEdgeCount = 0;
    uint16_t m_lastUpdateCount = 0;
    uint32_t m_sinceEdgeCounts = 0;
    bool m_stalled = true;
    float m_hallHz = 0.0f;
    uint32_t m_invalid = 0;
};

} // namespace ssl::fw
