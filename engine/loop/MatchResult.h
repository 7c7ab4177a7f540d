#pragma once

#include "core/Team.h"
#include "loop/MatchIncident.h"
#include "loop/Playbook.h"

#include <QJsonObject>
#include <QString>

#include <map>
#include <vector>

namespace ssl::loop {

// Set pieces of one kind for one team: how many were called, taken in
// time, forced (FORCE_START instead) and ended in the team's goal before
// the next stoppage.
struct SetPieceCount
{
    int awarded = 0;
    int taken = 0;
    int timedOut = 0;
    int goals = 0;
};

struct TeamMatchResult
{
    Playbook playbook = Playbook::Operator;
    int score = 0;
    double possession = 0.0; // share of running play in which this team touched the ball last
    int shots = 0;           // kicks aimed between the opponents' posts
    int passesAttempted = 0; // other kicks, once the next robot touched the ball (or play stopped)
    int passesCompleted = 0; // … and that robot was a teammate
    std::map<QString, int> fouls; // by kind (every kind listed, 0 included)
    // Decided placements (done or failed); one still going when the match
    // ended is counted apart, as neither.
    int placementAttempts = 0, placementSuccesses = 0, placementUnfinished = 0;
    std::map<QString, SetPieceCount> setPieces; // "kickoff", "free_kick", "penalty"
};

// Everything a simulated match measured, from the simulator's truth, its
// events and the referee (plus the engines' stage timings).
struct MatchResult
{
    QString division;      // "a" or "b"
    std::uint64_t seed = 0;
    double duration_s = 0.0;  // stage time played (both halves)
    double simulated_s = 0.0; // virtual time, breaks and stoppages included
    double wall_s = 0.0;
    bool finished = false;    // the referee reached POST_GAME
    TeamMatchResult blue, yellow;
    int placementAttempts = 0, placementSuccesses = 0, placementUnfinished = 0; // as per team
    double placementMedian_s = 0.0;        // successful placements, issued → done
    std::vector<double> placementTimes_s;  // every successful one
    int commands = 0;                      // referee commands issued
    // World + strategy + motion + safety per frame, both teams: the engine
    // thread's CPU time (one core's budget) and the wall clock.
    double strategyP50_ms = 0.0, strategyP99_ms = 0.0;
    double strategyBlueP99_ms = 0.0, strategyYellowP99_ms = 0.0;
    double strategyWallP50_ms = 0.0, strategyWallP99_ms = 0.0;
    int stalls = 0;                 // > 20 s without the ball moving, outside HALT and STOP
    double longestStill_s = 0.0;    // the longest such stretch
    std::vector<MatchIncident> incidents; // every foul and stall, in time order

    const TeamMatchResult &team(Team t) const { return t == Team::Blue ? blue : yellow; }
    TeamMatchResult &team(Team t) { return t == Team::Blue ? blue : yellow; }
    int fouls(Team t, const QString &kind) const;
    QJsonObject toJson() const;
};

} // namespace ssl::loop
