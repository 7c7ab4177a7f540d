#include "loop/MatchStats.h"

#include <algorithm>
#include <cmath>

namespace ssl::loop {

namespace {
using Command = net::RefereeState::Command;

bool live(Command c)
{
    // The ball may be played: not halted, stopped, placed, prepared or in a timeout.
    return c == Command::NormalStart || c == Command::ForceStart || c == Command::DirectFreeBlue ||
           c == Command::DirectFreeYellow || c == Command::IndirectFreeBlue || c == Command::IndirectFreeYellow;
}

bool stoppedOrHalted(Command c)
{
    return c == Command::Halt || c == Command::Stop;
}

std::map<QString, SetPieceCount> emptySetPieces()
{
    return {{QStringLiteral("kickoff"), {}}, {QStringLiteral("free_kick"), {}}, {QStringLiteral("penalty"), {}}};
}
} // namespace

void MatchStats::closePass(std::optional<RobotId> nextToucher)
{
    if (!m_openPass)
        return;
    const size_t t = index(m_openPass->team);
    ++m_passesAttempted[t];
    if (nextToucher && nextToucher->team == m_openPass->team && *nextToucher != *m_openPass)
        ++m_passesCompleted[t];
    m_openPass.reset();
}

void MatchStats::update(const sim::WorldTruth &truth, const std::vector<sim::SimEvent> &events,
                        const sim::SimReferee &referee)
{
    const double now = truth.time_s;
    const double dt = m_lastTime ? std::max(0.0, now - *m_lastTime) : 0.0;
    m_lastTime = now;
    m_time_s = now;
    const Command command = referee.state().command;
    const FieldGeometry &field = referee.config().field;

    for (const sim::SimEvent &e : events) {
        if (e.kind == sim::SimEvent::Kind::RobotContact)
            continue;
        m_lastToucher = e.robot;
        m_lastTouch_m = e.position_m;
        if (!live(command))
            continue;
        if (m_openPass)
            closePass(e.robot);
        m_lastTouch = e.robot.team;
        if (e.kind != sim::SimEvent::Kind::Kick)
            continue;
        const Eigen::Vector2d v = e.ballVelocity_mps;
        const double sign = referee.goalSign(e.robot.team == Team::Blue ? Team::Yellow : Team::Blue);
        bool shot = false;
        if (v.norm() >= kShotMinSpeed_mps && v.x() * sign > 0.0) {
            const double t = (sign * field.halfLength() - e.position_m.x()) / v.x();
            const double y = e.position_m.y() + v.y() * t;
            shot = t > 0.0 && std::abs(y) <= 0.5 * field.goalWidth_m;
        }
        if (shot)
            ++m_shots[index(e.robot.team)];
        else
            m_openPass = e.robot;
    }
    // A pass nobody received before play stopped (out, goal, foul) is a pass attempted.
    if (!live(command))
        closePass(std::nullopt);

    if (referee.ballInPlay() && m_lastTouch)
        m_possession_s[index(*m_lastTouch)] += dt;

    // A foul is seen in the referee's update that may also change the
    // command (a failed placement calls STOP): it happened under the one before.
    const Command before = m_previousCommand.value_or(command);
    m_previousCommand = command;
    for (; m_foulsSeen < referee.fouls().size(); ++m_foulsSeen)
        m_foulCommands.push_back(net::RefereeState::commandName(before));
    for (const Team t : {Team::Blue, Team::Yellow}) {
        const int score = (t == Team::Blue ? referee.state().blue : referee.state().yellow).score;
        for (; m_scoreSeen[index(t)] < score; ++m_scoreSeen[index(t)]) {
            MatchIncident g;
            g.time_s = now;
            g.kind = QStringLiteral("goal");
            g.team = t; // the scorer; the robot is the last to touch the ball (theirs: an own goal)
            g.robot = m_lastToucher;
            g.position_m = m_lastTouch_m;
            g.command = net::RefereeState::commandName(before);
            m_goalLog.push_back(g);
        }
    }

    if (truth.ball && !stoppedOrHalted(command)) {
        const Eigen::Vector2d b = truth.ball->position_m.head<2>();
        if (!m_stillAnchor || (b - *m_stillAnchor).norm() > kStillDistance_m) {
            closeStall(now);
            m_stillAnchor = b;
            m_stillSince_s = now;
            m_stallCounted = false;
        } else {
            const double still = now - m_stillSince_s;
            m_longestStill_s = std::max(m_longestStill_s, still);
            if (still > kStall_s && !m_stallCounted) {
                m_stallCounted = true;
                ++m_stalls;
                MatchIncident i;
                i.time_s = m_stillSince_s;
                i.kind = QStringLiteral("stall");
                i.position_m = b;
                i.command = net::RefereeState::commandName(command);
                m_openStall = i;
            }
        }
    } else {
        closeStall(now);
        m_stillAnchor.reset(); // HALT and STOP do not count; the clock starts again after them
    }
}

void MatchStats::closeStall(double now_s)
{
    if (!m_openStall)
        return;
    m_openStall->duration_s = now_s - m_openStall->time_s;
    m_stallLog.push_back(*m_openStall);
    m_openStall.reset();
}

void MatchStats::addStrategyTime(Team team, double cpu_us, double wall_us)
{
    m_strategy.add(cpu_us);
    m_strategyTeam[index(team)].add(cpu_us);
    m_strategyWall.add(wall_us);
}

MatchResult MatchStats::result(const sim::SimReferee &referee) const
{
    MatchResult r;
    const net::RefereeState &s = referee.state();
    r.simulated_s = m_time_s;
    r.finished = referee.finished();
    r.commands = static_cast<int>(s.commandCounter);
    const double possession = m_possession_s[0] + m_possession_s[1];
    for (Team t : {Team::Blue, Team::Yellow}) {
        TeamMatchResult &tr = r.team(t);
        const size_t i = index(t);
        tr.score = t == Team::Blue ? s.blue.score : s.yellow.score;
        tr.possession = possession > 0.0 ? m_possession_s[i] / possession : 0.0;
        tr.shots = m_shots[i];
        tr.passesAttempted = m_passesAttempted[i];
        tr.passesCompleted = m_passesCompleted[i];
        for (sim::FoulKind k : sim::kAllFoulKinds)
            tr.fouls[sim::foulName(k)] = referee.foulCount(t, k);
        tr.setPieces = emptySetPieces();
    }
    for (const sim::SimReferee::SetPiece &p : referee.setPieces()) {
        QString kind;
        switch (p.kind) {
        case sim::SimReferee::RestartKind::Kickoff: kind = QStringLiteral("kickoff"); break;
        case sim::SimReferee::RestartKind::Penalty: kind = QStringLiteral("penalty"); break;
        case sim::SimReferee::RestartKind::FreeKick: kind = QStringLiteral("free_kick"); break;
        case sim::SimReferee::RestartKind::ForceStart: continue;
        }
        SetPieceCount &c = r.team(p.team).setPieces[kind];
        ++c.awarded;
        c.taken += p.taken_s ? 1 : 0;
        c.timedOut += p.timedOut ? 1 : 0;
        c.goals += p.goal ? 1 : 0;
    }
    for (const sim::SimReferee::Placement &p : referee.placements()) {
        if (!p.succeeded_s && !p.failed) { // still going at the end
            ++r.placementUnfinished;
            ++r.team(p.team).placementUnfinished;
            continue;
        }
        ++r.placementAttempts;
        ++r.team(p.team).placementAttempts;
        if (p.succeeded_s) {
            ++r.placementSuccesses;
            ++r.team(p.team).placementSuccesses;
            r.placementTimes_s.push_back(*p.succeeded_s - p.issued_s);
        }
    }
    if (!r.placementTimes_s.empty()) {
        std::vector<double> t = r.placementTimes_s;
        std::sort(t.begin(), t.end());
        const size_t n = t.size();
        r.placementMedian_s = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
    }
    constexpr double kMsPerUs = 1e-3;
    r.strategyP50_ms = m_strategy.percentile(50.0) * kMsPerUs;
    r.strategyP99_ms = m_strategy.percentile(99.0) * kMsPerUs;
    r.strategyBlueP99_ms = m_strategyTeam[0].percentile(99.0) * kMsPerUs;
    r.strategyYellowP99_ms = m_strategyTeam[1].percentile(99.0) * kMsPerUs;
    r.strategyWallP50_ms = m_strategyWall.percentile(50.0) * kMsPerUs;
    r.strategyWallP99_ms = m_strategyWall.percentile(99.0) * kMsPerUs;
    r.stalls = m_stalls;
    r.longestStill_s = m_longestStill_s;
    const std::vector<sim::RefereeFoul> &fouls = referee.fouls();
    for (size_t k = 0; k < fouls.size(); ++k) {
        const sim::RefereeFoul &f = fouls[k];
        MatchIncident i;
        i.time_s = f.time_s;
        i.kind = sim::foulName(f.kind);
        i.team = f.team;
        i.robot = f.robot;
        i.position_m = f.position_m;
        i.command = k < m_foulCommands.size() ? m_foulCommands[k] : QString();
        r.incidents.push_back(i);
    }
    r.incidents.insert(r.incidents.end(), m_stallLog.begin(), m_stallLog.end());
    r.incidents.insert(r.incidents.end(), m_goalLog.begin(), m_goalLog.end());
    if (m_openStall) {
        MatchIncident open = *m_openStall;
        open.duration_s = m_time_s - open.time_s;
        r.incidents.push_back(open);
    }
    std::stable_sort(r.incidents.begin(), r.incidents.end(),
                     [](const MatchIncident &a, const MatchIncident &b) { return a.time_s < b.time_s; });
    return r;
}

} // namespace ssl::loop
