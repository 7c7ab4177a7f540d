#pragma once

#include "core/RobotCommand.h"
#include "net/RefereeState.h"

#include <vector>

namespace ssl::net {

// The last step before a CommandSink: what the referee forbids is taken out
// of the AI's commands. HALT: every command becomes a halt (zero velocity,
// no kick, no dribbler, halt flag). STOP: translation capped at 1.5 m/s
// (direction kept), no kicks. Keeping 0.5 m from the ball needs the world
// and belongs to the planner (RefereeState::minBallDistance_m()).
class RefereeCommandFilter
{
public:
    static std::vector<RobotCommand> apply(const RefereeState *state, std::vector<RobotCommand> commands);
};

} // namespace ssl::net
