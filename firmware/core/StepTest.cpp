#include "core/StepTest.h"

#include "core/MotorUnits.h"

namespace ssl::fw {

void StepTest::arm(const StepTestRequest& request, const RobotAddress& self)
{
    m_request = request;
    m_state = State::Armed;
    m_taken = 0;
    m_chunkReady = false;
    m_chunk = StepTestChunk{};
    m_chunk.address = self;
    m_chunk.sequence = request.sequence;
    m_chunk.wheel = request.wheel;
    m_chunk.dutySteps = request.dutySteps;
    m_chunk.totalSamples = request.sampleCount;
}

void StepTest::abort()
{
    m_state = State::Idle;
    m_chunkReady = false;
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
    if (m_chunkReady) {
        // The previous chunk was not sent in time; it is lost (the station
        // sees the gap in first_sample) and this sample starts a new one.
        chunkTaken();
    }
    if (m_chunk.count == 0) {
        m_chunk.firstSample = m_taken;
    }
    m_chunk.hallDeciHz[m_chunk.count++] = hzToDeciHz(hallHz);
    ++m_taken;
    if (m_taken >= m_request.sampleCount) {
        m_state = State::Idle; // duty back to 0 from this control step on
        m_chunkReady = true;
    } else if (m_chunk.count >= kStepTestChunkMaxSamples) {
        m_chunkReady = true;
    }
}

void StepTest::chunkTaken()
{
    m_chunkReady = false;
    m_chunk.count = 0;
}

int16_t StepTest::dutyFor(uint8_t wheel) const
{
    return (m_state == State::Running && wheel == m_request.wheel) ? m_request.dutySteps : 0;
}

} // namespace ssl::fw
