#pragma once

#include "core/Team.h"

#include <QString>

#include <cstdint>
#include <map>

namespace ssl {

// What a simulator tells a CommandSink beside firmware telemetry (the
// league's simulation protocol: RobotControlResponse / SimulatorResponse).
struct SinkFeedback
{
    std::map<RobotId, bool> ballContact; // latest dribbler ball contact per robot
    std::uint64_t responses = 0;         // replies received (robot and control ports)
    std::uint64_t simulatorErrors = 0;   // SimulatorError entries in them
    std::uint64_t malformedReplies = 0;  // datagrams that were not the expected message
    QString lastError;                   // "CODE: message" of the latest error
};

} // namespace ssl
