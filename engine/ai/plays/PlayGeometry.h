#pragma once

#include "ai/skills/MatchView.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::ai {

// Rule-conform positions for the plays: every constraint a set piece puts
// on where a robot may stand, and the spots the plays use (defenders on the
// defense area's edge between ball and goal, supporters where passes are
// open), in the field frame of a MatchView (our goal's side included).
class PlayGeometry
{
public:
    // Margins beyond the rules' numbers (tracking error, the robot's stop).
    static constexpr double kBallMargin_m = 0.1;        // beyond 0.5 m from the ball (to the robot's body)
    static constexpr double kDefenseMargin_m = 0.25;    // from either defense area (rules: 0.2 m in STOP and free kicks)
    static constexpr double kFieldMargin_m = 0.1;       // inside the field lines
    static constexpr double kHalfMargin_m = 0.05;       // own half: the whole body, and this

    struct Constraints
    {
        std::optional<Eigen::Vector2d> ball;             // keep ballDistance_m (body to ball centre) from it
        double ballDistance_m = 0.5;
        // … and from the ball's way ahead, ball → path[0] → path[1] …: the
        // placement's segment to the target, a rolling ball's rollout.
        std::vector<Eigen::Vector2d> path;
        bool ownHalf = false;                            // body entirely in our half
        bool outsideCentreCircle = false;                // body outside the centre circle
        std::optional<double> behindBall_m;              // at least this far behind the ball (x, away from `behindGoalSign`'s goal)…
        double behindGoalSign = 1.0;                     // … the goal the ball will be kicked at (+1: +x)
        bool ownDefenseAreaAllowed = false;              // the goalie
        // Body this far from our defense area (the rules ask 0.2 m only from
        // the opponents'; ours gets it too, as a place to stand) …
        double ownDefenseAreaMargin_m = 0.2;
        // Body this far from theirs (the rules' distance, kTheirDefenseAreaDistance_m; a way out for a
        // robot already closer may keep only what it has).
        double theirDefenseAreaDistance_m = 0.2;
        bool insideField = true;                         // else inside the walls (the run-off), kWallMargin_m clear
    };
    static constexpr double kWallMargin_m = 0.05;
    // The rules' distance (body) from the opponents' defense area in STOP and free kicks.
    static constexpr double kTheirDefenseAreaDistance_m = 0.2;
    // … and on the way there at least this (the planner's margin round our area).
    static constexpr double kOwnDefenseAreaPassMargin_m = 0.05;

    PlayGeometry(const MatchView &view) : m_view(view) {}

    // The nearest point to p that meets every constraint (projections, a few rounds).
    Eigen::Vector2d legalise(Eigen::Vector2d p, const Constraints &c) const;
    static constexpr double kSearchStep_m = 0.1, kMaxSearch_m = 2.0, kSearchSlack_m = 0.05;
    static constexpr int kSearchAngles = 16;
    bool legal(const Eigen::Vector2d &p, const Constraints &c, double slack_m = 1e-3) const;
    // The body's distance from the ball and its way ahead (c.path): what the
    // rule's 0.5 m is measured against. Infinite without a ball.
    double ballGap(const Eigen::Vector2d &p, const Constraints &c) const;
    // The unit direction from the nearest point of the ball's way to p
    // (straight away from it; our goal's direction when p is on it).
    Eigen::Vector2d awayFromBall(const Eigen::Vector2d &p, const Constraints &c) const;
    // legalise(), and at least gap_m from the first `count` points of `taken`.
    Eigen::Vector2d legaliseApart(const Eigen::Vector2d &p, const Constraints &c, const Eigen::Vector2d *taken,
                                  std::size_t count, double gap_m) const;

    // n defenders side by side on the edge of our defense area (grown by
    // margin) where the line from the ball to our goal's centre crosses it.
    std::vector<Eigen::Vector2d> defenders(int n, const Eigen::Vector2d &ball_m) const;
    // Supporter spots: n points in the half we attack (or, ownHalf, in ours)
    // spread across the field, those with an open lane from the ball first.
    // Spots in `kept` (last frame's) score kKeepSpotScore more: the ranking
    // moves with the ball and the opponents, and robots sent to a new spot
    // every few frames cross the field (and their defense area's band) for nothing.
    static constexpr double kKeepSpotScore = 1.0;
    static constexpr double kSupporterAreaGap_m = 0.5; // a supporter spot's body to their defense area's front
    std::vector<Eigen::Vector2d> supporters(int n, const Eigen::Vector2d &ball_m, bool ownHalf, RobotId passer,
                                            const std::vector<Eigen::Vector2d> &kept = {}) const;
    // The point of the grown defense-area rectangle on the ray from the goal centre towards `towards`.
    Eigen::Vector2d defenseEdge(const Eigen::Vector2d &towards_m, double grow_m) const;

private:
    // One pass of projections onto each constraint, a few rounds.
    Eigen::Vector2d project(Eigen::Vector2d p, const Constraints &c) const;

    const MatchView &m_view;
};

} // namespace ssl::ai
