#pragma once
// Station -> robot service message (type 0x03): run a step on one wheel and
// stream back its Hall frequency sampled every kStepTestSamplePeriodMs —
// open loop, a duty step (the experiment of thesis Fig. 3.6), or closed
// loop, a speed-setpoint step through the wheel's speed controller with the
// gains in use (the verification of thesis Figs. 3.14/3.16). The other
// wheels are held at zero duty; the test ends by itself after sample_count
// samples, and any command with the halt flag aborts it. A request with the
// sequence of the test already armed, running or done is not run again: the
// robot sends all samples taken so far once more (a lost first answer).
// Body, 9 bytes (open loop; the original layout) or 12 bytes:
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  sequence         echoed in every StepTestChunk
//   4  u8   wheel            0..3
//   5  i16  duty_steps       -600..600 (sign = direction)   [PWM duty steps]
//                            open loop; must be 0 in closed loop
//   7  u16  sample_count     1..kStepTestMaxSamples         [samples of 1 ms]
//   9  u8   mode             1 closed loop (12-byte body; open loop
//                            is always the 9-byte body)
//  10  i16  setpoint_dhz     closed loop: speed setpoint,
//                            |.| <= 5400                    [0.1 Hz]
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

constexpr int16_t kPwmMaxDutySteps = 600; // thesis 3.2.1: 600 steps per direction
constexpr uint16_t kStepTestSamplePeriodMs = 1;  // thesis 3.2: "sampled ... with 1 ms intervals"
constexpr uint16_t kStepTestMaxSamples = 1000;   // 1 s, as in Fig. 3.6
constexpr int16_t kStepTestMaxSetpointDeciHz = 5400; // 540 Hz, RobotGeometry::maxHallHz

enum class StepTestMode : uint8_t {
    OpenLoop = 0,   // duty step
    ClosedLoop = 1, // speed-setpoint step through SpeedController
};

struct StepTestRequest
{
    static constexpr MessageType kType = MessageType::StepTestRequest;
    static constexpr size_t kMinBodySize = 9;
    static constexpr size_t kMaxBodySize = 12;

    RobotAddress address;
    uint16_t sequence = 0;
    uint8_t wheel = 0;
    int16_t dutySteps = 0;
    uint16_t sampleCount = 0;
    StepTestMode mode = StepTestMode::OpenLoop;
    int16_t setpointDeciHz = 0;

    bool closedLoop() const { return mode == StepTestMode::ClosedLoop; }

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.u8(wheel);
        w.i16(dutySteps);
        w.u16(sampleCount);
        if (mode != StepTestMode::OpenLoop) { // open loop keeps the 9-byte layout
            w.u8(static_cast<uint8_t>(mode));
            w.i16(setpointDeciHz);
        }
    }

    static constexpr ParseStatus readBody(ByteReader& r, StepTestRequest& out)
    {
        StepTestRequest s;
        if (!RobotAddress::read(r, s.address)) {
            return ParseStatus::BadField;
        }
        s.sequence = r.u16();
        s.wheel = r.u8();
        s.dutySteps = r.i16();
        s.sampleCount = r.u16();
        if (r.remaining() != 0) {
            if (r.remaining() != 3) {
                return ParseStatus::BadLength;
            }
            const uint8_t mode = r.u8();
            s.setpointDeciHz = r.i16();
            // One encoding per request: open loop is the 9-byte layout only.
            if (mode != static_cast<uint8_t>(StepTestMode::ClosedLoop)) {
                return ParseStatus::BadField;
            }
            s.mode = static_cast<StepTestMode>(mode);
            if (s.mode == StepTestMode::ClosedLoop
                && (s.dutySteps != 0 || s.setpointDeciHz < -kStepTestMaxSetpointDeciHz
                    || s.setpointDeciHz > kStepTestMaxSetpointDeciHz)) {
                return ParseStatus::BadField;
            }
        }
        if (s.wheel > 3 || s.dutySteps < -kPwmMaxDutySteps || s.dutySteps > kPwmMaxDutySteps
            || s.sampleCount == 0 || s.sampleCount > kStepTestMaxSamples) {
            return ParseStatus::BadField;
        }
        out = s;
        return ParseStatus::Ok;
    }
};

static_assert(StepTestRequest::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
