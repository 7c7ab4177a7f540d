#include "firmware/core/HallSpeedEstimator.h"

#include "firmware/core/HallTransitionTable.h"

namespace ssl::fw {

HallSpeedEstimator::HallSpeedEstimator(const HallConfig& config)
    : m_config(config)
{
    if (m_config.transitionsPerEstimate < 1) {
        m_config.transitionsPerEstimate = 1;
    }
    if (m_config.transitionsPerEstimate > kMaxGaps) {
        m_config.transitionsPerEstimate = static_cast<uint8_t>(kMaxGaps);
    }
}

void HallSpeedEstimator::reset(uint8_t hallState, uint16_t captureNow)
{
    m_state = hallState;
    m_direction = 0;
    m_gapCount = 0;
    m_gapHead = 0;
    m_haveEdge = false;
    m_edgeSinceUpdate = false;
    m_lastUpdateCount = captureNow;
    m_sinceEdgeCounts = 0;
    m_stalled = true;
    m_hallHz = 0.0f;
}

void HallSpeedEstimator::restartAverage(uint16_t captureCount)
{
    m_gapCount = 0;
    m_gapHead = 0;
    m_haveEdge = true;
    m_lastEdgeCount = captureCount;
}

void HallSpeedEstimator::onEdge(uint8_t newState, uint16_t captureCount)
{
    const int step = hallStep(m_state, newState);
    m_state = newState;
    m_edgeSinceUpdate = true;
    if (step == 0) {
        ++m_invalid;
        restartAverage(captureCount);
        m_direction = 0;
        return;
    }
    if (!m_haveEdge || m_stalled || step != m_direction) {
        // First edge after a stall, a reversal or an invalid transition: it
        // starts a new period measurement but gives no period yet. A
        // reversal means the speed just passed through zero.
        if (m_direction != 0 && step != m_direction) {
            m_hallHz = 0.0f;
        }
        m_direction = step;
        m_stalled = false;
        restartAverage(captureCount);
        return;
    }
    // eq. 3.1: dC, modulo 2^16 (counter wrap-around)
    const uint16_t gap = static_cast<uint16_t>(captureCount - m_lastEdgeCount);
    m_lastEdgeCount = captureCount;
    if (gap == 0) {
        return; // two edges in one count: ignore, cannot divide by it
    }
    m_gaps[m_gapHead] = gap;
    m_gapHead = (m_gapHead + 1) % m_config.transitionsPerEstimate;
    if (m_gapCount < m_config.transitionsPerEstimate) {
        ++m_gapCount;
    }
    uint32_t sum = 0;
    for (size_t i = 0; i < m_gapCount; ++i) {
        sum += m_gaps[i];
    }
    // eqs. 3.2-3.4: P_e = (6 / n) * sum / f_c, f_hall = 1 / P_e
    const float periodCounts = static_cast<float>(sum) * static_cast<float>(kHallStepsPerPeriod)
        / static_cast<float>(m_gapCount);
    m_hallHz = static_cast<float>(m_direction) * static_cast<float>(m_config.captureHz) / periodCounts;
}

void HallSpeedEstimator::update(uint16_t captureNow)
{
    if (m_edgeSinceUpdate && m_haveEdge) {
        m_sinceEdgeCounts = static_cast<uint16_t>(captureNow - m_lastEdgeCount);
    } else {
        m_sinceEdgeCounts += static_cast<uint16_t>(captureNow - m_lastUpdateCount);
    }
    m_edgeSinceUpdate = false;
    m_lastUpdateCount = captureNow;
    // captureHz is a whole number of kHz in practice; 32-bit math on the MCU
    const uint32_t timeoutCounts = m_config.stallTimeoutUs / 1000u * (m_config.captureHz / 1000u);
    if (m_sinceEdgeCounts >= timeoutCounts) {
        m_sinceEdgeCounts = timeoutCounts; // no overflow on long stalls
        m_stalled = true;
        m_hallHz = 0.0f;
        m_gapCount = 0;
        m_gapHead = 0;
        m_direction = 0;
    }
}

} // namespace ssl::fw
