#pragma once
// Robot -> station step-test samples (type 0x82), streamed while a step test
// runs. Body, 12 + 2 x count bytes (14..76):
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  sequence             of the StepTestRequest
//   4  u8   wheel                0..3
//   5  i16  duty_steps           the applied step          [PWM duty steps]
//   7  u16  total_samples        samples the whole test will produce
//   9  u16  first_sample         index of samples[0]; sample i was taken
//                                i x 1 ms after the duty step was applied
//  11  u8   count                1..kStepTestChunkMaxSamples
//  12  i16  hall_dhz[count]      measured Hall frequency   [0.1 Hz]
//
// The station concatenates chunks by first_sample (a gap means a lost chunk)
// and can write them as a two-column CSV "t_s,hall_hz".
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"
#include "firmware/protocol/StepTestRequest.h"

#include <stdint.h>

namespace ssl::fw {

constexpr uint8_t kStepTestChunkMaxSamples = 32;

struct StepTestChunk
{
    static constexpr MessageType kType = MessageType::StepTestChunk;
    static constexpr size_t kHeaderSize = 12;
    static constexpr size_t kMinBodySize = kHeaderSize + 2;
    static constexpr size_t kMaxBodySize = kHeaderSize + 2 * kStepTestChunkMaxSamples;

    RobotAddress address;
    uint16_t sequence = 0;
    uint8_t wheel = 0;
    int16_t dutySteps = 0;
    uint16_t totalSamples = 0;
    uint16_t firstSample = 0;
    uint8_t count = 0;
    int16_t hallDeciHz[kStepTestChunkMaxSamples] = {};

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.u8(wheel);
        w.i16(dutySteps);
        w.u16(totalSamples);
        w.u16(firstSample);
        const uint8_t n = count <= kStepTestChunkMaxSamples ? count : kStepTestChunkMaxSamples;
        w.u8(n);
        for (uint8_t i = 0; i < n; ++i) {
            w.i16(hallDeciHz[i]);
        }
    }

    static constexpr ParseStatus readBody(ByteReader& r, StepTestChunk& out)
    {
        StepTestChunk c;
        if (!RobotAddress::read(r, c.address)) {
            return ParseStatus::BadField;
        }
        c.sequence = r.u16();
        c.wheel = r.u8();
        c.dutySteps = r.i16();
        c.totalSamples = r.u16();
        c.firstSample = r.u16();
        c.count = r.u8();
        if (c.wheel > 3 || c.count == 0 || c.count > kStepTestChunkMaxSamples
            || c.totalSamples > kStepTestMaxSamples
            || static_cast<uint32_t>(c.firstSample) + c.count > c.totalSamples) {
            return ParseStatus::BadField;
        }
        if (r.remaining() != 2u * c.count) {
            return ParseStatus::BadLength;
        }
        for (uint8_t i = 0; i < c.count; ++i) {
            c.hallDeciHz[i] = r.i16();
        }
        out = c;
        return ParseStatus::Ok;
    }
};

static_assert(StepTestChunk::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
