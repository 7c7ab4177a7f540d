#pragma once
// Step test (thesis Fig. 3.6 open loop; Figs. 3.14/3.16 closed loop): a duty
// step — or a speed-setpoint step through the wheel's speed controller — on
// one wheel, its Hall frequency sampled every 1 ms and streamed to the
// station in StepTestChunks. Sample 0 is taken when the step is applied,
// sample i i ms later; the wheel returns to rest after the last sample.
// Every sample of the last test is kept (2 kB) until the next test is armed,
// so the station can ask for a lost chunk again (StepTestResend).
#include "firmware/protocol/StepTestChunk.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"

#include <stdint.h>

namespace ssl::fw {

class StepTest
{
public:
    // Resent chunks go out at most this often, so a resend of a whole test
    // (31 chunks) does not flood a 115200 baud link [control ticks of 2 ms].
    static constexpr uint32_t kResendIntervalTicks = 5;

    // Arms the test; it begins at the next begin() (the control step). The
    // very request of the current test (same sequence and fields) is a
    // resend of everything taken so far instead.
    void arm(const StepTestRequest& request, const RobotAddress& self);
    void abort();
    // Queues the samples of [first, first + count) again (same sequence only).
    void resend(const StepTestResend& request);

    // Starts an armed test and takes sample 0. Returns true if it started.
    bool begin(float hallHzNow);
    // Sample i > 0, every kStepTestSamplePeriodMs.
    void addSample(float hallHz);

    bool armed() const { return m_state == State::Armed; }
    bool running() const { return m_state == State::Running; }
    bool active() const { return m_state != State::Idle; }
    uint8_t wheel() const { return m_request.wheel; }
    bool closedLoop() const { return m_request.closedLoop(); }
    // Closed loop: the speed setpoint of the tested wheel [Hall Hz].
    float setpointHz() const { return static_cast<float>(m_request.setpointDeciHz) / 10.0f; }
    // Duty the wheel gets while an open-loop test runs [duty steps].
    int16_t dutyFor(uint8_t wheel) const;

    // Once per control tick: prepares the next chunk to send (new samples
    // first, then resends), if one is due.
    void service();
    // A chunk waits to be sent.
    bool chunkReady() const { return m_chunkReady; }
    const StepTestChunk& chunk() const { return m_ready; }
    void chunkTaken() { m_chunkReady = false; }

    uint16_t samplesTaken() const { return m_taken; }
    uint32_t chunksResent() const { return m_resent; }

private:
    enum class State : uint8_t { Idle, Armed, Running };

    void store(float hallHz);
    void fill(uint16_t first, uint16_t count);

    State m_state = State::Idle;
    bool m_haveTest = false; // m_request describes the last armed test
    StepTestRequest m_request;
    RobotAddress m_self;
    int16_t m_samples[kStepTestMaxSamples] = {};
    uint16_t m_taken = 0;
    uint16_t m_streamed = 0;              // samples [0, m_streamed) went out in the stream
    uint16_t m_resendFrom = 0, m_resendTo = 0; // pending resend range
    uint32_t m_ticksSinceResend = kResendIntervalTicks;
    StepTestChunk m_ready;
    bool m_chunkReady = false;
    uint32_t m_resent = 0;
};

} // namespace ssl::fw
