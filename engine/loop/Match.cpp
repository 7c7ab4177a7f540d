#include "loop/Match.h"

#include "core/Angle.h"
#include "loop/Engine.h"
#include "net/RefereePublisher.h"
#include "sim/SimulationFanOut.h"
#include "sim/SimulationSession.h"
#include "sim/TeamPort.h"

namespace ssl::loop {

Match::Match(std::shared_ptr<sim::SimulationSession> session, Engine &host, const Options &options)
    : m_session(std::move(session))
    , m_host(host)
    , m_options(options)
    , m_referee(options.referee)
{
    m_referee.setAutomatic(options.refereeAutomatic);
    m_eventSequence = m_session->world().eventCount();
    if (options.opponent) {
        m_fanOut = std::make_shared<sim::SimulationFanOut>(m_session);
        const Team hostTeam = host.config().ourTeam;
        const Team away = hostTeam == Team::Blue ? Team::Yellow : Team::Blue;
        auto hostPort = std::make_shared<sim::TeamPort>(m_fanOut, hostTeam);
        m_host.setSource(hostPort);
        m_host.setSink(hostPort);
        EngineConfig c = host.config();
        c.ourTeam = away;
        c.ourSide = otherSide(host.config().ourSide);
        c.playbook = *options.opponent;
        c.wheelSpeedRobots.clear();
        c.robotLimits.clear();
        m_opponent = std::make_unique<Engine>(c);
        m_opponent->useSimulation(m_session);
        auto awayPort = std::make_shared<sim::TeamPort>(m_fanOut, away);
        m_opponent->setSource(awayPort);
        m_opponent->setSink(awayPort);
    }
    if (options.publishTo) {
        net::RefereePublisher::Options po;
        po.target = *options.publishTo;
        m_publisher = std::make_unique<net::RefereePublisher>(po);
    }
}

Match::~Match()
{
    m_host.setCycleHook({});
    if (m_fanOut) {
        m_opponent.reset(); // its last halt goes out through its port while the session lives
        m_host.setSource(m_session);
        m_host.setSink(m_session);
    }
}

void Match::start()
{
    m_referee.start(m_session->time());
    update();
}

void Match::apply(Engine &engine)
{
    if (!m_referee.state().commandCounter && m_referee.state().command == net::RefereeState::Command::Halt &&
        !engine.referee())
        return; // nothing said yet: the referee stays silent (the demo keeps running)
    engine.applyReferee(m_referee.state());
}

void Match::update()
{
    sim::WorldSimulator &world = m_session->world();
    const std::vector<sim::SimEvent> events = world.eventsSince(m_eventSequence);
    m_eventSequence = world.eventCount();
    const sim::WorldTruth truth = world.truth();
    m_referee.update(truth, events);
    if (const auto where = m_referee.takeBallRelocation())
        m_session->placeBall(*where);
    if (m_referee.takeHalfTimeSwap())
        for (const sim::RobotTruth &r : truth.robots)
            m_session->placeRobot(r.robot, -r.position_m, wrapAngle(r.orientation_rad + kPi));
    m_stats.update(truth, events, m_referee);
    apply(m_host);
    if (m_opponent)
        apply(*m_opponent);
    if (m_publisher) {
        const net::RefereeState &s = m_referee.state();
        const bool changed = s.commandCounter != m_publishedCounter;
        if (changed || truth.time_s - m_lastPublish_s >= m_options.publishPeriod_s) {
            QString error;
            if (!m_publisher->publish(s, &error) && m_publishError.isEmpty())
                m_publishError = error;
            m_publishedCounter = s.commandCounter;
            m_lastPublish_s = truth.time_s;
        }
    }
}

void Match::collectTimings()
{
    Engine *engines[2] = {&m_host, m_opponent.get()};
    for (size_t i = 0; i < 2; ++i) {
        if (!engines[i])
            continue;
        const WorldSnapshotPtr s = engines[i]->snapshot();
        if (!s || s->cycle == m_lastCycle[i])
            continue;
        m_lastCycle[i] = s->cycle;
        // "Strategy cost": every stage before the output (world, strategy, motion, safety).
        const StageTimings &t = s->timings;
        m_stats.addStrategyTime(engines[i]->config().ourTeam, t.beforeOutputCpu_us,
                                t.world_us + t.strategy_us + t.motion_us + t.safety_us);
    }
}

void Match::installHook()
{
    m_host.setCycleHook([this](Engine &) {
        update();
        if (m_opponent)
            m_opponent->cycle();
        collectTimings();
    });
}

MatchResult Match::result() const
{
    MatchResult r = m_stats.result(m_referee);
    r.blue.playbook = m_host.config().ourTeam == Team::Blue ? m_host.config().playbook
                                                            : (m_opponent ? m_opponent->config().playbook : Playbook::Operator);
    r.yellow.playbook = m_host.config().ourTeam == Team::Yellow
                            ? m_host.config().playbook
                            : (m_opponent ? m_opponent->config().playbook : Playbook::Operator);
    r.division = m_referee.config().field.length_m > 10.0 ? QStringLiteral("a") : QStringLiteral("b");
    r.duration_s = 2.0 * m_referee.config().halfDuration_s;
    return r;
}

} // namespace ssl::loop
