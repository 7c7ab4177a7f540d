#include "net/StationRadioFrames.h"

#include "firmware/protocol/Message.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <algorithm>
#include <cmath>

namespace ssl::net {

namespace {
std::int16_t milli(double v)
{
    return static_cast<std::int16_t>(std::clamp(std::lround(v * 1000.0), -32768L, 32767L));
}
} // namespace

fw::RadioCommand StationRadioFrames::velocityCommand(RobotId robot, double vx_mps, double vy_mps, double omega_radps,
                                                     std::uint16_t sequence, std::uint16_t kick_mmps,
                                                     std::uint16_t dribbler_rpm)
{
    fw::RadioCommand c;
    c.address.team = robot.team == Team::Blue ? fw::TeamColor::Blue : fw::TeamColor::Yellow;
    c.address.robotId = static_cast<std::uint8_t>(std::clamp(robot.id, 0, static_cast<int>(fw::kMaxRobotId)));
    c.sequence = sequence;
    c.mode = fw::DriveMode::RobotVelocity;
    c.vxMmPerS = milli(vx_mps);
    c.vyMmPerS = milli(vy_mps);
    c.omegaMradPerS = milli(omega_radps);
    c.kickSpeedMmPerS = kick_mmps;
    c.dribblerRpm = dribbler_rpm;
    return c;
}

fw::RadioCommand StationRadioFrames::radioCommand(const RobotCommand &c, std::uint16_t sequence)
{
    fw::RadioCommand m = velocityCommand(
        c.robot, c.vx_mps, c.vy_mps, c.omega_radps, sequence,
        static_cast<std::uint16_t>(std::clamp(std::lround(c.kickSpeed_mps * 1000.0), 0L, 65535L)),
        static_cast<std::uint16_t>(std::clamp(std::lround(c.dribbler_rpm), 0L, 65535L)));
    if (c.wheelRpm) {
        m.mode = fw::DriveMode::WheelSpeeds;
        for (size_t w = 0; w < c.wheelRpm->size(); ++w)
            m.wheelRpm[w] = static_cast<std::int16_t>(std::clamp(std::lround((*c.wheelRpm)[w]), -32768L, 32767L));
    }
    if (c.halt)
        m.flags |= fw::kCommandFlagHalt;
    if (c.chip)
        m.flags |= fw::kCommandFlagChipKick;
    return m;
}

std::vector<std::uint8_t> StationRadioFrames::transmitRequest(const fw::RadioCommand &command,
                                                              std::uint64_t destination64)
{
    std::uint8_t rf[fw::kMaxRfPayload];
    const size_t n = fw::serializeMessage(command, rf, sizeof rf);
    fw::XBeeTransmitRequest t;
    t.destination64 = destination64;
    t.rfData = rf;
    t.rfLength = n;
    std::vector<std::uint8_t> out(fw::kXBeeMaxFrameData + fw::kXBeeFrameOverhead);
    out.resize(fw::encodeTransmitRequest(t, out.data(), out.size()));
    return out;
}

std::vector<std::uint8_t> StationRadioFrames::transmitRequest(const std::vector<std::uint8_t> &message,
                                                              std::uint64_t destination64)
{
    fw::XBeeTransmitRequest t;
    t.destination64 = destination64;
    t.rfData = message.data();
    t.rfLength = message.size();
    std::vector<std::uint8_t> out(fw::kXBeeMaxFrameData + fw::kXBeeFrameOverhead);
    out.resize(fw::encodeTransmitRequest(t, out.data(), out.size()));
    return out;
}

} // namespace ssl::net
