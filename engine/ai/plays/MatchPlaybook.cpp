#include "ai/plays/MatchPlaybook.h"

#include "ai/skills/BallContact.h"
#include "ai/skills/BallPath.h"
#include "ai/skills/BallRollout.h"
#include "ai/skills/Dribble.h"
#include "ai/skills/GoToPose.h"
#include "ai/skills/GoalWindow.h"
#include "ai/skills/Intercept.h"
#include "ai/skills/ReachTime.h"
#include "ai/skills/Receive.h"
#include "ai/skills/TurnWithBall.h"
#include "core/Angle.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

namespace {
// Planner clearance that keeps a robot's path out of the rule's 0.5 m
// (0.5 m + our radius + a little), for plays where the ball is not ours to touch.
constexpr double kRuleClearance_m = 0.5 + RobotSpec::kSslRadius_m + 0.05;
// A supporter receives a ball rolling at it, passing this close.
constexpr double kReceiveLane_m = 0.6;
// Our goalie stands this far from the ball in STOP-like plays (body ≥ 0.5 m).
constexpr double kSubstituteOutside_m = 0.15; // beyond the touch line (body off the field)

Eigen::Vector2d ballOr(const MatchView &v, const Eigen::Vector2d &fallback)
{
    const tracking::TrackedBall *b = v.ball();
    return b ? b->position_m : fallback;
}
} // namespace

void MatchPlaybook::clear()
{
    m_selector.clear();
    m_roles.clear();
    m_supportSpots.clear();
    m_skills.clear();
    m_orders.clear();
    m_kicker.reset();
    m_lastKicker.reset();
    m_lastKick_s = -1e9;
    m_place = PlacePhase::Fetch;
    m_placeDir.reset();
    m_passTo.reset();
    m_decidedBy.reset();
}

RobotOrder *MatchPlaybook::orderOf(RobotId id)
{
    for (RobotOrder &o : m_orders)
        if (o.robot == id)
            return &o;
    return nullptr;
}

void MatchPlaybook::noteKick(RobotId id, const RobotOrder &o, double now)
{
    if (o.kickSpeed_mps > 0.0) {
        m_lastKicker = id;
        m_lastKick_s = now;
    }
}

bool MatchPlaybook::keptOffBall(RobotId id, double now) const
{
    return m_lastKicker && *m_lastKicker == id && now - m_lastKick_s < kDoubleTouchHold_s;
}

std::optional<RobotId> MatchPlaybook::nearestToBall(const MatchView &v, const std::vector<RobotId> &from) const
{
    const tracking::TrackedBall *b = v.ball();
    std::optional<RobotId> best;
    double bestT = 1e9;
    for (RobotId id : from) {
        const auto *r = v.robotState(id);
        if (!r || !b)
            continue;
        double t = ReachTime::estimate(r->position_m, b->position_m, v.limits);
        if (m_kicker && *m_kicker == id)
            t -= RoleAssigner::kSwitchMargin_s; // hysteresis: keep the kicker chosen
        if (t < bestT) {
            bestT = t;
            best = id;
        }
    }
    return best;
}

const std::vector<RobotOrder> &MatchPlaybook::step(const MatchView &v, const std::vector<RobotId> &robots)
{
    const PlayKind play = m_selector.select(v);
    if (m_selector.changed()) {
        m_kicker.reset();
        m_place = PlacePhase::Fetch;
        m_placeDir.reset();
        m_passTo.reset();
        m_decidedBy.reset();
        for (auto &[id, s] : m_skills) {
            s.kick.reset();
            s.pass.reset();
            s.shoot.reset();
            s.get.reset();
        }
    }
    m_orders.clear();
    m_field.clear();
    m_goalie.reset();
    std::vector<RobotId> tracked;
    for (RobotId id : robots) {
        RobotOrder o = RobotOrder::stand(id);
        m_orders.push_back(o);
        if (v.robotState(id))
            tracked.push_back(id);
    }
    if (play == PlayKind::Halt) {
        for (RobotOrder &o : m_orders) {
            o.motion = RobotOrder::Motion::Halt;
            o.skill = SkillKind::Halt;
        }
        return m_orders;
    }

    // Substitutions: more robots than the referee allows (yellow cards) —
    // the highest ids leave over the touch line near the halfway line.
    int allowed = static_cast<int>(tracked.size());
    if (v.referee) {
        const auto &info = v.ourTeam == Team::Blue ? v.referee->blue : v.referee->yellow;
        if (info.maxAllowedBots)
            allowed = std::max(0, *info.maxAllowedBots);
    }
    for (RobotId id : tracked)
        if (id.id == v.goalieId)
            m_goalie = id;
    int onField = m_goalie ? 1 : 0;
    int substitute = 0;
    for (RobotId id : tracked) {
        if (m_goalie && id == *m_goalie)
            continue;
        if (onField < allowed) {
            ++onField;
            m_field.push_back(id);
            continue;
        }
        RobotOrder *o = orderOf(id);
        const double side = v.ourGoalSign();
        const Eigen::Vector2d spot(side * (0.3 + 0.25 * substitute++), -(v.field->halfWidth() + kSubstituteOutside_m));
        *o = GoToPose::order(id, spot, std::nullopt, kRuleClearance_m);
        o->role = Role::Substitute;
    }
    if (m_goalie && allowed == 0)
        m_goalie.reset();

    const Eigen::Vector2d ball = ballOr(v, Eigen::Vector2d::Zero());
    PlayGeometry::Constraints rule;
    rule.ball = ball;

    switch (play) {
    case PlayKind::None:
    case PlayKind::Halt:
        break;
    case PlayKind::Break:
    case PlayKind::Timeout:
        for (RobotId id : m_field)
            orderOf(id)->skill = SkillKind::Stand;
        if (m_goalie)
            orderOf(*m_goalie)->role = Role::Goalie;
        break;
    case PlayKind::Stop: {
        // A ball still rolling (out over a line and back off the wall) is
        // kept 0.5 m from all the way to where it rests.
        PlayGeometry::Constraints c = rule;
        c.path = rollout(v);
        formation(v, c, 0.0);
        goalieOrder(v, false, false, &c);
        leaveTheirDefenseArea(v, c);
        keepOffBall(v, c); // last: its ways out end out of their area's band too
        // The rule's 1.5 m/s with a margin: the firmware's speed loop overshoots a little.
        for (RobotOrder &o : m_orders)
            o.maxSpeed_mps = std::min(o.maxSpeed_mps.value_or(kStopSpeed_mps), kStopSpeed_mps);
        break;
    }
    case PlayKind::Running:
        if (m_style == Style::Station)
            running(v);
        else
            baselineRunning(v);
        break;
    case PlayKind::KickoffOursPrepare:
    case PlayKind::KickoffOurs: {
        PlayGeometry::Constraints c = rule;
        c.ownHalf = true;
        c.outsideCentreCircle = true;
        setPieceKicker(v, play == PlayKind::KickoffOurs, false);
        formation(v, c, kRuleClearance_m, m_kicker, true);
        goalieOrder(v, false, false);
        break;
    }
    case PlayKind::KickoffTheirsPrepare:
    case PlayKind::KickoffTheirs: {
        PlayGeometry::Constraints c = rule;
        c.ownHalf = true;
        c.outsideCentreCircle = true;
        formation(v, c, kRuleClearance_m, std::nullopt, true);
        goalieOrder(v, false, false);
        break;
    }
    case PlayKind::PenaltyOursPrepare:
    case PlayKind::PenaltyOurs: {
        PlayGeometry::Constraints c = rule;
        c.behindBall_m = 1.0 + PlayGeometry::kBallMargin_m;
        c.behindGoalSign = v.attackSign();
        setPieceKicker(v, play == PlayKind::PenaltyOurs, true);
        formation(v, c, kRuleClearance_m, m_kicker, true);
        goalieOrder(v, false, false);
        break;
    }
    case PlayKind::PenaltyTheirsPrepare:
    case PlayKind::PenaltyTheirs: {
        PlayGeometry::Constraints c = rule;
        c.behindBall_m = 1.0 + PlayGeometry::kBallMargin_m;
        c.behindGoalSign = v.ourGoalSign();
        formation(v, c, kRuleClearance_m, std::nullopt, false);
        // Touching the goal line until the kick; then the goalie plays.
        goalieOrder(v, play == PlayKind::PenaltyTheirsPrepare || !m_selector.ballMoved(), play == PlayKind::PenaltyTheirs);
        break;
    }
    case PlayKind::FreeKickOurs:
        setPieceKicker(v, true, false);
        formation(v, rule, 0.0, m_kicker);
        goalieOrder(v, false, false);
        leaveTheirDefenseArea(v, rule);
        break;
    case PlayKind::FreeKickTheirs: {
        PlayGeometry::Constraints c = rule;
        c.path = rollout(v);
        formation(v, c, kRuleClearance_m);
        goalieOrder(v, false, false, &c);
        leaveTheirDefenseArea(v, c);
        keepOffBall(v, c); // last: its ways out end out of their area's band too
        break;
    }
    case PlayKind::PlacementOurs:
        placement(v);
        break;
    case PlayKind::PlacementTheirs: {
        PlayGeometry::Constraints c = rule;
        if (v.referee && v.referee->designatedPosition_m)
            c.path = {*v.referee->designatedPosition_m};
        // The rule's 0.5 m from the ball's way (BOT_INTERFERED_PLACEMENT) with
        // room to spare: the way moves with the ball, and a robot hovering at
        // the edge of it for 2 s is a foul (5 in 10 matches at the plain 0.5 m).
        c.ballDistance_m = kPlacementWayDistance_m;
        formation(v, c, kRuleClearance_m);
        goalieOrder(v, false, false, &c);
        keepOffBall(v, c);
        break;
    }
    }
    for (const RobotOrder &o : m_orders)
        noteKick(o.robot, o, v.time_s);
    return m_orders;
}

std::vector<Eigen::Vector2d> MatchPlaybook::rollout(const MatchView &v) const
{
    const tracking::TrackedBall *b = v.ball();
    const Eigen::Vector2d vel = v.ballVelocity();
    if (!b || vel.norm() < kRollingBall_mps)
        return {};
    return BallRollout::path(b->position_m, vel, *v.field, BallPath::kRollingDeceleration_mps2);
}

void MatchPlaybook::keepOffBall(const MatchView &v, const PlayGeometry::Constraints &c)
{
    if (!c.ball)
        return;
    const PlayGeometry g(v);
    const double wanted = c.ballDistance_m + PlayGeometry::kBallMargin_m;
    const double escapeGap = c.ballDistance_m + kEscapeMargin_m;
    // Where the robots that must get out are, and where those already sent
    // out go: two robots getting out the same way would block each other
    // (the later one brakes behind the first, still too close). A teammate
    // that is already clear is not a spot taken: it makes way (below).
    const auto mustEscape = [&](RobotId id) {
        const auto *me = v.robotState(id);
        return me && g.ballGap(me->position_m, c) < escapeGap;
    };
    std::vector<std::pair<RobotId, Eigen::Vector2d>> taken;
    if (v.world)
        for (const auto &r : v.world->robots)
            if (v.isOurs(r.robot) && (mustEscape(r.robot) || (m_goalie && r.robot == *m_goalie)))
                taken.push_back({r.robot, r.position_m});
    std::vector<EscapeWay> ways;
    const auto unclaimed = [&](RobotId id, const Eigen::Vector2d &q) {
        for (const auto &[other, at] : taken)
            if (other != id && (q - at).norm() < kSpotGap_m)
                return false;
        return true;
    };
    auto escape = [&](RobotId id, bool goalie) {
        const auto *me = v.robotState(id);
        RobotOrder *o = orderOf(id);
        if (!me || !o)
            return;
        const Eigen::Vector2d p = me->position_m;
        const double gap0 = g.ballGap(p, c);
        if (gap0 >= escapeGap)
            return;
        PlayGeometry::Constraints out;
        out.ball = c.ball;
        out.ballDistance_m = c.ballDistance_m;
        out.path = c.path;
        out.ownDefenseAreaAllowed = goalie;
        out.ownDefenseAreaMargin_m = PlayGeometry::kOwnDefenseAreaPassMargin_m;
        // Straight lines out in every direction: the shortest one that never
        // comes closer to the ball's way than the robot is now, but for
        // kEscapeDip_m (the planner lets it leave its keep-out circle only
        // so), ending as close to our area as the planner passes it by (there
        // is no rule to stand off our own area; a robot at its corner with
        // the ball rolling at it has no other way out), inside the field lines
        // if it can, else in the run-off (a robot between the ball and the
        // wall gets out along the wall). Boxed in (every such line meets a
        // wall or a defense area first): the line that comes least closer on
        // its way, then the shortest — the planner finds the curve round.
        // The body's distance to their area now (per axis, as the area test
        // grows it): a robot already in the area's band may pass on through
        // it as far from the area as it is (it ends out of the band).
        const FieldGeometry &f = *v.field;
        const double ax = v.attackSign() * p.x();
        const double areaGap = std::max({f.halfLength() - f.defenseAreaDepth_m - ax, std::abs(p.y()) - 0.5 * f.defenseAreaWidth_m,
                                         0.0}) - v.robot.radius_m;
        const double passTheirs = std::clamp(areaGap - 1e-3, 0.0, PlayGeometry::kTheirDefenseAreaDistance_m);
        std::optional<Eigen::Vector2d> to;
        double bestLength = 1e9, bestMinGap = -1e9;
        bool monotone = false, throughOurArea = false;
        // Last, for a robot at our area's corner with the ball rolling at
        // it and teammates on the way along the edge (a2, b2, b3): through
        // our own area, which no rule keeps a robot out of while it does not
        // touch the ball — taken only if that line keeps its distance.
        struct Pass
        {
            bool insideField, ourArea;
        };
        // Not at their placement: their placer may fetch the ball out of our
        // area, and ours crossing it hopped between ways in front of it as
        // the ball moved (b3: four interference fouls in one match).
        const bool ourAreaOpen = !goalie && play() != PlayKind::PlacementTheirs;
        for (const Pass pass : {Pass{true, false}, Pass{false, false}, Pass{false, true}}) {
            if (pass.ourArea && !ourAreaOpen)
                break;
            out.insideField = pass.insideField;
            out.ownDefenseAreaAllowed = goalie || pass.ourArea;
            PlayGeometry::Constraints walls = out;
            walls.ball.reset();
            walls.ownDefenseAreaMargin_m = PlayGeometry::kOwnDefenseAreaPassMargin_m; // may pass close by ours
            walls.theirDefenseAreaDistance_m = passTheirs; // … and through their band, no closer than now
            for (int k = 0; k < kEscapeDirections; ++k) {
                const double a = 2.0 * kPi * k / kEscapeDirections;
                const Eigen::Vector2d d(std::cos(a), std::sin(a));
                double minGap = gap0;
                for (double t = kEscapeStep_m; t <= kEscapeReach_m && !(monotone && t >= bestLength); t += kEscapeStep_m) {
                    const Eigen::Vector2d q = p + d * t;
                    if (!g.legal(q, walls))
                        break; // not through a defense area or over the line (the wall)
                    const double gap = g.ballGap(q, c);
                    minGap = std::min(minGap, gap);
                    if (gap < wanted)
                        continue;
                    if (!g.legal(q, out) || !unclaimed(id, q))
                        continue; // farther along the same line (past a teammate's spot, out of a band)
                    const bool m = minGap >= gap0 - kEscapeDip_m;
                    if (pass.ourArea && !m)
                        break;
                    const bool better = m ? (!monotone || t < bestLength)
                                          : (!monotone && (minGap > bestMinGap + 1e-9 ||
                                                           (minGap > bestMinGap - 1e-9 && t < bestLength)));
                    if (better)
                        to = q, bestLength = t, bestMinGap = minGap, monotone = m, throughOurArea = pass.ourArea;
                    break;
                }
            }
            if (monotone)
                break;
        }
        if (!to) {
            out.ownDefenseAreaAllowed = goalie;
            to = g.legalise(p, out);
        }
        taken.push_back({id, *to});
        ways.push_back({id, p, *to});
        const Role role = o->role;
        *o = GoToPose::order(id, *to, me->orientation_rad, kRuleClearance_m);
        o->role = role;
        o->mayEnterDefenseAreas = throughOurArea;
    };
    for (RobotId id : m_field)
        escape(id, false);
    if (m_goalie)
        escape(*m_goalie, true);
    makeWay(v, c, ways);
}

void MatchPlaybook::makeWay(const MatchView &v, const PlayGeometry::Constraints &c, const std::vector<EscapeWay> &ways)
{
    const PlayGeometry g(v);
    for (RobotId id : m_field) {
        RobotOrder *o = orderOf(id);
        if (!o || std::any_of(ways.begin(), ways.end(), [&](const EscapeWay &w) { return w.robot == id; }))
            continue;
        Eigen::Vector2d target = o->target_m;
        for (const EscapeWay &w : ways) {
            const Eigen::Vector2d line = w.to_m - w.from_m;
            const double length = line.norm();
            if (length < 1e-6)
                continue;
            const Eigen::Vector2d d = line / length;
            // A spot on the way out, or within a spot's gap past its end:
            // moved on along the way to a spot's gap past the end (the
            // escaper then follows it out instead of braking behind it).
            const Eigen::Vector2d rel = target - w.from_m;
            const double along = rel.dot(d), lateral = std::abs(rel.x() * d.y() - rel.y() * d.x());
            if (along < 0.0 || along >= length + kSpotGap_m || lateral >= kSpotGap_m)
                continue;
            target += d * (length + kSpotGap_m - along);
        }
        if ((target - o->target_m).norm() < 1e-9)
            continue;
        const Role role = o->role;
        *o = GoToPose::order(id, g.legalise(target, c), o->heading_rad, kRuleClearance_m);
        o->role = role;
    }
}

void MatchPlaybook::leaveTheirDefenseArea(const MatchView &v, const PlayGeometry::Constraints &c)
{
    const PlayGeometry g(v);
    const double band = v.robot.radius_m + PlayGeometry::kTheirDefenseAreaDistance_m;
    for (RobotId id : m_field) {
        const auto *me = v.robotState(id);
        RobotOrder *o = orderOf(id);
        if (!me || !o || !v.inDefenseArea(me->position_m, false, band))
            continue;
        const Role role = o->role;
        *o = GoToPose::order(id, g.legalise(me->position_m, c), me->orientation_rad, kRuleClearance_m);
        o->role = role;
    }
}

void MatchPlaybook::goalieOrder(const MatchView &v, bool onLine, bool mayClear, const PlayGeometry::Constraints *c)
{
    if (!m_goalie)
        return;
    const auto *me = v.robotState(*m_goalie);
    RobotOrder *o = orderOf(*m_goalie);
    *o = skills(*m_goalie).goalie.step(v, *me, onLine, mayClear);
    o->role = Role::Goalie;
    if (c && c->ball) {
        // Keep the rule's distance from the ball in STOP and the opponents' set pieces.
        PlayGeometry::Constraints g = *c;
        g.ownDefenseAreaAllowed = true;
        g.insideField = true;
        const Eigen::Vector2d p = PlayGeometry(v).legalise(o->target_m, g);
        if ((p - o->target_m).norm() > 1e-6) {
            o->target_m = p;
            o->ballClearance_m = kRuleClearance_m;
        }
    }
}

void MatchPlaybook::formation(const MatchView &v, const PlayGeometry::Constraints &c, double clearance,
                              std::optional<RobotId> except, bool ownHalfSpots)
{
    std::vector<RobotId> robots;
    for (RobotId id : m_field)
        if (!except || id != *except)
            robots.push_back(id);
    const int n = static_cast<int>(robots.size());
    if (n == 0)
        return;
    const PlayGeometry g(v);
    const Eigen::Vector2d ball = ballOr(v, Eigen::Vector2d::Zero());
    // A "ready" robot between the ball and our goal (it stops a quick restart),
    // defenders on the defense area's edge, supporters spread out.
    const int nd = n >= 5 ? 3 : n >= 3 ? 2 : n >= 1 ? 1 : 0;
    std::vector<Eigen::Vector2d> targets;
    std::vector<RoleAssigner::Slot> slots;
    const Eigen::Vector2d toGoal = (v.ourGoal() - ball).norm() > 1e-6 ? Eigen::Vector2d((v.ourGoal() - ball).normalized())
                                                                       : Eigen::Vector2d(v.ourGoalSign(), 0.0);
    if (n > nd) {
        targets.push_back(ball + toGoal * (c.ballDistance_m + v.robot.radius_m + 0.2));
        slots.push_back({Role::Defender, 1.0, std::nullopt});
    }
    for (const auto &p : g.defenders(nd, ball)) {
        targets.push_back(p);
        slots.push_back({Role::Defender, 1.0, std::nullopt});
    }
    const int ns = n - static_cast<int>(targets.size());
    m_supportSpots = g.supporters(ns, ball, ownHalfSpots, RobotId{v.ourTeam, -1}, m_supportSpots);
    for (const auto &p : m_supportSpots) {
        targets.push_back(p);
        slots.push_back({Role::Supporter, 1.0, std::nullopt});
    }
    // Legal, and apart: two robots never get the same spot (the rules' edges pull them together).
    for (size_t k = 0; k < targets.size(); ++k) {
        targets[k] = g.legaliseApart(targets[k], c, targets.data(), k, kSpotGap_m);
        slots[k].place_m = targets[k];
    }
    Eigen::MatrixXd cost(n, static_cast<int>(slots.size()));
    for (int i = 0; i < n; ++i) {
        const auto *r = v.robotState(robots[static_cast<size_t>(i)]);
        for (int j = 0; j < static_cast<int>(slots.size()); ++j)
            cost(i, j) = ReachTime::estimate(r->position_m, targets[static_cast<size_t>(j)], v.limits);
    }
    const std::vector<int> slotOf = m_roles.assign(robots, slots, cost);
    for (int i = 0; i < n; ++i) {
        const RobotId id = robots[static_cast<size_t>(i)];
        const int j = slotOf[static_cast<size_t>(i)];
        RobotOrder *o = orderOf(id);
        if (j < 0)
            continue;
        const Eigen::Vector2d &t = targets[static_cast<size_t>(j)];
        *o = GoToPose::order(id, t, GoToPose::headingTowards(t, ball), std::max(clearance, GoToPose::kDefaultClearance_m));
        o->role = slots[static_cast<size_t>(j)].role;
    }
}

void MatchPlaybook::setPieceKicker(const MatchView &v, bool kick, bool penalty)
{
    const tracking::TrackedBall *b = v.ball();
    if (m_field.empty() || !b)
        return;
    if (!m_kicker || std::find(m_field.begin(), m_field.end(), *m_kicker) == m_field.end())
        m_kicker = nearestToBall(v, m_field);
    if (!m_kicker)
        return;
    const RobotId id = *m_kicker;
    const auto *me = v.robotState(id);
    RobotOrder *o = orderOf(id);
    Skills &s = skills(id);
    if (!kick) {
        // Behind the ball facing the goal we attack, not touching it.
        const Eigen::Vector2d dir(v.attackSign(), 0.0);
        const Eigen::Vector2d at = b->position_m - dir * (BallContact::contactDistance(v.robot) + GetBall::kApproachGap_m);
        *o = GoToPose::order(id, at, std::atan2(dir.y(), dir.x()));
    } else if (keptOffBall(id, v.time_s) || (m_lastKicker && *m_lastKicker == id && v.ballVelocity().norm() > 0.5)) {
        // Kicked: stand (no second touch) until the play moves on.
        *o = GoToPose::order(id, me->position_m, me->orientation_rad, GoToPose::kDefaultClearance_m);
    } else if (m_style == Style::Baseline || penalty) {
        if (m_style == Style::Baseline) {
            *o = s.kick.step(v, *me, v.theirGoal(), KickSkill::kMaxKick_mps, false, SkillKind::Shoot);
        } else {
            const GoalWindow w = GoalWindow::largest(v, b->position_m, true, id);
            *o = s.kick.step(v, *me, w.target_m, KickSkill::kMaxKick_mps, false, SkillKind::Shoot,
                             KickSkill::windowTolerance(w.width_m, (w.target_m - b->position_m).norm()));
        }
    } else {
        *o = attackerOrder(v, *me, m_field);
    }
    o->role = Role::Kicker;
}

void MatchPlaybook::placement(const MatchView &v)
{
    const tracking::TrackedBall *b = v.ball();
    const Eigen::Vector2d target = v.referee && v.referee->designatedPosition_m ? *v.referee->designatedPosition_m
                                                                                : ballOr(v, Eigen::Vector2d::Zero());
    std::vector<RobotId> candidates = m_field;
    if (m_goalie)
        candidates.push_back(*m_goalie); // the goalie places a ball out of our defense area
    if (!b || candidates.empty())
        return;
    if (!m_kicker || std::find(candidates.begin(), candidates.end(), *m_kicker) == candidates.end()) {
        // Field players first: the goalie only when the ball is in our defense area.
        m_kicker = nearestToBall(v, v.inDefenseArea(b->position_m, true) && m_goalie ? candidates : m_field);
        if (!m_kicker)
            m_kicker = nearestToBall(v, candidates);
    }
    const RobotId placer = *m_kicker;
    const auto *me = v.robotState(placer);
    Skills &s = skills(placer);
    const double off = (b->position_m - target).norm();
    const bool atKicker = BallContact::atKicker(v.robot, me->position_m, me->orientation_rad, b->position_m, 0.05);
    switch (m_place) {
    case PlacePhase::Fetch:
        if (off < kPlacementTolerance_m && !atKicker && v.ballVelocity().norm() < 0.1)
            m_place = PlacePhase::Leave;
        else if (s.get.phase() == GetBall::Phase::Holding && atKicker)
            m_place = PlacePhase::Carry, m_placeHeading = {std::cos(me->orientation_rad), std::sin(me->orientation_rad)};
        break;
    case PlacePhase::Carry:
        if (!atKicker && off > kPlacementTolerance_m)
            m_place = PlacePhase::Fetch, s.get.reset();
        else if (off < kPlacementTolerance_m && me->velocity_mps.norm() < 0.15)
            m_place = PlacePhase::Release, m_placeSince_s = v.time_s;
        break;
    case PlacePhase::Release:
        if (v.time_s - m_placeSince_s > kReleaseWait_s)
            m_place = PlacePhase::Leave;
        break;
    case PlacePhase::Leave:
    case PlacePhase::Done:
        if (off > 2.0 * kPlacementTolerance_m && v.ballVelocity().norm() < 0.2)
            m_place = PlacePhase::Fetch, s.get.reset(); // it rolled off: again
        else if ((me->position_m - b->position_m).norm() > kRuleClearance_m + 0.05)
            m_place = PlacePhase::Done;
        break;
    }
    RobotOrder *o = orderOf(placer);
    switch (m_place) {
    case PlacePhase::Fetch: {
        Eigen::Vector2d dir = target - b->position_m;
        if (dir.norm() < 0.05)
            dir = b->position_m - me->position_m;
        dir = GetBall::feasibleDirection(v, b->position_m, dir.normalized(), m_goalie && placer == *m_goalie, true, m_placeDir);
        m_placeDir = dir;
        *o = s.get.step(v, *me, b->position_m, dir);
        break;
    }
    case PlacePhase::Carry:
        *o = Dribble::order(v, *me, target);
        o->heading_rad = std::atan2(m_placeHeading.y(), m_placeHeading.x());
        o->target_m = BallContact::robotPositionFor(v.robot, target, m_placeHeading);
        break;
    case PlacePhase::Release:
        *o = GoToPose::order(placer, me->position_m, me->orientation_rad, 0.0);
        break;
    case PlacePhase::Leave:
    case PlacePhase::Done: {
        Eigen::Vector2d away = me->position_m - b->position_m;
        away = away.norm() > 1e-6 ? Eigen::Vector2d(away.normalized()) : -m_placeHeading;
        const Eigen::Vector2d to = PlayGeometry(v).legalise(b->position_m + away * (kRuleClearance_m + 0.15),
                                                            PlayGeometry::Constraints{});
        *o = GoToPose::order(placer, to, me->orientation_rad, GoToPose::kDefaultClearance_m);
        o->maxSpeed_mps = 1.0;
        break;
    }
    }
    o->skill = SkillKind::Place;
    o->role = Role::Placer;
    o->mayEnterDefenseAreas = true; // allowed during placement: a ball inside one is fetched out of it
    // The others: out of the way of the ball and its path.
    PlayGeometry::Constraints c;
    c.ball = b->position_m;
    c.path = {target};
    const std::optional<RobotId> except = placer;
    formation(v, c, kRuleClearance_m, except);
    if (!m_goalie || placer != *m_goalie)
        goalieOrder(v, false, false, &c);
}

RobotOrder MatchPlaybook::attackerOrder(const MatchView &v, const tracking::TrackedRobot &me, const std::vector<RobotId> &mates)
{
    Skills &s = skills(me.robot);
    const tracking::TrackedBall *b = v.ball();
    const Eigen::Vector2d ball = b->position_m;
    // Decide again only while not yet at the ball (so the aim does not jump while it turns).
    const bool firing = s.pass.firing() || s.shoot.firing();
    const bool atBall = BallContact::atKicker(v.robot, me.position_m, me.orientation_rad, ball, 0.05);
    const bool ownDecision = m_decidedBy && *m_decidedBy == me.robot;
    const bool handling = firing || (atBall && ownDecision && v.time_s - m_decidedAt_s < kDecisionKeep_s);
    const GoalWindow w = GoalWindow::largest(v, ball, true, me.robot);
    const double toGoal = (v.theirGoal() - ball).norm();
    const bool shotOpen = w.width_m > 0.2 && toGoal < 0.6 * v.field->length_m;
    if (!handling) {
        m_passTo.reset();
        m_decidedBy = me.robot;
        m_decidedAt_s = v.time_s;
        if (!shotOpen) {
            double best = -1e9;
            for (RobotId id : mates) {
                if (id == me.robot)
                    continue;
                const auto *r = v.robotState(id);
                if (!r)
                    continue;
                const double d = (r->position_m - ball).norm();
                if (d < 1.0 || d > 5.0)
                    continue;
                // Forward, open lane (or a chip over one robot), an open shot from there.
                double score = v.forward(r->position_m) - v.forward(ball);
                if (PassSkill::chipNeeded(v, ball, r->position_m, me.robot, id))
                    score -= 1.5;
                score += 2.0 * GoalWindow::largest(v, r->position_m, true, id).width_m;
                if (score > best) {
                    best = score;
                    m_passTo = id;
                }
            }
        }
    }
    if (m_passTo) {
        if (const auto *r = v.robotState(*m_passTo))
            return s.pass.step(v, me, *m_passTo, r->position_m);
    }
    return s.shoot.step(v, me);
}

void MatchPlaybook::running(const MatchView &v)
{
    const tracking::TrackedBall *b = v.ball();
    goalieOrder(v, false, true);
    const int n = static_cast<int>(m_field.size());
    if (n == 0)
        return;
    const PlayGeometry g(v);
    const Eigen::Vector2d ball = ballOr(v, Eigen::Vector2d::Zero());
    const BallPath path = v.ballPath();
    // Slots: the attacker (time to the ball on its path), defenders, supporters.
    const int nd = n >= 8 ? 3 : n >= 4 ? 2 : n >= 2 ? 1 : 0;
    const int ns = n - 1 - nd;
    std::vector<RoleAssigner::Slot> slots{{Role::Attacker, 2.0, std::nullopt}};
    std::vector<Eigen::Vector2d> targets{ball};
    for (const auto &p : g.defenders(nd, ball))
        slots.push_back({Role::Defender, 1.0, p}), targets.push_back(p);
    m_supportSpots = g.supporters(ns, ball, false, RobotId{v.ourTeam, -1}, m_supportSpots);
    for (const auto &p : m_supportSpots) {
        targets.push_back(g.legalise(p, {}));
        slots.push_back({Role::Supporter, 1.0, targets.back()});
    }
    Eigen::MatrixXd cost(n, static_cast<int>(slots.size()));
    for (int i = 0; i < n; ++i) {
        const RobotId id = m_field[static_cast<size_t>(i)];
        const auto *r = v.robotState(id);
        cost(i, 0) = b ? Intercept::time(v, *r, path) : 0.0;
        if (keptOffBall(id, v.time_s))
            cost(i, 0) += 10.0;
        for (int j = 1; j < static_cast<int>(slots.size()); ++j)
            cost(i, j) = ReachTime::estimate(r->position_m, targets[static_cast<size_t>(j)], v.limits);
    }
    const std::vector<int> slotOf = m_roles.assign(m_field, slots, cost);
    std::vector<RobotId> supporters;
    for (int i = 0; i < n; ++i)
        if (slotOf[static_cast<size_t>(i)] > 0 && slots[static_cast<size_t>(slotOf[static_cast<size_t>(i)])].role == Role::Supporter)
            supporters.push_back(m_field[static_cast<size_t>(i)]);
    for (int i = 0; i < n; ++i) {
        const RobotId id = m_field[static_cast<size_t>(i)];
        const int j = slotOf[static_cast<size_t>(i)];
        const auto *me = v.robotState(id);
        RobotOrder *o = orderOf(id);
        if (j < 0)
            continue;
        const Role role = slots[static_cast<size_t>(j)].role;
        if (role == Role::Attacker && b) {
            const bool ballInArea = v.inDefenseArea(ball, true, v.robot.radius_m) ||
                                    v.inDefenseArea(ball, false, GetBall::theirAreaUnreachable_m(v.robot));
            if (ballInArea) {
                // Not ours to reach (the goalie's, or in theirs): wait next to it, outside.
                PlayGeometry::Constraints c;
                c.ball = ball;
                c.ballDistance_m = 0.2;
                const Eigen::Vector2d at = g.legalise(ball, c);
                *o = GoToPose::order(id, at, GoToPose::headingTowards(at, ball));
            } else if (path.speed() > kFastBall_mps && !(m_lastKicker && *m_lastKicker == id)) {
                *o = skills(id).receive.step(v, *me, path);
            } else {
                *o = attackerOrder(v, *me, supporters);
            }
        } else if (role == Role::Supporter && b && path.speed() > kFastBall_mps &&
                   std::abs((me->position_m - ball).dot(Eigen::Vector2d(-path.direction().y(), path.direction().x()))) < kReceiveLane_m &&
                   (me->position_m - ball).dot(path.direction()) > 0.0) {
            *o = skills(id).receive.step(v, *me, path); // a pass (or a loose ball) rolling at it
        } else {
            const Eigen::Vector2d &t = targets[static_cast<size_t>(j)];
            *o = GoToPose::order(id, t, GoToPose::headingTowards(t, ball));
        }
        o->role = role;
    }
}

void MatchPlaybook::baselineRunning(const MatchView &v)
{
    const tracking::TrackedBall *b = v.ball();
    if (m_goalie) {
        // On the line, tracking the ball's y (it clears a ball resting in its area: else the game stalls).
        const auto *me = v.robotState(*m_goalie);
        RobotOrder *o = orderOf(*m_goalie);
        *o = skills(*m_goalie).goalie.step(v, *me, false, true);
        if (o->skill == SkillKind::Goalie && b) {
            const double postY = 0.5 * v.field->goalWidth_m - 0.5 * v.robot.radius_m;
            o->target_m.y() = std::clamp(b->position_m.y(), -postY, postY);
        }
        o->role = Role::Goalie;
    }
    if (!b)
        return;
    const PlayGeometry g(v);
    const bool ballInArea = v.inDefenseArea(b->position_m, true, v.robot.radius_m) ||
                            v.inDefenseArea(b->position_m, false, v.robot.radius_m);
    for (RobotId id : m_field) {
        const auto *me = v.robotState(id);
        RobotOrder *o = orderOf(id);
        if (ballInArea || keptOffBall(id, v.time_s)) {
            PlayGeometry::Constraints c;
            c.ball = b->position_m;
            c.ballDistance_m = 0.2;
            const Eigen::Vector2d at = g.legalise(b->position_m, c);
            *o = GoToPose::order(id, at, GoToPose::headingTowards(at, b->position_m));
        } else {
            *o = skills(id).kick.step(v, *me, v.theirGoal(), KickSkill::kMaxKick_mps, false, SkillKind::Shoot);
        }
        o->role = Role::Attacker;
    }
}

} // namespace ssl::ai
