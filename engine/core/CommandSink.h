#pragma once

#include "core/RobotCommand.h"
#include "core/RobotTelemetry.h"
#include "core/SinkFeedback.h"

#include <QString>

#include <optional>
#include <vector>

namespace ssl {

// Where commands go: the XBee radio, grSim, the simulator, or nowhere. Also
// the way back for robot telemetry where the link has one.
class CommandSink
{
public:
    virtual ~CommandSink() = default;
    virtual QString sinkName() const = 0;
    // One command per robot to drive this cycle; robots not listed get nothing
    // (their firmware failsafe stops them after 100 ms).
    virtual void sendCommands(const std::vector<RobotCommand> &commands) = 0;
    // Reports received since the last call, oldest first.
    virtual std::vector<RobotTelemetry> takeTelemetry() = 0;
    // A simulator's replies (ball contact, errors); nullopt for links without them.
    virtual std::optional<SinkFeedback> feedback() const { return std::nullopt; }
};

} // namespace ssl
