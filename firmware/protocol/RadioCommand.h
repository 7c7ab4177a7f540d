#pragma once
// Station -> robot motion command (message type 0x01). Body, 24 bytes
// (offsets within the body; add 2 for the offset in the RF payload):
//
//   0  u8   team              0 blue, 1 yellow
//   1  u8   robot_id          0..15
//   2  u16  sequence          increments per command, wraps
//   4  u8   mode              0 = robot velocity (vx, vy, omega are used and
//                             mixed to wheels on board), 1 = wheel speeds
//   5  u8   flags             0x01 halt (all motors to zero duty now),
//                             0x02 chip kick (else straight); other bits 0
//   6  i16  vx_mm_s           robot frame, forward   [mm/s]
//   8  i16  vy_mm_s           robot frame, left      [mm/s]
//  10  i16  omega_mrad_s      counter-clockwise      [mrad/s]
//  12  i16  wheel_rpm[4]      motor shaft speed per wheel, signed [rpm] (mode 1)
//  20  u16  kick_speed_mm_s   0 = do not kick        [mm/s]
//  22  u16  dribbler_rpm      0 = off                [rpm]
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

enum class DriveMode : uint8_t { RobotVelocity = 0, WheelSpeeds = 1 };

constexpr uint8_t kCommandFlagHalt = 0x01;
constexpr uint8_t kCommandFlagChipKick = 0x02;
constexpr uint8_t kCommandFlagsKnown = kCommandFlagHalt | kCommandFlagChipKick;

struct RadioCommand
{
    static constexpr MessageType kType = MessageType::RobotCommand;
    static constexpr size_t kMinBodySize = 24;
    static constexpr size_t kMaxBodySize = 24;
    static constexpr size_t kWheels = 4;

    RobotAddress address;
    uint16_t sequence = 0;
    DriveMode mode = DriveMode::RobotVelocity;
    uint8_t flags = 0;
    int16_t vxMmPerS = 0;
    int16_t vyMmPerS = 0;
    int16_t omegaMradPerS = 0;
    int16_t wheelRpm[kWheels] = {0, 0, 0, 0};
    uint16_t kickSpeedMmPerS = 0;
    uint16_t dribblerRpm = 0;

    constexpr bool halt() const { return (flags & kCommandFlagHalt) != 0; }

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(sequence);
        w.u8(static_cast<uint8_t>(mode));
        w.u8(flags);
        w.i16(vxMmPerS);
        w.i16(vyMmPerS);
        w.i16(omegaMradPerS);
        for (int16_t rpm : wheelRpm) {
            w.i16(rpm);
        }
        w.u16(kickSpeedMmPerS);
        w.u16(dribblerRpm);
    }

    static constexpr ParseStatus readBody(ByteReader& r, RadioCommand& out)
    {
        RadioCommand c;
        if (!RobotAddress::read(r, c.address)) {
            return ParseStatus::BadField;
        }
        c.sequence = r.u16();
        const uint8_t mode = r.u8();
        if (mode > static_cast<uint8_t>(DriveMode::WheelSpeeds)) {
            return ParseStatus::BadField;
        }
        c.mode = static_cast<DriveMode>(mode);
        c.flags = r.u8();
        if ((c.flags & static_cast<uint8_t>(~kCommandFlagsKnown)) != 0) {
            return ParseStatus::BadField;
        }
        c.vxMmPerS = r.i16();
        c.vyMmPerS = r.i16();
        c.omegaMradPerS = r.i16();
        for (int16_t& rpm : c.wheelRpm) {
            rpm = r.i16();
        }
        c.kickSpeedMmPerS = r.u16();
        c.dribblerRpm = r.u16();
        out = c;
        return ParseStatus::Ok;
    }
};

static_assert(RadioCommand::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
