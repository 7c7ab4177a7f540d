#pragma once

#include "core/Team.h"

#include "firmware/protocol/StepTestChunk.h"

#include <cstdint>
#include <vector>

namespace ssl {

// A step-test chunk as the station received it.
struct ReceivedStepChunk
{
    RobotId robot;
    double receivedAt_s = 0.0;
    fw::StepTestChunk chunk; // units in protocol/StepTestChunk.h
};

// The service side of a radio sink (the XBee serial link, the simulator's
// radio): firmware-protocol messages other than the driving commands —
// SetGains, StepTestRequest, StepTestResend — to one robot's module, and the
// step-test chunks coming back. A CommandSink that talks to our firmware
// implements it too; grSim and the like do not.
class ServiceLink
{
public:
    virtual ~ServiceLink() = default;
    // One message envelope (version, type, body, CRC: fw::serializeMessage)
    // to the robot. False when it could not go out now (port closed, backlog).
    virtual bool sendServiceMessage(RobotId robot, const std::vector<std::uint8_t> &message) = 0;
    // Chunks received since the last call, oldest first.
    virtual std::vector<ReceivedStepChunk> takeStepChunks() = 0;
};

} // namespace ssl
