#include "firmware/core/StepTest.h"

#include "firmware/core/MotorUnits.h"

namespace ssl::fw {

void StepTest::arm(const StepTestRequest& request, const RobotAddress& self)
{
    m_request = request;
    m_state = State::Armed;
    m_taken = 0;
    m_chunkReady = false;
    m_filling = StepTestChunk{};
    m_filling.address = self;
    m_filling.sequence = request.sequence;
    m_filling.wheel = request.wheel;
    m_filling.dutySteps = request.dutySteps;
    m_filling.totalSamples = request.sampleCount;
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
    if (m_filling.count == 0) {
        m_filling.firstSample = m_taken;
    }
    m_filling.hallDeciHz[m_filling.count++] = hzToDeciHz(hallHz);
    ++m_taken;
    if (m_taken >= m_request.sampleCount) {
        m_state = State::Idle; // duty back to 0 from this control step on
        publish();
    } else if (m_filling.count >= kStepTestChunkMaxSamples) {
        publish();
    }
}

void StepTest::publish()
{
    if (m_chunkReady) {
        ++m_lost; // the previous chunk was not sent in time
    }
    m_ready = m_filling;
    m_chunkReady = true;
    m_filling.count = 0;
}

int16_t StepTest::dutyFor(uint8_t wheel) const
{
    return (m_state == State::Running && wheel == m_request.wheel) ? m_request.dutySteps : 0;
}

} // namespace ssl::fw
