#pragma once

#include "core/FieldGeometry.h"
#include "net/RefereeState.h"
#include "sim/RefereeFoul.h"
#include "sim/SimEvent.h"
#include "sim/WorldTruth.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <set>
#include <vector>

namespace ssl::sim {

struct SimRefereeConfig
{
    // SSL rules' figures.
    static constexpr double kStopSpeed_mps = 1.5;
    static constexpr double kBallDistance_m = 0.5;   // STOP and the defenders at a free kick
    static constexpr double kCrashSpeed_mps = 1.5;
    static constexpr double kCrashBothWithin_mps = 0.3; // speeds this close: both robots are to blame
    static constexpr double kMaxBallSpeed_mps = 6.5;
    static constexpr double kInPlayDistance_m = 0.05; // the ball is in play once it moved this far
    static constexpr double kFieldLineMargin_m = 0.2; // free-kick positions keep this from the field lines …
    static constexpr double kDefenseAreaMargin_m = 1.0; // … and this from both defense areas
    static constexpr double kPlacementRobotClearance_m = 0.05; // robots this far from the placed ball
    // ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA: in STOP and free kicks every robot's
    // body keeps this from the opponents' defense area (after the grace time).
    static constexpr double kDefenseAreaDistance_m = 0.2;
    // BOT_INTERFERED_PLACEMENT: the placing team's opponents keep 0.5 m
    // (body) from the segment ball → designated position; one inside it for
    // longer than the grace interferes (the league's auto-referees allow 2 s).
    static constexpr double kPlacementKeepOut_m = 0.5;
    static constexpr double kPlacementInterferenceGrace_s = 2.0;
    static constexpr double kPlacementInterferenceExtra_s = 10.0; // added to the placement's time per interference
    // No placement is needed for a ball at rest in the field this close to
    // the designated position and this clear of both defense areas.
    static constexpr double kNoPlacementDistance_m = 1.0;
    static constexpr double kNoPlacementAreaClearance_m = 0.7;
    // A ball no robot can take on its dribbler is out of reach: the referee
    // places it by hand, as a human referee would (no team gets a placement
    // it cannot do). Reachable: some way round the ball puts a robot, its
    // front at the ball, this clear of the field wall and the goals' walls
    // (what a planner keeps). Out of reach: the slot between a goal's back
    // wall and the field wall, the pocket between a goal's side wall and
    // the field wall (b9 of the matches), a corner of the walls.
    static constexpr double kReachClearance_m = 0.02;
    static constexpr int kReachDirections = 72;

    FieldGeometry field = FieldGeometry::divisionB();
    double halfDuration_s = 300.0;   // stage time of each half
    double halfTimeBreak_s = 5.0;    // HALT between the halves
    int maxRobotsPerTeam = 6;        // max_allowed_bots (division B 6, A 11)
    bool blueOnPositiveHalf = false; // first half; the teams change sides at half time
    int blueGoalkeeper = 0, yellowGoalkeeper = 0;
    Team firstKickoff = Team::Blue;
    // Teams place the ball (BALL_PLACEMENT); off: the referee puts it there itself.
    bool teamsPlaceBall = true;
    // Timing. The rules give the placement (30 s, 0.15 m) and free kick (10 s
    // division B, 5 s A) limits; the others are a game controller operator's habits.
    double stopHold_s = 2.0;          // STOP before the next restart is called
    double prepareTime_s = 3.0;       // PREPARE_KICKOFF / PREPARE_PENALTY → NORMAL_START
    double placementTimeout_s = 30.0;
    double placementTolerance_m = 0.15;
    double placementBallSpeed_mps = 0.1; // the placed ball must be (nearly) at rest
    double freeKickTimeout_s = 10.0;
    double kickoffTimeout_s = 10.0;
    double noProgress_s = 10.0;       // running play without the ball moving → STOP, FORCE_START
    double stopGrace_s = 2.0;         // after STOP (or the referee moving the ball) robots have this long

    // Division "a" (12 × 9 m, 11 robots, 5 s free kicks) or "b" (9 × 6 m, 6 robots, 10 s).
    static SimRefereeConfig forDivision(bool divisionA);
};

// The station's own referee for the built-in simulator: a game controller
// and an automatic referee in one. It watches the simulator's truth and its
// events (touches, kicks, contacts) and says what the league's game
// controller would: stages with their time, commands with command_counter,
// next_command, designated_position, goalkeepers, sides, scores and foul
// counters — as net::RefereeState, the value the receiver decodes from the
// league's Referee message. Rules:
//  - a goal (ball fully over the goal line between the posts, below the
//    crossbar): STOP, ball to the centre, PREPARE_KICKOFF for the team that
//    conceded, NORMAL_START;
//  - ball out over a touch line: free kick for the other team than the last
//    toucher where it left (0.2 m in); over a goal line: goal kick (attacker
//    touched last) or corner kick (defender) — STOP, BALL_PLACEMENT for the
//    kicking team, DIRECT_FREE;
//  - an opponent of the placing team within 0.5 m (body) of the segment
//    ball → designated position for more than 2 s: BOT_INTERFERED_PLACEMENT,
//    10 s more for the placement (each stay), one foul per placement;
//  - placement not done (ball within 0.15 m, at rest, robots 0.05 m away)
//    within 30 s: a foul; the referee places the ball itself and goes on;
//  - free kick / kickoff not taken in time, or running play without the
//    ball moving: FORCE_START;
//  - fouls counted by kind (RefereeFoul.h); touching the ball in a defense
//    area gives the other team a free kick, the others are counted only.
// Deterministic: everything depends on the truths and events given.
class SimReferee
{
public:
    using Command = net::RefereeState::Command;
    using Stage = net::RefereeState::Stage;

    enum class RestartKind { Kickoff, FreeKick, Penalty, ForceStart };
    struct Placement
    {
        Team team = Team::Blue;
        Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
        double issued_s = 0.0;
        std::optional<double> succeeded_s; // by the team, within the time
        bool failed = false;
        int interferences = 0; // opponents' stays in its way longer than the grace (the first one is the foul)
        double extra_s = 0.0;  // time added for them
    };
    struct SetPiece
    {
        RestartKind kind = RestartKind::FreeKick;
        Team team = Team::Blue;
        double issued_s = 0.0;
        std::optional<double> taken_s; // the ball was put in play by the team in time
        bool timedOut = false;         // FORCE_START instead
        bool goal = false;             // the team scored before the next stoppage
    };

    explicit SimReferee(const SimRefereeConfig &config = {});
    const SimRefereeConfig &config() const { return m_config; }

    // Automatic: the rules above run. Off: only the operator's commands (a
    // game controller without an automatic referee); the stage clock still runs.
    void setAutomatic(bool on) { m_automatic = on; }
    bool automatic() const { return m_automatic; }

    // The match begins: STOP, then the first kickoff.
    void start(double now_s);
    // One look at the world: the truth now and the simulator's events since the last call.
    void update(const WorldTruth &truth, const std::vector<SimEvent> &events);

    // The operator, as at a game controller. A designated position is used by
    // BALL_PLACEMENT (required) and the free kicks (else: where the ball is).
    // Returns an empty string or why the command was refused.
    QString command(Command c, std::optional<Eigen::Vector2d> designated, double now_s);
    void goal(Team scorer, double now_s); // counts a goal; automatic: kickoff for the other team
    void setStage(Stage stage, double now_s);

    const net::RefereeState &state() const { return m_state; }
    const std::vector<RefereeFoul> &fouls() const { return m_fouls; }
    int foulCount(Team team, FoulKind kind) const;
    const std::vector<Placement> &placements() const { return m_placements; }
    const std::vector<SetPiece> &setPieces() const { return m_setPieces; }
    std::optional<RobotId> lastTouch() const { return m_lastTouch; }
    // Running play: the last restart was taken (or forced) and nothing stopped the game since.
    bool ballInPlay() const { return m_phase == Phase::Running; }
    bool finished() const { return m_state.stage == Stage::PostGame; }
    // Where the referee wants the ball put now (a failed placement, or
    // teamsPlaceBall off); taken once, the caller moves the simulator's ball.
    std::optional<Eigen::Vector2d> takeBallRelocation();
    // True once when the half-time break begins: at a field the teams'
    // handlers carry their robots to the other half during the break (the
    // simulator has no hands, so the match mirrors every robot through the
    // centre spot); without it a goalie would start the second half deep in
    // what is now the opponents' defense area, with STOP's 2 s to leave it.
    bool takeHalfTimeSwap();

    // The rules' geometry, for the tests and the AI's reading of them.
    // Which half (sign of x) the team's goal is on now.
    double goalSign(Team team) const;
    int goalkeeper(Team team) const;
    // A free-kick position that keeps 0.2 m from the field lines and 1 m from both defense areas.
    Eigen::Vector2d legalFreeKickPosition(Eigen::Vector2d p) const;
    // The robot's body reaches into the team's own defense area.
    bool inOwnDefenseArea(const RobotTruth &robot) const;
    bool insideDefenseArea(const Eigen::Vector2d &p, double sign, double margin_m) const;
    // From p to the defense area on the side `sign` (0 inside; the area ends at the goal line).
    double defenseAreaDistance(const Eigen::Vector2d &p, double sign) const;

private:
    enum class Phase { PreGame, Halted, Stopped, Placing, Preparing, AwaitingKick, Running, Timeout, HalfTime, PostGame };
    struct Restart
    {
        RestartKind kind = RestartKind::FreeKick;
        Team team = Team::Blue;
        std::optional<Eigen::Vector2d> position_m; // where the ball must be (none: where it is)
    };

    void issue(Command c, double now_s);
    void stopFor(const Restart &next, double now_s);
    void callRestart(double now_s);
    void takeEvent(const SimEvent &e, const WorldTruth &truth);
    void checkBall(const WorldTruth &truth);
    void checkStop(const WorldTruth &truth);
    void checkFreeKickDistance(const WorldTruth &truth);
    void checkDefenseAreaDistance(const WorldTruth &truth);
    void checkRobotCount(const WorldTruth &truth);
    void checkPlacement(const WorldTruth &truth);
    void checkPlacementInterference(const WorldTruth &truth, Placement &p);
    void advanceClock(double now_s);
    void endHalf(double now_s);
    void foul(FoulKind kind, Team team, double now_s, std::optional<RobotId> robot, const Eigen::Vector2d &where);
    void scored(Team scorer, double now_s);
    void ballInPlayNow(double now_s);
    Command restartCommand(const Restart &r) const;
    bool ballAt(const WorldTruth &truth, const Eigen::Vector2d &p) const;
    // The ball must be placed at p before the restart (SSL rules: not when it
    // rests in the field within 1 m of p and 0.7 m clear of the defense areas).
    bool placementNeeded(const WorldTruth &truth, const Eigen::Vector2d &p) const;
    bool outOfReach(const WorldTruth &truth) const; // no robot can take the ball on its dribbler
    static Command placementCommand(Team t);
    static Team other(Team t) { return t == Team::Blue ? Team::Yellow : Team::Blue; }
    net::RefereeTeamInfo &info(Team t) { return t == Team::Blue ? m_state.blue : m_state.yellow; }

    SimRefereeConfig m_config;
    bool m_automatic = true;
    net::RefereeState m_state;
    Phase m_phase = Phase::PreGame;
    double m_now_s = 0.0;
    double m_phaseStart_s = 0.0;
    double m_stopGraceUntil_s = 0.0;
    std::optional<Restart> m_pending;
    std::optional<Eigen::Vector2d> m_kickSpot;    // AwaitingKick: where the ball was when it was called
    std::optional<Eigen::Vector2d> m_relocation;
    bool m_halfTimeSwap = false;
    std::optional<RobotId> m_lastTouch;
    Eigen::Vector2d m_progressAnchor = Eigen::Vector2d::Zero();
    double m_progressSince_s = 0.0;
    std::optional<Eigen::Vector2d> m_lastBall;
    std::set<std::pair<int, int>> m_stopSpeeding, m_stopTooClose, m_freeKickTooClose,
        m_nearDefenseArea; // (team, id) in violation
    std::map<std::pair<int, int>, double> m_inPlacementWay; // (team, id) → since when inside the placement's keep-out
    std::set<std::pair<int, int>> m_placementInterfered;  // fouled already this stay
    double m_interferenceOf_s = -1.0;                       // the placement (issue time) the two above are for
    std::set<int> m_tooMany;                      // teams over the limit
    std::vector<RefereeFoul> m_fouls;
    std::vector<Placement> m_placements;
    std::vector<SetPiece> m_setPieces;
    bool m_started = false;
};

} // namespace ssl::sim
