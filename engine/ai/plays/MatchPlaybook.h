#pragma once

#include "ai/plays/PlayGeometry.h"
#include "ai/plays/PlayKind.h"
#include "ai/plays/PlaySelector.h"
#include "ai/roles/RoleAssigner.h"
#include "ai/skills/GetBall.h"
#include "ai/skills/GoalieSkill.h"
#include "ai/skills/KickSkill.h"
#include "ai/skills/MatchView.h"
#include "ai/skills/PassSkill.h"
#include "ai/skills/Receive.h"
#include "ai/skills/RobotOrder.h"

#include <map>
#include <optional>
#include <vector>

namespace ssl::ai {

// The match AI for one team: each frame the referee's situation picks a
// play (PlaySelector), the play fills role slots with positions, roles go
// to robots by time to reach (RoleAssigner, with hysteresis), and each
// role's skill gives the robot's order. Two styles:
//  - Station: the team's own play — the attacker shoots at the widest open
//    part of the goal or passes to the supporter with the best open lane
//    (chipped over a robot in the way), supporters stand where passes and
//    shots are open and receive a ball rolling at them, defenders stand on
//    the defense area's edge between ball and goal, the goalie blocks and
//    clears.
//  - Baseline: a deliberately simple opponent — every field robot chases
//    the ball and kicks it at the goal's centre, the goalie stays on its
//    line tracking the ball's y. Set pieces keep the rules' distances
//    (the same positions as Station's) so a referee does not drown in fouls.
class MatchPlaybook
{
public:
    enum class Style { Station, Baseline };
    // A kicker may not touch the ball again until another robot has: it is
    // kept off the ball this long after its kick.
    static constexpr double kDoubleTouchHold_s = 1.0;
    static constexpr double kPlacementTolerance_m = 0.05; // aim (the rule allows 0.15 m)
    static constexpr double kReleaseWait_s = 0.3;
    static constexpr double kFastBall_mps = 1.0;
    static constexpr double kRollingBall_mps = 0.2; // STOP and their free kicks keep clear of its rollout
    static constexpr double kStopSpeed_mps = 1.3; // STOP: the rule's 1.5 m/s less the planner's 0.2 m/s margin
    static constexpr double kDecisionKeep_s = 2.0;
    static constexpr double kPlacementWayDistance_m = 0.65; // body to their placement's way (the rule: 0.5 m)
    static constexpr double kSpotGap_m = 2.0 * RobotSpec::kSslRadius_m + 0.1; // between two robots' spots
    // Closer than the distance kept from the ball (or its way: 0.5 m by the
    // rule, more at their placement) plus this, a robot first gets straight
    // out to the nearest legal point: the planner's keep-out circle (0.05 m
    // more) would otherwise leave it braking where it is, and a robot just
    // outside it would be sent round by the nearest legal spot, which can
    // lie across the ball's way.
    static constexpr double kEscapeMargin_m = 0.07;
    static constexpr int kEscapeDirections = 24;
    static constexpr double kEscapeStep_m = 0.03, kEscapeReach_m = 1.5;
    // An escape line may pass this much closer to the ball's way than the
    // robot is (round a ball beside it, along a wall) and still count as
    // keeping its distance: the planner lets a robot that deep in the ball's
    // circle dip as much (ObstacleSet's circle slack).
    static constexpr double kEscapeDip_m = 0.01;

    explicit MatchPlaybook(Style style = Style::Station) : m_style(style) {}
    void setStyle(Style style)
    {
        if (style != m_style)
            clear();
        m_style = style;
    }
    Style style() const { return m_style; }

    // robots: ours the AI drives this frame (not tasked by the operator).
    // The orders come in the same order; valid until the next step().
    const std::vector<RobotOrder> &step(const MatchView &view, const std::vector<RobotId> &robots);
    PlayKind play() const { return m_selector.current(); }
    const PlaySelector &selector() const { return m_selector; }
    void clear();

private:
    struct Skills
    {
        KickSkill kick;
        PassSkill pass;
        ShootSkill shoot;
        GoalieSkill goalie;
        GetBall get;
        Receive receive;
    };
    enum class PlacePhase { Fetch, Carry, Release, Leave, Done };

    Skills &skills(RobotId id) { return m_skills[id]; }
    RobotOrder *orderOf(RobotId id);
    void noteKick(RobotId id, const RobotOrder &o, double now_s);
    bool keptOffBall(RobotId id, double now_s) const;

    // Plays (fill m_orders for m_field / m_goalie).
    void running(const MatchView &v);
    void baselineRunning(const MatchView &v);
    void formation(const MatchView &v, const PlayGeometry::Constraints &c, double clearance_m,
                   std::optional<RobotId> except = std::nullopt, bool ownHalfSpots = false);
    void setPieceKicker(const MatchView &v, bool kick, bool penalty);
    void placement(const MatchView &v);
    void goalieOrder(const MatchView &v, bool onLine, bool mayClear, const PlayGeometry::Constraints *c = nullptr);
    // Robots within c.ballDistance_m + kEscapeMargin_m of the ball and c.path first get straight
    // out, to a point the ball rule allows, on a line that never comes
    // closer to the ball's way (inside the walls, apart from teammates).
    void keepOffBall(const MatchView &v, const PlayGeometry::Constraints &c);
    // Teammates already clear whose spots lie on such a way out move on
    // along it, past its end: a robot getting out behind a teammate
    // standing in its way brakes there, still too close (STOP_DISTANCE).
    struct EscapeWay
    {
        RobotId robot;
        Eigen::Vector2d from_m, to_m;
    };
    void makeWay(const MatchView &v, const PlayGeometry::Constraints &c, const std::vector<EscapeWay> &ways);
    // STOP and free kicks (rules: ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA): a robot
    // within 0.2 m of the opponents' defense area first leaves it the nearest
    // way, whatever its spot (a formation spot across the area would take it
    // through, past the 2 s the rule allows). Before keepOffBall: a robot
    // also too close to the ball gets its way out instead (the nearest
    // legal point can lie past the ball: a3's robot braked, boxed in).
    void leaveTheirDefenseArea(const MatchView &v, const PlayGeometry::Constraints &c);
    // The rolling ball's way until it rests (BallRollout), empty when it is (nearly) still.
    std::vector<Eigen::Vector2d> rollout(const MatchView &v) const;
    RobotOrder attackerOrder(const MatchView &v, const tracking::TrackedRobot &me, const std::vector<RobotId> &supporters);
    std::optional<RobotId> nearestToBall(const MatchView &v, const std::vector<RobotId> &from) const;

    Style m_style;
    PlaySelector m_selector;
    RoleAssigner m_roles;
    std::map<RobotId, Skills> m_skills;
    std::vector<RobotOrder> m_orders;
    std::vector<RobotId> m_field; // this frame: our field players the AI drives (goalie and substitutes apart)
    std::optional<RobotId> m_goalie;
    // Set pieces.
    std::optional<RobotId> m_kicker;
    std::optional<RobotId> m_lastKicker;
    double m_lastKick_s = -1e9;
    PlacePhase m_place = PlacePhase::Fetch;
    double m_placeSince_s = 0.0;
    Eigen::Vector2d m_placeHeading = Eigen::Vector2d::UnitX();
    std::optional<Eigen::Vector2d> m_placeDir; // the fetch's way round the ball, kept while it works
    // The attacker's choice (kept while it handles the ball): who made it
    // and when. Another attacker (the receiver of that very pass) decides
    // afresh, and so does one that has held the ball kDecisionKeep_s without
    // getting it away (the lane it chose has closed).
    std::optional<RobotId> m_passTo;
    std::optional<RobotId> m_decidedBy;
    double m_decidedAt_s = 0.0;
    std::vector<Eigen::Vector2d> m_supportSpots; // last frame's supporter spots (PlayGeometry::supporters keeps them)
};

} // namespace ssl::ai
