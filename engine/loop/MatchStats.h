#pragma once

#include "loop/LatencyStats.h"
#include "loop/MatchResult.h"
#include "sim/SimEvent.h"
#include "sim/SimReferee.h"
#include "sim/WorldTruth.h"

#include <optional>

namespace ssl::loop {

// What a match measures, from the simulator's truth and events and the
// referee's view, update by update (after the referee's own update):
//  - possession: running play's time, to the team that touched the ball last;
//  - shots: kicks whose straight line crosses the opponents' goal line between the posts;
//  - passes: other kicks; completed when the next robot to touch the ball is a teammate;
//  - stalls: > 20 s without the ball moving 5 cm, outside HALT and STOP;
//  - goals: as incidents, with the last robot to touch the ball and where it touched it;
//  - strategy cost: the engines' stage timings before the output, per frame.
// Score, fouls, placements and set pieces come from the referee.
class MatchStats
{
public:
    static constexpr double kStall_s = 20.0;
    static constexpr double kStillDistance_m = 0.05;
    static constexpr double kShotMinSpeed_mps = 1.0;

    void update(const sim::WorldTruth &truth, const std::vector<sim::SimEvent> &events, const sim::SimReferee &referee);
    // One engine frame's time of the stages before the output, µs: the
    // thread's CPU time (the budget) and the wall clock (what a loaded machine adds).
    void addStrategyTime(Team team, double cpu_us, double wall_us);
    MatchResult result(const sim::SimReferee &referee) const;

private:
    static size_t index(Team t) { return t == Team::Blue ? 0 : 1; }
    void closePass(std::optional<RobotId> nextToucher);

    double m_possession_s[2] = {0.0, 0.0};
    int m_shots[2] = {0, 0};
    int m_passesAttempted[2] = {0, 0};
    int m_passesCompleted[2] = {0, 0};
    std::optional<RobotId> m_openPass; // the kicker of a pass nobody touched yet
    std::optional<Team> m_lastTouch;
    // For the goal incidents: who touched the ball last, and where (a shot: where it was kicked).
    std::optional<RobotId> m_lastToucher;
    Eigen::Vector2d m_lastTouch_m = Eigen::Vector2d::Zero();
    int m_scoreSeen[2] = {0, 0};
    std::vector<MatchIncident> m_goalLog;
    std::optional<double> m_lastTime;
    std::optional<Eigen::Vector2d> m_stillAnchor;
    double m_stillSince_s = 0.0;
    bool m_stallCounted = false;
    int m_stalls = 0;
    double m_longestStill_s = 0.0;
    // The stall being counted (its incident is closed when the ball moves or play stops).
    std::optional<MatchIncident> m_openStall;
    std::vector<MatchIncident> m_stallLog;
    // The referee's command at each foul (the referee logs fouls, not commands).
    size_t m_foulsSeen = 0;
    std::vector<QString> m_foulCommands;
    std::optional<net::RefereeState::Command> m_previousCommand;
    void closeStall(double now_s);
    double m_time_s = 0.0;
    // A 5-minute match is 36 000 frames of both engines; longer ones keep the latest.
    static constexpr size_t kTimingSamples = 1u << 17;
    LatencyStats m_strategy{kTimingSamples}, m_strategyTeam[2]{LatencyStats{kTimingSamples}, LatencyStats{kTimingSamples}};
    LatencyStats m_strategyWall{kTimingSamples};
};

} // namespace ssl::loop
