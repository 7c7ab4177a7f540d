#include "net/RefereeCommandFilter.h"

#include <cmath>

namespace ssl::net {

std::vector<RobotCommand> RefereeCommandFilter::apply(const RefereeState *state, std::vector<RobotCommand> commands)
{
    if (!state)
        return commands;
    if (state->isHalt()) {
        for (RobotCommand &c : commands) {
            c = RobotCommand::stop(c.robot);
            c.halt = true;
        }
    } else if (state->isStop()) {
        const double limit = RefereeState::kStopMaxSpeed_mps;
        for (RobotCommand &c : commands) {
            const double v = std::hypot(c.vx_mps, c.vy_mps);
            if (v > limit) {
                c.vx_mps *= limit / v;
                c.vy_mps *= limit / v;
            }
            c.kickSpeed_mps = 0.0;
        }
    }
    return commands;
}

} // namespace ssl::net
