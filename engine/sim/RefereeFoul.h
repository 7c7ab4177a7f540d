#pragma once

#include "core/Team.h"

#include <Eigen/Core>

#include <QString>

#include <optional>

namespace ssl::sim {

// What the station's referee counts as a foul (SSL rules, "fouls"): the
// kinds a team's AI must never commit.
enum class FoulKind {
    StopSpeed,             // faster than 1.5 m/s while STOP is in force (after the grace time)
    StopDistance,          // body closer than 0.5 m to the ball while STOP is in force
    Collision,             // robots of both teams crash at > 1.5 m/s relative speed along the line between them
    DefenderInDefenseArea, // a robot other than the keeper touches the ball while (partly) in its own defense area
    AttackerInDefenseArea, // a robot touches the ball while it is inside the opponents' defense area
    TooManyRobots,         // more robots on the field than max_allowed_bots
    BallPlacementFailure,  // the ball is not within 0.15 m of the designated position in time
    FreeKickDistance,      // a defender closer than 0.5 m to the ball before a free kick / kickoff is taken
    BallSpeed,             // a kick faster than 6.5 m/s
    PlacementInterference, // an opponent of the placing team stays within 0.5 m of the ball's way for > 2 s
    AttackerNearDefenseArea // in STOP or a free kick, a body within 0.2 m of the opponents' defense area
};

constexpr FoulKind kAllFoulKinds[] = {FoulKind::StopSpeed,          FoulKind::StopDistance,
                                      FoulKind::Collision,          FoulKind::DefenderInDefenseArea,
                                      FoulKind::AttackerInDefenseArea, FoulKind::TooManyRobots,
                                      FoulKind::BallPlacementFailure, FoulKind::FreeKickDistance,
                                      FoulKind::BallSpeed,          FoulKind::PlacementInterference,
                                      FoulKind::AttackerNearDefenseArea};

// The name in JSON and on screen, e.g. "stop_speed".
inline QString foulName(FoulKind k)
{
    switch (k) {
    case FoulKind::StopSpeed: return QStringLiteral("stop_speed");
    case FoulKind::StopDistance: return QStringLiteral("stop_distance");
    case FoulKind::Collision: return QStringLiteral("collision");
    case FoulKind::DefenderInDefenseArea: return QStringLiteral("defender_in_defense_area");
    case FoulKind::AttackerInDefenseArea: return QStringLiteral("attacker_in_defense_area");
    case FoulKind::TooManyRobots: return QStringLiteral("too_many_robots");
    case FoulKind::BallPlacementFailure: return QStringLiteral("ball_placement_failure");
    case FoulKind::FreeKickDistance: return QStringLiteral("free_kick_distance");
    case FoulKind::BallSpeed: return QStringLiteral("ball_speed");
    case FoulKind::PlacementInterference: return QStringLiteral("placement_interference");
    case FoulKind::AttackerNearDefenseArea: return QStringLiteral("attacker_too_close_to_defense_area");
    }
    return QStringLiteral("unknown");
}

struct RefereeFoul
{
    FoulKind kind = FoulKind::StopSpeed;
    Team team = Team::Blue;
    double time_s = 0.0;
    std::optional<RobotId> robot;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); // where (robot or ball)
};

} // namespace ssl::sim
