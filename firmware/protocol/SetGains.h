#pragma once
// Station -> robot service message (type 0x02): new speed-controller gains
// for all four wheels (thesis eqs. 3.40-3.44). Body, 12 bytes:
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  sequence            echoed in telemetry (gains_sequence) once applied
//   4  i32  kp_dis_micro        Kp_dis x 1e6   [1e-6 duty steps per Hall Hz]
//   8  i32  kd_dis_micro        Kd_dis x 1e6   [1e-6 duty steps x s per Hall Hz]
//
// The robot rejects gains outside the Jury stability region of the thesis
// plant model (see SpeedController::gainsStable) and flags that in telemetry.
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

constexpr float kGainMicroScale = 1.0e6f;

struct SetGains
{
    static constexpr MessageType kType = MessageType::SetGains;
    static constexpr size_t kMinBodySize = 12;
    static constexpr size_t kMaxBodySize = 12;

    RobotAddress address;
    uint16_t sequence = 0;
    int32_t kpDisMicro = 0;
    int32_t kdDisMicro = 0;

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.i32(kpDisMicro);
        w.i32(kdDisMicro);
    }

    static constexpr ParseStatus readBody(ByteReader& r, SetGains& out)
    {
        SetGains g;
        if (!RobotAddress::read(r, g.address)) {
            return ParseStatus::BadField;
        }
        g.sequence = r.u16();
        g.kpDisMicro = r.i32();
        g.kdDisMicro = r.i32();
        out = g;
        return ParseStatus::Ok;
    }
};

static_assert(SetGains::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
