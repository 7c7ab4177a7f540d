#include "sim/SimReferee.h"

#include "core/Angle.h"
#include "core/RobotSpec.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ssl::sim {

namespace {
constexpr double kBallRadius_m = 0.0215;

double sgn(double v)
{
    return v < 0.0 ? -1.0 : 1.0;
}

std::pair<int, int> key(RobotId r)
{
    return {static_cast<int>(r.team), r.id};
}

double robotRadius(const WorldTruth &truth, RobotId id)
{
    for (const RobotTruth &r : truth.robots)
        if (r.robot == id)
            return r.radius_m;
    return RobotSpec::kSslRadius_m;
}
} // namespace

SimRefereeConfig SimRefereeConfig::forDivision(bool divisionA)
{
    SimRefereeConfig c;
    c.field = divisionA ? FieldGeometry::divisionA() : FieldGeometry::divisionB();
    c.maxRobotsPerTeam = divisionA ? 11 : 6;
    c.freeKickTimeout_s = divisionA ? 5.0 : 10.0; // SSL rules: division A 5 s, B 10 s
    return c;
}

SimReferee::SimReferee(const SimRefereeConfig &config)
    : m_config(config)
{
    m_state.stage = Stage::NormalFirstHalfPre;
    m_state.stageTimeLeft_s = config.halfDuration_s;
    m_state.command = Command::Halt;
    m_state.blueTeamOnPositiveHalf = config.blueOnPositiveHalf;
    m_state.sourceIdentifier = QStringLiteral("ssl-station simulator referee");
    for (Team t : {Team::Blue, Team::Yellow}) {
        net::RefereeTeamInfo &i = info(t);
        i.name = teamName(t);
        i.goalkeeper = t == Team::Blue ? config.blueGoalkeeper : config.yellowGoalkeeper;
        i.maxAllowedBots = config.maxRobotsPerTeam;
        i.fouls = 0;
        i.timeouts = 4;              // SSL rules: four timeouts …
        i.timeoutTimeLeft_s = 300.0; // … of five minutes in all
    }
}

double SimReferee::goalSign(Team team) const
{
    const bool bluePositive = m_state.blueTeamOnPositiveHalf.value_or(false);
    return (team == Team::Blue) == bluePositive ? 1.0 : -1.0;
}

int SimReferee::goalkeeper(Team team) const
{
    return team == Team::Blue ? m_state.blue.goalkeeper : m_state.yellow.goalkeeper;
}

bool SimReferee::insideDefenseArea(const Eigen::Vector2d &p, double sign, double margin_m) const
{
    const FieldGeometry &f = m_config.field;
    return sign * p.x() >= f.halfLength() - f.defenseAreaDepth_m - margin_m &&
           std::abs(p.y()) <= 0.5 * f.defenseAreaWidth_m + margin_m;
}

double SimReferee::defenseAreaDistance(const Eigen::Vector2d &p, double sign) const
{
    const FieldGeometry &f = m_config.field;
    const double x = sign * p.x(), near = f.halfLength() - f.defenseAreaDepth_m;
    const double dx = x < near ? near - x : x > f.halfLength() ? x - f.halfLength() : 0.0;
    const double dy = std::max(0.0, std::abs(p.y()) - 0.5 * f.defenseAreaWidth_m);
    return std::hypot(dx, dy);
}

bool SimReferee::inOwnDefenseArea(const RobotTruth &robot) const
{
    return insideDefenseArea(robot.position_m, goalSign(robot.robot.team), robot.radius_m);
}

Eigen::Vector2d SimReferee::legalFreeKickPosition(Eigen::Vector2d p) const
{
    const FieldGeometry &f = m_config.field;
    const double m = SimRefereeConfig::kFieldLineMargin_m;
    p.x() = std::clamp(p.x(), -(f.halfLength() - m), f.halfLength() - m);
    p.y() = std::clamp(p.y(), -(f.halfWidth() - m), f.halfWidth() - m);
    // Out of both defense areas' 1 m band: straight towards the field along the shorter way.
    for (double sign : {-1.0, 1.0}) {
        if (!insideDefenseArea(p, sign, SimRefereeConfig::kDefenseAreaMargin_m))
            continue;
        const double xEdge = f.halfLength() - f.defenseAreaDepth_m - SimRefereeConfig::kDefenseAreaMargin_m;
        const double yEdge = 0.5 * f.defenseAreaWidth_m + SimRefereeConfig::kDefenseAreaMargin_m;
        const double dx = sign * p.x() - xEdge;   // how far in along x
        const double dy = yEdge - std::abs(p.y()); // how far in along y
        if (dy < dx && yEdge <= f.halfWidth() - m)
            p.y() = sgn(p.y()) * yEdge;
        else
            p.x() = sign * xEdge;
    }
    return p;
}

int SimReferee::foulCount(Team team, FoulKind kind) const
{
    return static_cast<int>(std::count_if(m_fouls.begin(), m_fouls.end(),
                                          [&](const RefereeFoul &f) { return f.team == team && f.kind == kind; }));
}

bool SimReferee::takeHalfTimeSwap()
{
    return std::exchange(m_halfTimeSwap, false);
}

std::optional<Eigen::Vector2d> SimReferee::takeBallRelocation()
{
    std::optional<Eigen::Vector2d> r;
    r.swap(m_relocation);
    return r;
}

SimReferee::Command SimReferee::placementCommand(Team t)
{
    return t == Team::Blue ? Command::BallPlacementBlue : Command::BallPlacementYellow;
}

SimReferee::Command SimReferee::restartCommand(const Restart &r) const
{
    const bool blue = r.team == Team::Blue;
    switch (r.kind) {
    case RestartKind::Kickoff: return blue ? Command::PrepareKickoffBlue : Command::PrepareKickoffYellow;
    case RestartKind::Penalty: return blue ? Command::PreparePenaltyBlue : Command::PreparePenaltyYellow;
    case RestartKind::FreeKick: return blue ? Command::DirectFreeBlue : Command::DirectFreeYellow;
    case RestartKind::ForceStart: break;
    }
    return Command::ForceStart;
}

void SimReferee::issue(Command c, double now_s)
{
    m_state.command = c;
    ++m_state.commandCounter;
    m_state.commandTime_s = now_s;
    m_phaseStart_s = now_s;
    if (c == Command::Stop)
        m_stopGraceUntil_s = now_s + m_config.stopGrace_s;
    if (c != Command::Stop) {
        m_stopSpeeding.clear();
        m_stopTooClose.clear();
    }
    m_freeKickTooClose.clear();
    m_nearDefenseArea.clear();
}

void SimReferee::start(double now_s)
{
    m_started = true;
    m_now_s = now_s;
    m_progressSince_s = now_s;
    stopFor({RestartKind::Kickoff, m_config.firstKickoff, Eigen::Vector2d::Zero()}, now_s);
}

void SimReferee::stopFor(const Restart &next, double now_s)
{
    m_pending = next;
    m_phase = Phase::Stopped;
    m_kickSpot.reset();
    issue(Command::Stop, now_s);
    m_state.nextCommand = restartCommand(next);
    m_state.designatedPosition_m = next.position_m;
    m_state.currentActionTimeLeft_s.reset();
}

void SimReferee::callRestart(double now_s)
{
    if (!m_pending)
        return;
    const Restart r = *m_pending;
    if (r.kind == RestartKind::ForceStart) {
        issue(Command::ForceStart, now_s);
        m_phase = Phase::Running;
        m_progressSince_s = now_s;
        if (m_lastBall)
            m_progressAnchor = *m_lastBall;
        m_state.nextCommand.reset();
        m_pending.reset();
        return;
    }
    issue(restartCommand(r), now_s);
    if (r.kind == RestartKind::FreeKick) {
        m_phase = Phase::AwaitingKick;
        m_kickSpot = m_lastBall;
        m_setPieces.push_back({r.kind, r.team, now_s, std::nullopt, false, false});
        m_state.nextCommand.reset();
    } else {
        m_phase = Phase::Preparing;
        m_state.nextCommand = Command::NormalStart;
    }
}

void SimReferee::ballInPlayNow(double now_s)
{
    m_phase = Phase::Running;
    m_progressSince_s = now_s;
    if (m_lastBall)
        m_progressAnchor = *m_lastBall;
    if (!m_setPieces.empty() && !m_setPieces.back().taken_s && !m_setPieces.back().timedOut)
        m_setPieces.back().taken_s = now_s;
    m_pending.reset();
    m_state.currentActionTimeLeft_s.reset();
}

void SimReferee::foul(FoulKind kind, Team team, double now_s, std::optional<RobotId> robot, const Eigen::Vector2d &where)
{
    m_fouls.push_back({kind, team, now_s, robot, where});
    net::RefereeTeamInfo &i = info(team);
    i.fouls = i.fouls.value_or(0) + 1;
}

void SimReferee::scored(Team scorer, double now_s)
{
    ++info(scorer).score;
    if (!m_setPieces.empty() && m_setPieces.back().team == scorer &&
        (m_phase == Phase::Running || m_phase == Phase::AwaitingKick) && m_setPieces.back().taken_s)
        m_setPieces.back().goal = true;
    stopFor({RestartKind::Kickoff, other(scorer), Eigen::Vector2d::Zero()}, now_s);
}

void SimReferee::goal(Team scorer, double now_s)
{
    if (m_automatic)
        scored(scorer, now_s);
    else
        ++info(scorer).score;
}

bool SimReferee::ballAt(const WorldTruth &truth, const Eigen::Vector2d &p) const
{
    return truth.ball && (truth.ball->position_m.head<2>() - p).norm() <= m_config.placementTolerance_m &&
           truth.ball->velocity_mps.head<2>().norm() <= m_config.placementBallSpeed_mps;
}

bool SimReferee::outOfReach(const WorldTruth &truth) const
{
    if (!truth.ball)
        return false;
    const FieldGeometry &f = m_config.field;
    const Eigen::Vector2d b = truth.ball->position_m.head<2>();
    // The smallest robot on the field (the standard one if none is).
    RobotSpec robot;
    for (const RobotTruth &r : truth.robots)
        robot.radius_m = std::min(robot.radius_m, r.radius_m);
    const double contact = robot.frontDistance_m + truth.ball->radius_m;
    const double clear = robot.radius_m + SimRefereeConfig::kReachClearance_m;
    for (int k = 0; k < SimRefereeConfig::kReachDirections; ++k) {
        const double a = 2.0 * kPi * k / SimRefereeConfig::kReachDirections;
        const Eigen::Vector2d at = b - contact * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (f.insideWalls(at, clear) && f.goalWallDistance(at) >= clear)
            return false;
    }
    return true;
}

bool SimReferee::placementNeeded(const WorldTruth &truth, const Eigen::Vector2d &p) const
{
    if (!truth.ball)
        return true;
    if (ballAt(truth, p))
        return false;
    // SSL rules (ball placement): none is needed for a ball at rest inside
    // the field, closer than 1 m to the position and 0.7 m from both defense
    // areas (here the areas grown by 0.7 m as boxes: a little stricter at
    // their corners) — the game goes on from where it lies.
    const Eigen::Vector2d b = truth.ball->position_m.head<2>();
    const FieldGeometry &f = m_config.field;
    const bool inside = std::abs(b.x()) <= f.halfLength() && std::abs(b.y()) <= f.halfWidth();
    const bool clearOfAreas = !insideDefenseArea(b, 1.0, SimRefereeConfig::kNoPlacementAreaClearance_m) &&
                              !insideDefenseArea(b, -1.0, SimRefereeConfig::kNoPlacementAreaClearance_m);
    return !(inside && clearOfAreas && (b - p).norm() < SimRefereeConfig::kNoPlacementDistance_m &&
             truth.ball->velocity_mps.head<2>().norm() <= m_config.placementBallSpeed_mps);
}

QString SimReferee::command(Command c, std::optional<Eigen::Vector2d> designated, double now_s)
{
    const auto teamOf = [](Command blue, Command cmd) { return cmd == blue ? Team::Blue : Team::Yellow; };
    m_started = true;
    switch (c) {
    case Command::Halt:
        issue(c, now_s);
        m_phase = Phase::Halted;
        break;
    case Command::Stop:
        m_pending.reset();
        issue(c, now_s);
        m_phase = Phase::Stopped;
        m_state.nextCommand.reset();
        break;
    case Command::ForceStart:
        m_pending = Restart{RestartKind::ForceStart, Team::Blue, std::nullopt};
        callRestart(now_s);
        break;
    case Command::NormalStart: {
        const bool prepared = m_state.command == Command::PrepareKickoffBlue ||
                              m_state.command == Command::PrepareKickoffYellow ||
                              m_state.command == Command::PreparePenaltyBlue ||
                              m_state.command == Command::PreparePenaltyYellow;
        issue(c, now_s);
        m_state.nextCommand.reset();
        if (m_state.stage == Stage::NormalFirstHalfPre)
            m_state.stage = Stage::NormalFirstHalf;
        else if (m_state.stage == Stage::NormalSecondHalfPre)
            m_state.stage = Stage::NormalSecondHalf;
        if (prepared && m_pending) {
            m_phase = Phase::AwaitingKick;
            m_kickSpot = m_lastBall;
            m_setPieces.push_back({m_pending->kind, m_pending->team, now_s, std::nullopt, false, false});
        } else {
            ballInPlayNow(now_s);
        }
        break;
    }
    case Command::PrepareKickoffBlue:
    case Command::PrepareKickoffYellow:
    case Command::PreparePenaltyBlue:
    case Command::PreparePenaltyYellow: {
        const bool kickoff = c == Command::PrepareKickoffBlue || c == Command::PrepareKickoffYellow;
        const Team t = kickoff ? teamOf(Command::PrepareKickoffBlue, c) : teamOf(Command::PreparePenaltyBlue, c);
        m_pending = Restart{kickoff ? RestartKind::Kickoff : RestartKind::Penalty, t, std::nullopt};
        callRestart(now_s);
        break;
    }
    case Command::DirectFreeBlue:
    case Command::DirectFreeYellow:
    case Command::IndirectFreeBlue:
    case Command::IndirectFreeYellow: {
        const Team t = c == Command::DirectFreeBlue || c == Command::IndirectFreeBlue ? Team::Blue : Team::Yellow;
        m_pending = Restart{RestartKind::FreeKick, t, designated};
        callRestart(now_s);
        break;
    }
    case Command::BallPlacementBlue:
    case Command::BallPlacementYellow: {
        if (!designated)
            return QStringLiteral("ball placement needs a designated position");
        const Team t = teamOf(Command::BallPlacementBlue, c);
        m_pending = Restart{RestartKind::FreeKick, t, *designated};
        issue(c, now_s);
        m_phase = Phase::Placing;
        m_state.designatedPosition_m = *designated;
        m_state.nextCommand = restartCommand(*m_pending);
        m_placements.push_back({t, *designated, now_s, std::nullopt, false});
        break;
    }
    case Command::TimeoutBlue:
    case Command::TimeoutYellow:
        issue(c, now_s);
        m_phase = Phase::Timeout;
        break;
    case Command::GoalBlue:
    case Command::GoalYellow:
        goal(teamOf(Command::GoalBlue, c), now_s);
        break;
    }
    return {};
}

void SimReferee::setStage(Stage stage, double now_s)
{
    const bool wasFirst = m_state.stage <= Stage::NormalHalfTime;
    m_state.stage = stage;
    m_started = true;
    switch (stage) {
    case Stage::NormalFirstHalfPre:
    case Stage::NormalFirstHalf:
        m_state.stageTimeLeft_s = m_config.halfDuration_s;
        if (stage == Stage::NormalFirstHalfPre && m_automatic)
            stopFor({RestartKind::Kickoff, m_config.firstKickoff, Eigen::Vector2d::Zero()}, now_s);
        break;
    case Stage::NormalHalfTime:
        m_state.stageTimeLeft_s = m_config.halfTimeBreak_s;
        issue(Command::Halt, now_s);
        m_phase = Phase::HalfTime;
        m_halfTimeSwap = m_automatic;
        break;
    case Stage::NormalSecondHalfPre:
    case Stage::NormalSecondHalf:
        m_state.stageTimeLeft_s = m_config.halfDuration_s;
        if (wasFirst) // the teams change sides at half time
            m_state.blueTeamOnPositiveHalf = !m_state.blueTeamOnPositiveHalf.value_or(false);
        if (stage == Stage::NormalSecondHalfPre && m_automatic)
            stopFor({RestartKind::Kickoff, other(m_config.firstKickoff), Eigen::Vector2d::Zero()}, now_s);
        break;
    case Stage::PostGame:
        m_state.stageTimeLeft_s = 0.0;
        issue(Command::Halt, now_s);
        m_phase = Phase::PostGame;
        break;
    default:
        m_state.stageTimeLeft_s.reset();
        break;
    }
}

void SimReferee::endHalf(double now_s)
{
    m_pending.reset();
    m_state.nextCommand.reset();
    m_state.currentActionTimeLeft_s.reset();
    setStage(m_state.stage == Stage::NormalFirstHalf ? Stage::NormalHalfTime : Stage::PostGame, now_s);
}

void SimReferee::advanceClock(double now_s)
{
    const double dt = std::max(0.0, now_s - m_now_s);
    if (!m_state.stageTimeLeft_s)
        return;
    const bool half = m_state.stage == Stage::NormalFirstHalf || m_state.stage == Stage::NormalSecondHalf;
    if (half && m_state.command != Command::Halt) {
        *m_state.stageTimeLeft_s -= dt;
        if (*m_state.stageTimeLeft_s <= 0.0 && m_automatic)
            endHalf(now_s);
    } else if (m_state.stage == Stage::NormalHalfTime) {
        *m_state.stageTimeLeft_s -= dt;
        if (*m_state.stageTimeLeft_s <= 0.0 && m_automatic)
            setStage(Stage::NormalSecondHalfPre, now_s);
    }
}

void SimReferee::takeEvent(const SimEvent &e, const WorldTruth &truth)
{
    if (e.kind == SimEvent::Kind::RobotContact) {
        if (e.robot.team == e.other.team)
            return;
        const Eigen::Vector2d d = e.otherPosition_m - e.robotPosition_m;
        if (d.norm() < 1e-9)
            return;
        const Eigen::Vector2d n = d.normalized();
        // SSL rules (crashing): the difference of the velocities, projected on the line between the robots.
        const double crash = std::abs((e.velocity_mps - e.otherVelocity_mps).dot(n));
        if (crash <= SimRefereeConfig::kCrashSpeed_mps)
            return;
        const double sa = e.velocity_mps.norm(), sb = e.otherVelocity_mps.norm();
        if (std::abs(sa - sb) < SimRefereeConfig::kCrashBothWithin_mps) {
            foul(FoulKind::Collision, e.robot.team, e.time_s, e.robot, e.position_m);
            foul(FoulKind::Collision, e.other.team, e.time_s, e.other, e.position_m);
        } else {
            const RobotId faster = sa > sb ? e.robot : e.other;
            foul(FoulKind::Collision, faster.team, e.time_s, faster, e.position_m);
        }
        return;
    }
    if (m_phase != Phase::Running && m_phase != Phase::AwaitingKick)
        return;
    m_lastTouch = e.robot;
    if (e.kind == SimEvent::Kind::Kick && e.ballVelocity_mps.norm() > SimRefereeConfig::kMaxBallSpeed_mps)
        foul(FoulKind::BallSpeed, e.robot.team, e.time_s, e.robot, e.position_m);
    const Team team = e.robot.team;
    const double radius = robotRadius(truth, e.robot);
    if (e.robot.id != goalkeeper(team) && insideDefenseArea(e.robotPosition_m, goalSign(team), radius)) {
        foul(FoulKind::DefenderInDefenseArea, team, e.time_s, e.robot, e.robotPosition_m);
        stopFor({RestartKind::FreeKick, other(team), legalFreeKickPosition(e.position_m)}, m_now_s);
    } else if (insideDefenseArea(e.position_m, goalSign(other(team)), 0.0)) {
        foul(FoulKind::AttackerInDefenseArea, team, e.time_s, e.robot, e.position_m);
        stopFor({RestartKind::FreeKick, other(team), legalFreeKickPosition(e.position_m)}, m_now_s);
    }
}

void SimReferee::checkBall(const WorldTruth &truth)
{
    if (!truth.ball)
        return;
    const FieldGeometry &f = m_config.field;
    const Eigen::Vector3d &b = truth.ball->position_m;
    const double r = truth.ball->radius_m > 0.0 ? truth.ball->radius_m : kBallRadius_m;
    const double m = SimRefereeConfig::kFieldLineMargin_m;
    if (std::abs(b.x()) > f.halfLength() + r) {
        const double sign = sgn(b.x());
        const Team defending = goalSign(Team::Blue) == sign ? Team::Blue : Team::Yellow;
        if (std::abs(b.y()) < 0.5 * f.goalWidth_m && b.z() < f.goalHeight_m) {
            scored(other(defending), m_now_s);
            return;
        }
        // Goal kick (the attackers touched it last) or corner kick (the defenders did):
        // from the corner it left by.
        const Team last = m_lastTouch ? m_lastTouch->team : other(defending);
        const Team kicker = last == defending ? other(defending) : defending;
        const Eigen::Vector2d corner(sign * (f.halfLength() - m), sgn(b.y()) * (f.halfWidth() - m));
        stopFor({RestartKind::FreeKick, kicker, legalFreeKickPosition(corner)}, m_now_s);
        return;
    }
    if (std::abs(b.y()) > f.halfWidth() + r) {
        // Nobody touched it yet: the team whose half it left on.
        const Team half = goalSign(Team::Blue) == sgn(b.x()) ? Team::Blue : Team::Yellow;
        const Team kicker = m_lastTouch ? other(m_lastTouch->team) : half;
        stopFor({RestartKind::FreeKick, kicker, legalFreeKickPosition({b.x(), sgn(b.y()) * (f.halfWidth() - m)})},
                m_now_s);
    }
}

void SimReferee::checkStop(const WorldTruth &truth)
{
    if (m_now_s < m_stopGraceUntil_s)
        return;
    for (const RobotTruth &r : truth.robots) {
        const auto k = key(r.robot);
        if (r.velocity_mps.norm() > SimRefereeConfig::kStopSpeed_mps) {
            if (m_stopSpeeding.insert(k).second)
                foul(FoulKind::StopSpeed, r.robot.team, m_now_s, r.robot, r.position_m);
        } else {
            m_stopSpeeding.erase(k);
        }
        if (!truth.ball)
            continue;
        const double gap = (r.position_m - truth.ball->position_m.head<2>()).norm() - r.radius_m;
        if (gap < SimRefereeConfig::kBallDistance_m) {
            if (m_stopTooClose.insert(k).second)
                foul(FoulKind::StopDistance, r.robot.team, m_now_s, r.robot, r.position_m);
        } else {
            m_stopTooClose.erase(k);
        }
    }
}

void SimReferee::checkFreeKickDistance(const WorldTruth &truth)
{
    if (!truth.ball || !m_kickSpot || m_setPieces.empty() || m_now_s < m_phaseStart_s + m_config.stopGrace_s)
        return;
    const Team kicker = m_setPieces.back().team;
    for (const RobotTruth &r : truth.robots) {
        if (r.robot.team == kicker)
            continue;
        const auto k = key(r.robot);
        const double gap = (r.position_m - truth.ball->position_m.head<2>()).norm() - r.radius_m;
        if (gap < SimRefereeConfig::kBallDistance_m) {
            if (m_freeKickTooClose.insert(k).second)
                foul(FoulKind::FreeKickDistance, r.robot.team, m_now_s, r.robot, r.position_m);
        } else {
            m_freeKickTooClose.erase(k);
        }
    }
}

void SimReferee::checkDefenseAreaDistance(const WorldTruth &truth)
{
    for (const RobotTruth &r : truth.robots) {
        const auto k = key(r.robot);
        if (defenseAreaDistance(r.position_m, -goalSign(r.robot.team)) - r.radius_m < SimRefereeConfig::kDefenseAreaDistance_m) {
            if (m_nearDefenseArea.insert(k).second)
                foul(FoulKind::AttackerNearDefenseArea, r.robot.team, m_now_s, r.robot, r.position_m);
        } else {
            m_nearDefenseArea.erase(k);
        }
    }
}

void SimReferee::checkRobotCount(const WorldTruth &truth)
{
    for (Team t : {Team::Blue, Team::Yellow}) {
        const int n = static_cast<int>(std::count_if(truth.robots.begin(), truth.robots.end(), [&](const RobotTruth &r) {
            return r.robot.team == t && m_config.field.insideWalls(r.position_m);
        }));
        const int limit = info(t).maxAllowedBots.value_or(m_config.maxRobotsPerTeam);
        if (n > limit) {
            if (m_tooMany.insert(static_cast<int>(t)).second)
                foul(FoulKind::TooManyRobots, t, m_now_s, std::nullopt, Eigen::Vector2d::Zero());
        } else {
            m_tooMany.erase(static_cast<int>(t));
        }
    }
}

void SimReferee::checkPlacement(const WorldTruth &truth)
{
    if (!m_pending || !m_pending->position_m || m_placements.empty())
        return;
    Placement &p = m_placements.back();
    checkPlacementInterference(truth, p);
    bool clear = true;
    if (truth.ball)
        for (const RobotTruth &r : truth.robots)
            clear = clear && (r.position_m - truth.ball->position_m.head<2>()).norm() - r.radius_m - kBallRadius_m >=
                                 SimRefereeConfig::kPlacementRobotClearance_m;
    if (ballAt(truth, *m_pending->position_m) && clear) {
        p.succeeded_s = m_now_s;
        callRestart(m_now_s);
        return;
    }
    if (m_now_s - p.issued_s >= m_config.placementTimeout_s + p.extra_s) {
        p.failed = true;
        foul(FoulKind::BallPlacementFailure, p.team, m_now_s, std::nullopt, p.target_m);
        m_relocation = p.target_m;
        const Restart next = *m_pending;
        stopFor(next, m_now_s);
    }
}

void SimReferee::checkPlacementInterference(const WorldTruth &truth, Placement &p)
{
    if (!truth.ball)
        return;
    if (m_interferenceOf_s != p.issued_s) { // a new placement: nobody has been in its way yet
        m_interferenceOf_s = p.issued_s;
        m_inPlacementWay.clear();
        m_placementInterfered.clear();
    }
    const Eigen::Vector2d a = truth.ball->position_m.head<2>(), b = p.target_m;
    const Eigen::Vector2d ab = b - a;
    for (const RobotTruth &r : truth.robots) {
        if (r.robot.team == p.team)
            continue;
        const double along = ab.squaredNorm() > 1e-12 ? std::clamp((r.position_m - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const double gap = (r.position_m - (a + along * ab)).norm() - r.radius_m;
        const auto k = key(r.robot);
        if (gap >= SimRefereeConfig::kPlacementKeepOut_m) {
            m_inPlacementWay.erase(k);
            m_placementInterfered.erase(k);
            continue;
        }
        const double since = m_inPlacementWay.emplace(k, m_now_s).first->second;
        if (m_now_s - since > SimRefereeConfig::kPlacementInterferenceGrace_s && m_placementInterfered.insert(k).second) {
            // SSL rules: the placing team gets 10 s more each time; only the first counts as a foul.
            p.extra_s += SimRefereeConfig::kPlacementInterferenceExtra_s;
            if (p.interferences++ == 0)
                foul(FoulKind::PlacementInterference, r.robot.team, m_now_s, r.robot, r.position_m);
        }
    }
}

void SimReferee::update(const WorldTruth &truth, const std::vector<SimEvent> &events)
{
    const double now = truth.time_s;
    if (truth.ball)
        m_lastBall = truth.ball->position_m.head<2>();
    if (!m_started) {
        m_now_s = now;
        return;
    }
    advanceClock(now);
    m_now_s = now;
    m_state.packetTime_s = now;
    const bool active = m_phase != Phase::Halted && m_phase != Phase::PostGame && m_phase != Phase::HalfTime &&
                        m_phase != Phase::PreGame && m_phase != Phase::Timeout;
    if (!m_automatic || !active)
        return;
    for (const SimEvent &e : events)
        takeEvent(e, truth);
    checkRobotCount(truth);
    const double elapsed = now - m_phaseStart_s;
    switch (m_phase) {
    case Phase::Stopped:
        checkStop(truth);
        if (now >= m_stopGraceUntil_s)
            checkDefenseAreaDistance(truth);
        if (m_pending && elapsed >= m_config.stopHold_s) {
            const auto &pos = m_pending->position_m;
            if (pos && placementNeeded(truth, *pos)) {
                if (m_config.teamsPlaceBall && !outOfReach(truth) && m_pending->kind != RestartKind::ForceStart) {
                    issue(placementCommand(m_pending->team), now);
                    m_phase = Phase::Placing;
                    m_state.designatedPosition_m = *pos;
                    m_placements.push_back({m_pending->team, *pos, now, std::nullopt, false});
                } else if (!m_relocation) {
                    m_relocation = *pos; // the referee places it; checked again after the hold
                    m_phaseStart_s = now;
                    m_stopGraceUntil_s = now + m_config.stopGrace_s;
                }
            } else {
                callRestart(now);
            }
        }
        break;
    case Phase::Placing:
        checkPlacement(truth);
        break;
    case Phase::Preparing:
        if (elapsed >= m_config.prepareTime_s)
            command(Command::NormalStart, std::nullopt, now);
        break;
    case Phase::AwaitingKick: {
        const bool kickoff = !m_setPieces.empty() && m_setPieces.back().kind != RestartKind::FreeKick;
        if (truth.ball && m_kickSpot &&
            (truth.ball->position_m.head<2>() - *m_kickSpot).norm() > SimRefereeConfig::kInPlayDistance_m) {
            ballInPlayNow(now);
            checkBall(truth);
            break;
        }
        if (!m_kickSpot && truth.ball)
            m_kickSpot = truth.ball->position_m.head<2>();
        checkFreeKickDistance(truth);
        if (!kickoff && elapsed >= m_config.stopGrace_s)
            checkDefenseAreaDistance(truth);
        if (elapsed >= (kickoff ? m_config.kickoffTimeout_s : m_config.freeKickTimeout_s)) {
            if (!m_setPieces.empty())
                m_setPieces.back().timedOut = true;
            m_pending = Restart{RestartKind::ForceStart, Team::Blue, std::nullopt};
            callRestart(now);
        }
        break;
    }
    case Phase::Running:
        checkBall(truth);
        if (m_phase != Phase::Running || !truth.ball)
            break;
        if ((truth.ball->position_m.head<2>() - m_progressAnchor).norm() > SimRefereeConfig::kInPlayDistance_m) {
            m_progressAnchor = truth.ball->position_m.head<2>();
            m_progressSince_s = now;
        } else if (now - m_progressSince_s >= m_config.noProgress_s) {
            // NO_PROGRESS_IN_GAME. A ball stuck at a defense area (9 mm in
            // front of theirs, where neither team may take it: b4 forced
            // start after forced start for 90 s) is first put where a free
            // kick could be taken — by the referee, as no team was awarded
            // anything.
            const Eigen::Vector2d b = truth.ball->position_m.head<2>();
            const Eigen::Vector2d legal = legalFreeKickPosition(b);
            stopFor({RestartKind::ForceStart, Team::Blue,
                     (legal - b).norm() > SimRefereeConfig::kInPlayDistance_m ? std::optional<Eigen::Vector2d>(legal) : std::nullopt},
                    now);
        }
        break;
    default:
        break;
    }
    // The time left of what is being waited for.
    if (m_phase == Phase::Placing && !m_placements.empty())
        m_state.currentActionTimeLeft_s =
            m_config.placementTimeout_s + m_placements.back().extra_s - (now - m_placements.back().issued_s);
    else if (m_phase == Phase::AwaitingKick && !m_setPieces.empty())
        m_state.currentActionTimeLeft_s =
            (m_setPieces.back().kind == RestartKind::FreeKick ? m_config.freeKickTimeout_s : m_config.kickoffTimeout_s) -
            (now - m_phaseStart_s);
    else
        m_state.currentActionTimeLeft_s.reset();
}

} // namespace ssl::sim
