#include "net/RefereeState.h"

#include <limits>

namespace ssl::net {

double RefereeState::maxSpeed_mps() const
{
    if (isHalt())
        return 0.0;
    if (isStop())
        return kStopMaxSpeed_mps;
    return std::numeric_limits<double>::infinity();
}

double RefereeState::minBallDistance_m() const
{
    return isStop() ? kStopBallDistance_m : 0.0;
}

QString RefereeState::commandName(Command c)
{
    static const char *const names[] = {"HALT", "STOP", "NORMAL_START", "FORCE_START", "PREPARE_KICKOFF_YELLOW",
                                        "PREPARE_KICKOFF_BLUE", "PREPARE_PENALTY_YELLOW", "PREPARE_PENALTY_BLUE",
                                        "DIRECT_FREE_YELLOW", "DIRECT_FREE_BLUE", "INDIRECT_FREE_YELLOW",
                                        "INDIRECT_FREE_BLUE", "TIMEOUT_YELLOW", "TIMEOUT_BLUE", "GOAL_YELLOW",
                                        "GOAL_BLUE", "BALL_PLACEMENT_YELLOW", "BALL_PLACEMENT_BLUE"};
    const int i = static_cast<int>(c);
    return i >= 0 && i < static_cast<int>(std::size(names)) ? QString::fromLatin1(names[i]) : QStringLiteral("UNKNOWN");
}

QString RefereeState::stageName(Stage s)
{
    static const char *const names[] = {"NORMAL_FIRST_HALF_PRE", "NORMAL_FIRST_HALF", "NORMAL_HALF_TIME",
                                        "NORMAL_SECOND_HALF_PRE", "NORMAL_SECOND_HALF", "EXTRA_TIME_BREAK",
                                        "EXTRA_FIRST_HALF_PRE", "EXTRA_FIRST_HALF", "EXTRA_HALF_TIME",
                                        "EXTRA_SECOND_HALF_PRE", "EXTRA_SECOND_HALF", "PENALTY_SHOOTOUT_BREAK",
                                        "PENALTY_SHOOTOUT", "POST_GAME"};
    const int i = static_cast<int>(s);
    return i >= 0 && i < static_cast<int>(std::size(names)) ? QString::fromLatin1(names[i]) : QStringLiteral("UNKNOWN");
}

} // namespace ssl::net
