#pragma once
// Open-loop step test (the experiment behind thesis Fig. 3.6): a duty step on
// one wheel, its Hall frequency sampled every 1 ms, packed into
// StepTestChunks for the station. Sample 0 is taken when the step is applied,
// sample i i ms later; the duty returns to 0 after the last sample.
#include "firmware/protocol/StepTestChunk.h"
#include "firmware/protocol/StepTestRequest.h"

#include <stdint.h>

namespace ssl::fw {

class StepTest
{
public:
    // Arms the test; it begins at the next begin() (the control step).
    void arm(const StepTestRequest& request, const RobotAddress& self);
    void abort();

    // Starts an armed test and takes sample 0. Returns true if it started.
    bool begin(float hallHzNow);
    // Sample i > 0, every kStepTestSamplePeriodMs.
    void addSample(float hallHz);

    bool armed() const { return m_state == State::Armed; }
    bool running() const { return m_state == State::Running; }
    bool active() const { return m_state != State::Idle; }
    uint8_t wheel() const { return m_request.wheel; }
    // Duty the wheel gets while the test runs [duty steps].
    int16_t dutyFor(uint8_t wheel) const;

    // A full chunk (or the last, partial one) waits to be sent.
    bool chunkReady() const { return m_chunkReady; }
    const StepTestChunk& chunk() const { return m_ready; }
    void chunkTaken() { m_chunkReady = false; }

    uint16_t samplesTaken() const { return m_taken; }
    // Chunks overwritten before they were sent (the station sees the gap).
    uint32_t chunksLost() const { return m_lost; }

private:
    enum class State : uint8_t { Idle, Armed, Running };

    void store(float hallHz);
    void publish();

    State m_state = State::Idle;
    StepTestRequest m_request;
    StepTestChunk m_filling; // samples go here ...
    StepTestChunk m_ready;   // ... and a full one waits here to be sent
    bool m_chunkReady = false;
    uint16_t m_taken = 0;
    uint32_t m_lost = 0;
};

} // namespace ssl::fw
