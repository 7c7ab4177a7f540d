#pragma once
// Station -> robot service message (type 0x04): send samples of a step test
// once more — the station saw a gap in first_sample (a lost StepTestChunk).
// The robot keeps every sample of its last test until the next one is armed
// and answers with StepTestChunks covering [first_sample, first_sample +
// count) of the test with this sequence (clipped to the samples taken; a
// request for another sequence is ignored). Body, 8 bytes:
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  sequence         of the StepTestRequest
//   4  u16  first_sample     0..kStepTestMaxSamples-1
//   6  u16  count            1..kStepTestMaxSamples
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"
#include "firmware/protocol/StepTestRequest.h"

#include <stdint.h>

namespace ssl::fw {

struct StepTestResend
{
    static constexpr MessageType kType = MessageType::StepTestResend;
    static constexpr size_t kMinBodySize = 8;
    static constexpr size_t kMaxBodySize = 8;

    RobotAddress address;
    uint16_t sequence = 0;
    uint16_t firstSample = 0;
    uint16_t count = 0;

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.u16(firstSample);
        w.u16(count);
    }

    static constexpr ParseStatus readBody(ByteReader& r, StepTestResend& out)
    {
        StepTestResend s;
        if (!RobotAddress::read(r, s.address)) {
            return ParseStatus::BadField;
        }
        s.sequence = r.u16();
        s.firstSample = r.u16();
        s.count = r.u16();
        if (s.firstSample >= kStepTestMaxSamples || s.count == 0 || s.count > kStepTestMaxSamples) {
            return ParseStatus::BadField;
        }
        out = s;
        return ParseStatus::Ok;
    }
};

static_assert(StepTestResend::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
