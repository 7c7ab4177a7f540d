#pragma once

#include <Eigen/Core>

#include <QMetaType>
#include <QString>

#include <optional>
#include <vector>

namespace ssl::net {

// One team's line in the game controller's referee message, in SI units.
struct RefereeTeamInfo
{
    QString name;
    int score = 0;
    int redCards = 0;
    int yellowCards = 0;                       // ever issued
    std::vector<double> yellowCardTimesLeft_s; // running cards, smallest first
    int timeouts = 0;                          // left
    double timeoutTimeLeft_s = 0.0;
    int goalkeeper = 0;
    std::optional<int> fouls;
    std::optional<int> maxAllowedBots;
};

// What the game controller last said (Referee message), as a value type the
// GUI can show and the engine can act on. Enum values equal the wire's.
struct RefereeState
{
    enum class Stage {
        NormalFirstHalfPre = 0, NormalFirstHalf, NormalHalfTime, NormalSecondHalfPre, NormalSecondHalf,
        ExtraTimeBreak, ExtraFirstHalfPre, ExtraFirstHalf, ExtraHalfTime, ExtraSecondHalfPre, ExtraSecondHalf,
        PenaltyShootoutBreak, PenaltyShootout, PostGame
    };
    enum class Command {
        Halt = 0, Stop, NormalStart, ForceStart, PrepareKickoffYellow, PrepareKickoffBlue, PreparePenaltyYellow,
        PreparePenaltyBlue, DirectFreeYellow, DirectFreeBlue, IndirectFreeYellow, IndirectFreeBlue, TimeoutYellow,
        TimeoutBlue, GoalYellow, GoalBlue, BallPlacementYellow, BallPlacementBlue
    };

    // Rules while STOP is in force (SSL rules: robots at most 1.5 m/s and at
    // least 0.5 m from the ball). HALT: every robot stops at once.
    static constexpr double kStopMaxSpeed_mps = 1.5;
    static constexpr double kStopBallDistance_m = 0.5;

    double packetTime_s = 0.0; // Unix time of the packet
    Stage stage = Stage::NormalFirstHalfPre;
    std::optional<double> stageTimeLeft_s; // negative in overtime
    Command command = Command::Halt;
    std::uint32_t commandCounter = 0;      // increments with every new command
    double commandTime_s = 0.0;            // Unix time the command was issued
    RefereeTeamInfo yellow, blue;
    std::optional<Eigen::Vector2d> designatedPosition_m; // ball placement target, field metres
    std::optional<bool> blueTeamOnPositiveHalf;
    std::optional<Command> nextCommand;
    std::optional<double> currentActionTimeLeft_s;
    QString statusMessage;
    QString sourceIdentifier;

    bool isHalt() const { return command == Command::Halt; }
    bool isStop() const { return command == Command::Stop; }
    // Robots may only move slowly and away from the ball: STOP, and the
    // opponents' side of every restart is the lead's to decide (not here).
    double maxSpeed_mps() const; // +inf when unrestricted, 0 in HALT
    double minBallDistance_m() const; // 0 when unrestricted

    static QString commandName(Command c); // the wire name, e.g. "HALT", "DIRECT_FREE_BLUE"
    static QString stageName(Stage s);     // e.g. "NORMAL_FIRST_HALF"
};

} // namespace ssl::net

Q_DECLARE_METATYPE(ssl::net::RefereeState)
