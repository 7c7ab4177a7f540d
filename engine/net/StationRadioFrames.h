#pragma once

#include "core/RobotCommand.h"
#include "core/Team.h"

#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/XBeeFrame.h"

#include <cstdint>
#include <vector>

namespace ssl::net {

// The station's side of the radio as bytes on the XBee module's serial port:
// firmware-protocol messages wrapped in API transmit requests (0x10). Used
// by the simulator's tests and benchmarks, and what a radio sink writes.
class StationRadioFrames
{
public:
    // A robot-frame velocity command (vx, vy in m/s, ω in rad/s), with kick
    // speed (mm/s, 0 = none) and dribbler speed (rpm).
    static fw::RadioCommand velocityCommand(RobotId robot, double vx_mps, double vy_mps, double omega_radps,
                                            std::uint16_t sequence, std::uint16_t kick_mmps = 0,
                                            std::uint16_t dribbler_rpm = 0);
    // A RobotCommand in firmware units (kick m/s → mm/s, halt and chip flags).
    static fw::RadioCommand radioCommand(const RobotCommand &command, std::uint16_t sequence);
    // To one module (the simulator's are sim::WorldSimulator::moduleAddress), or to all.
    static std::vector<std::uint8_t> transmitRequest(const fw::RadioCommand &command, std::uint64_t destination64);
    // Any message envelope (fw::serializeMessage output) to one module.
    static std::vector<std::uint8_t> transmitRequest(const std::vector<std::uint8_t> &message, std::uint64_t destination64);
    // A firmware-protocol message's envelope.
    template <class T>
    static std::vector<std::uint8_t> envelope(const T &message)
    {
        std::vector<std::uint8_t> rf(fw::kMaxRfPayload);
        rf.resize(fw::serializeMessage(message, rf.data(), rf.size()));
        return rf;
    }
};

} // namespace ssl::net
