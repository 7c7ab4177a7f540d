#pragma once
// Station -> robot service message (type 0x03): run an open-loop duty step
// on one wheel (the experiment of thesis Fig. 3.6) and stream back its Hall
// frequency sampled every kStepTestSamplePeriodMs. The other wheels are held
// at zero duty; the test ends by itself after sample_count samples, and any
// command with the halt flag aborts it. Body, 9 bytes:
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  sequence         echoed in every StepTestChunk
//   4  u8   wheel            0..3
//   5  i16  duty_steps       -600..600 (sign = direction)   [PWM duty steps]
//   7  u16  sample_count     1..kStepTestMaxSamples         [samples of 1 ms]
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

constexpr int16_t kPwmMaxDutySteps = 600; // thesis 3.2.1: 600 steps per direction
constexpr uint16_t kStepTestSamplePeriodMs = 1;  // thesis 3.2: "sampled ... with 1 ms intervals"
constexpr uint16_t kStepTestMaxSamples = 1000;   // 1 s, as in Fig. 3.6

struct StepTestRequest
{
    static constexpr MessageType kType = MessageType::StepTestRequest;
    static constexpr size_t kMinBodySize = 9;
    static constexpr size_t kMaxBodySize = 9;

    RobotAddress address;
    uint16_t sequence = 0;
    uint8_t wheel = 0;
    int16_t dutySteps = 0;
    uint16_t sampleCount = 0;

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.u8(wheel);
        w.i16(dutySteps);
        w.u16(sampleCount);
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
