#include "firmware/core/StepTest.h"

#include "firmware/core/MotorUnits.h"

namespace ssl::fw {

void StepTest::arm(const StepTestRequest& request, const RobotAddress& self)
{
    const bool same = m_haveTest && request.sequence == m_request.sequence && request.wheel == m_request.wheel
                      && request.dutySteps == m_request.dutySteps && request.sampleCount == m_request.sampleCount
                      && request.mode == m_request.mode && request.setpointDeciHz == m_request.setpointDeciHz;
    if (same) {
        // The station did not hear from this test: send what there is again.
        if (m_taken > 0) {
            m_resendFrom = 0;
            m_resendTo = m_taken;
        }
        return;
    }
    m_request = request;
    m_self = self;
    m_haveTest = true;
    m_state = State::Armed;
    m_taken = 0;
    m_streamed = 0;
    m_resendFrom = m_resendTo = 0;
    m_chunkReady = false;
}

void StepTest::abort()
{
    m_state = State::Idle;
    m_chunkReady = false;
    m_resendFrom = m_resendTo = 0;
    m_streamed = m_taken; // nothing more goes out for the aborted test
}

void StepTest::resend(const StepTestResend& request)
{
    if (!m_haveTest || request.sequence != m_request.sequence || request.firstSample >= m_taken) {
        return;
    }
    const uint32_t end = static_cast<uint32_t>(request.firstSample) + request.count;
    const uint16_t to = static_cast<uint16_t>(end < m_taken ? end : m_taken);
    if (m_resendTo > m_resendFrom) { // merge with what is pending
        m_resendFrom = request.firstSample < m_resendFrom ? request.firstSample : m_resendFrom;
        m_resendTo = to > m_resendTo ? to : m_resendTo;
    } else {
        m_resendFrom = request.firstSample;
        m_resendTo = to;
    }
}

bool StepTest::begin(float hallHzNow)
{
    if (m_state != State::Armed) {
        return false;
    }
    m_state = State::Running;
    store(hallHzNow);
    return true;
}

void StepTest::addSample(float hallHz)
{
    if (m_state == State::Running) {
        store(hallHz);
    }
}

void StepTest::store(float hallHz)
{
    m_samples[m_taken++] = hzToDeciHz(hallHz);
    if (m_taken >= m_request.sampleCount) {
        m_state = State::Idle; // back to rest from this control step on
    }
}

void StepTest::fill(uint16_t first, uint16_t count)
{
    m_ready = StepTestChunk{};
    m_ready.address = m_self;
    m_ready.sequence = m_request.sequence;
    m_ready.wheel = m_request.wheel;
    m_ready.dutySteps = m_request.dutySteps;
    m_ready.totalSamples = m_request.sampleCount;
    m_ready.firstSample = first;
    m_ready.count = static_cast<uint8_t>(count);
    for (uint16_t i = 0; i < count; ++i) {
        m_ready.hallDeciHz[i] = m_samples[first + i];
    }
    m_chunkReady = true;
}

void StepTest::service()
{
    ++m_ticksSinceResend;
    if (m_chunkReady || !m_haveTest) {
        return;
    }
    const uint16_t fresh = static_cast<uint16_t>(m_taken - m_streamed);
    const bool done = m_state != State::Running && m_state != State::Armed;
    if (fresh >= kStepTestChunkMaxSamples || (done && fresh > 0)) {
        const uint16_t n = fresh < kStepTestChunkMaxSamples ? fresh : kStepTestChunkMaxSamples;
        fill(m_streamed, n);
        m_streamed = static_cast<uint16_t>(m_streamed + n);
        return;
    }
    if (m_resendTo > m_resendFrom && m_ticksSinceResend >= kResendIntervalTicks) {
        const uint16_t left = static_cast<uint16_t>(m_resendTo - m_resendFrom);
        const uint16_t n = left < kStepTestChunkMaxSamples ? left : kStepTestChunkMaxSamples;
        fill(m_resendFrom, n);
        m_resendFrom = static_cast<uint16_t>(m_resendFrom + n);
        m_ticksSinceResend = 0;
        ++m_resent;
    }
}

int16_t StepTest::dutyFor(uint8_t wheel) const
{
    return (m_state == State::Running && !m_request.closedLoop() && wheel == m_request.wheel) ? m_request.dutySteps
                                                                                             : 0;
}

} // namespace ssl::fw
