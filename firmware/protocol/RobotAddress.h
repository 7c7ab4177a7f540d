#pragma once
// Which robot a message is for / from. Both bytes lead every message body.
#include "firmware/protocol/ByteReader.h"
#include "firmware/protocol/ByteWriter.h"

#include <stdint.h>

namespace ssl::fw {

enum class TeamColor : uint8_t { Blue = 0, Yellow = 1 };

constexpr uint8_t kMaxRobotId = 15; // SSL pattern set has 16 ids

struct RobotAddress
{
    TeamColor team = TeamColor::Blue;
    uint8_t robotId = 0; // 0..kMaxRobotId

    constexpr bool operator==(const RobotAddress& o) const { return team == o.team && robotId == o.robotId; }
    constexpr bool operator!=(const RobotAddress& o) const { return !(*this == o); }

    constexpr void write(ByteWriter& w) const
    {
        w.u8(static_cast<uint8_t>(team));
        w.u8(robotId);
    }
    // false if team or id is out of range
    static constexpr bool read(ByteReader& r, RobotAddress& out)
    {
        const uint8_t team = r.u8();
        const uint8_t id = r.u8();
        if (team > 1 || id > kMaxRobotId) {
            return false;
        }
        out.team = static_cast<TeamColor>(team);
        out.robotId = id;
        return true;
    }
};

} // namespace ssl::fw
