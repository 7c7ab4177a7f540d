#include "loop/Engine.h"

#include "core/Angle.h"
#include "core/ThreadCpuClock.h"
#include "net/RefereeReceiver.h"
#include "net/SslVisionReceiver.h"
#include "net/StationRadioFrames.h"
#include "sim/SimulationSession.h"

#include <QLoggingCategory>
#include <QRandomGenerator>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cmath>

Q_LOGGING_CATEGORY(lcEngine, "ssl.engine")

namespace ssl::loop {

namespace {
// The wall-clock loop polls its source this often; frames arrive at the
// camera rate, so this bounds the added latency to 1 ms.
constexpr int kPollInterval_ms = 1;
// Without frames (paused simulator, silent network) the GUI still gets a
// snapshot this often.
constexpr qint64 kIdlePublish_ns = 33'000'000;
constexpr double kNsPerUs = 1000.0;
// No frame for this long (engine clock): the source is lost, robots get a stop.
constexpr double kSourceLost_s = 0.25;

template <class... Ts>
struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

double unixSeconds()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

LatencySummary summarise(const LatencyStats &s)
{
    return {s.last(), s.percentile(50.0), s.percentile(99.0), s.max(), s.count()};
}

// The sink's simulator replies into the snapshot, ball contact on each robot's row.
void fillSinkFeedback(WorldSnapshot &s, const CommandSink *sink)
{
    s.sinkFeedback = sink ? sink->feedback() : std::nullopt;
    if (!s.sinkFeedback)
        return;
    for (RobotStatus &r : s.robots) {
        const auto it = s.sinkFeedback->ballContact.find(r.robot);
        if (it != s.sinkFeedback->ballContact.end())
            r.ballContact = it->second;
    }
}

double us(qint64 from_ns, qint64 to_ns)
{
    return static_cast<double>(to_ns - from_ns) / kNsPerUs;
}
} // namespace

Engine::Engine(const EngineConfig &config, QObject *parent)
    : QObject(parent)
    , m_config(config)
    , m_world(config)
    , m_strategy(config.ourTeam)
    // Robots keep their last step test across a station restart: start elsewhere.
    , m_wheelTests(static_cast<std::uint16_t>(QRandomGenerator::global()->bounded(1, 0xFFFF)))
{
    m_safety = SafetyStage(config.safety);
    qRegisterMetaType<WorldSnapshotPtr>("ssl::loop::WorldSnapshotPtr");
    qRegisterMetaType<WheelRequest>("ssl::loop::WheelRequest");
    qRegisterMetaType<WheelTestReportPtr>("ssl::loop::WheelTestReportPtr");
    m_output.setWheelSpeedRobots(config.wheelSpeedRobots);
    m_motion.setPlannedConfig(config.plannedDrive);
    updateRobotLimits();
    m_strategy.configure(config);
    m_wall.start();
}

Engine::~Engine()
{
    sendHalt(); // every sink stops the robots when the loop ends (run exits, window closes)
}

void Engine::useSimulation(std::shared_ptr<sim::SimulationSession> session)
{
    m_session = std::move(session);
    m_source = m_session;
    m_sink = m_session;
    m_simControl = m_session.get();
    m_world.tracker().clear();
    m_radio.clear();
}

void Engine::setSource(std::shared_ptr<DetectionSource> source)
{
    m_source = std::move(source);
    m_world.tracker().clear();
    m_lastFrameAt = -1.0;
}

void Engine::setSink(std::shared_ptr<CommandSink> sink)
{
    if (m_sink && m_sink != sink) {
        if (m_wheelTests.abort(QStringLiteral("the sink changed")))
            publishWheelTests();
        sendHalt(); // the sink being let go stops what it drove
    }
    m_sink = std::move(sink);
    m_radio.clear();
    // An external simulator that can place robots takes the window's
    // simulator controls when there is no built-in one.
    if (!m_session)
        m_simControl = dynamic_cast<SimulatorControl *>(m_sink.get());
}

double Engine::now() const
{
    // Simulation and replay run on their own (virtual) time; live sources
    // stamp captures in Unix seconds, like SSL-Vision.
    if (m_session)
        return m_session->time();
    return m_clock ? m_clock() : unixSeconds();
}

void Engine::setClock(Clock clock)
{
    m_clock = std::move(clock);
    m_world.reset();
    m_lastFrameAt = -1.0;
}

void Engine::setReferee(std::shared_ptr<net::RefereeReceiver> referee)
{
    m_referee = std::move(referee);
    if (!m_referee)
        m_refereeState.reset();
}

void Engine::applyReferee(const net::RefereeState &state)
{
    const bool newCommand = !m_refereeState || m_refereeState->commandCounter != state.commandCounter ||
                            m_refereeState->command != state.command;
    m_refereeState = state;
    if (!newCommand)
        return;
    qCInfo(lcEngine) << "referee" << net::RefereeState::commandName(state.command);
    if (state.isHalt())
        setIntent(HaltIntent{});
    else if (state.isStop())
        setIntent(StopIntent{});
    else
        setIntent(ResumeIntent{});
}

void Engine::setConfig(const EngineConfig &config)
{
    m_config = config;
    m_safety = SafetyStage(config.safety);
    updateRobotLimits();
    m_world.setConfig(config);
    m_strategy.configure(config);
    m_output.setWheelSpeedRobots(config.wheelSpeedRobots);
}

void Engine::reportRefusal(const QString &why)
{
    qCWarning(lcEngine).noquote() << why;
    Q_EMIT message(why);
}

void Engine::setIntent(const Intent &intent)
{
    const QString refused = m_strategy.setIntent(intent, now(), m_lastWorld ? &*m_lastWorld : nullptr);
    if (!refused.isEmpty())
        return reportRefusal(refused);
    if (std::holds_alternative<HaltIntent>(intent)) {
        sendHalt(); // now, not at the next frame (the halt flag also stops a step test on board)
        qCInfo(lcEngine) << "HALT";
        if (m_wheelTests.abort(QStringLiteral("HALT")))
            publishWheelTests();
    }
    if (m_strategy.takeMotionReset())
        m_motion.resetAll();
    for (RobotId r : m_strategy.takeRetargeted())
        m_motion.retarget(r);
}

void Engine::sendHalt()
{
    if (!m_sink)
        return;
    std::vector<RobotCommand> commands;
    const World w = m_lastWorld ? *m_lastWorld : World{};
    for (RobotId id : m_strategy.ourRobots(w, m_radio.reporting())) {
        commands.push_back(m_output.halt(id));
        m_radio.countSent(id);
    }
    m_motion.resetAll();
    if (!commands.empty())
        m_sink->sendCommands(commands);
}

void Engine::cycle()
{
    const qint64 wallStart = m_wall.nsecsElapsed();
    if (m_hook)
        m_hook(*this);
    if (m_referee) {
        m_referee->poll();
        for (const net::RefereeState &s : m_referee->takeCommandChanges())
            applyReferee(s);
        if (m_referee->latest())
            applyReferee(*m_referee->latest());
    }
    std::vector<DetectionFrame> frames;
    if (m_source) {
        frames = m_source->takeDetections();
        // A log seek or step back: the tracks cannot run backwards in time.
        if (m_source->takeTimeJump())
            resetTracking();
    }
    const double takenAt = now();
    process(std::move(frames), takenAt, wallStart);
}

motion::BallKeepOut::Params Engine::ballKeepOutParams() const
{
    motion::BallKeepOut::Params p;
    p.distance_m = m_config.stopBallDistance_m;
    p.robotRadius_m = m_config.robot.radius_m;
    p.margin_m = m_config.stopBallMargin_m;
    return p;
}

void Engine::process(std::vector<DetectionFrame> frames, double takenAt, qint64 wallStart)
{
    // Late frames: keep only the newest of each camera.
    if (frames.size() > 1) {
        std::map<int, DetectionFrame> newest;
        for (DetectionFrame &f : frames) {
            auto it = newest.find(f.cameraId);
            if (it == newest.end())
                newest.emplace(f.cameraId, std::move(f));
            else {
                ++m_framesDropped;
                if (f.captureTime_s >= it->second.captureTime_s)
                    it->second = std::move(f);
            }
        }
        frames.clear();
        for (auto &[cam, f] : newest)
            frames.push_back(std::move(f));
    }
    const qint64 afterSource = m_wall.nsecsElapsed();
    const double cpuAfterSource_us = threadCpuTime_us();
    if (m_sink)
        m_radio.absorb(m_sink->takeTelemetry());
    pollWheelTests(takenAt);

    if (frames.empty()) {
        // Source lost: a simulator (grSim) keeps a robot's last velocity, so
        // every robot gets one stop; the next frame drives them again.
        if (!m_sourceLostStopSent && m_lastFrameAt >= 0.0 && takenAt - m_lastFrameAt > kSourceLost_s) {
            m_sourceLostStopSent = true;
            qCWarning(lcEngine) << "no detections for" << kSourceLost_s << "s: robots stopped";
            sendHalt();
        }
        if (m_wall.nsecsElapsed() - m_lastPublish_ns > kIdlePublish_ns)
            publishBetweenFrames(takenAt);
        return;
    }

    m_lastFrameAt = takenAt;
    m_sourceLostStopSent = false;

    // 1 World.
    double latestCapture = -std::numeric_limits<double>::infinity();
    for (const auto &f : frames)
        latestCapture = std::max(latestCapture, f.captureTime_s);
    const qint64 processing_ns = m_wall.nsecsElapsed() - wallStart;
    const double processing_s = m_virtualTime ? 0.0 : static_cast<double>(processing_ns) * 1e-9;
    WorldStage::Input wi;
    wi.expectedLatency_s = m_latency.count() ? m_latency.percentile(50.0) : takenAt - latestCapture + processing_s;
    wi.takenAt_s = takenAt;
    wi.mode = m_strategy.mode();
    wi.referee = &m_refereeState;
    wi.field = m_session ? m_session->scenario().field : m_field;
    std::vector<DetectionFrame> used = frames;
    wi.frames = std::move(frames);
    World world = m_world.step(std::move(wi));
    const qint64 afterWorld = m_wall.nsecsElapsed();

    // 2 Strategy.
    StrategyStage::Input si;
    si.world = &world;
    si.reporting = m_radio.reporting();
    si.arrivedBefore = m_arrived;
    si.atTargetBefore = m_atTarget;
    const std::vector<SkillRequest> requests = m_strategy.step(si);
    const qint64 afterStrategy = m_wall.nsecsElapsed();

    // 3 Skills → motion. STOP (SSL rules): at most 1.5 m/s, and 0.5 m
    // between every robot and the ball — a circle that follows the ball
    // where it is predicted to be.
    motion::MotionLimits limits = m_config.limits;
    std::optional<motion::BallKeepOut> keepOut;
    if (world.mode == GameMode::Stopped) {
        limits.maxSpeed_mps = std::min(limits.maxSpeed_mps, m_config.stopSpeed_mps);
        if (world.predicted.ball)
            keepOut.emplace(world.predicted.ball->position_m, ballKeepOutParams());
    }
    MotionStage::Input mi;
    mi.world = &world;
    mi.requests = &requests;
    mi.limits = limits;
    mi.keepOut = keepOut ? &*keepOut : nullptr;
    mi.mode = m_config.motionMode;
    mi.trajectoryLimits = m_config.trajectoryLimits;
    mi.robotLimits = &m_robotLimits;
    mi.goalieId = world.referee ? (world.ourTeam == Team::Blue ? world.referee->blue.goalkeeper
                                                              : world.referee->yellow.goalkeeper)
                                : m_config.goalieId;
    mi.lookahead_s = m_config.planLookahead_s;
    std::vector<MotionCommand> motion = m_motion.step(mi);
    const qint64 afterMotion = m_wall.nsecsElapsed();
    recordPlans(motion);

    // 4 Safety.
    SafetyStage::Input fi;
    fi.world = &world;
    fi.limits = limits;
    if (m_config.motionMode == MotionMode::Planned && world.mode != GameMode::Stopped) {
        // The planner drives at its own limits (the fastest robot's). Under
        // STOP it plans at 1.3 m/s, below the STOP cap the safety stage keeps.
        double fastest = m_config.trajectoryLimits.maxSpeed_mps;
        for (const auto &[robot, l] : m_robotLimits)
            fastest = std::max(fastest, l.maxSpeed_mps);
        fi.limits.maxSpeed_mps = fastest;
        fi.limits.maxDeceleration_mps2 = m_config.trajectoryLimits.maxDeceleration_mps2;
    }
    fi.keepOut = mi.keepOut;
    m_safety.apply(motion, fi);
    m_motion.commit(motion);
    const qint64 afterSafety = m_wall.nsecsElapsed();
    const double cpuBeforeOutput_us = threadCpuTime_us() - cpuAfterSource_us;

    // 5 Output.
    std::vector<RobotCommand> commands = m_output.toRobots(motion);
    if (m_sink) {
        m_sink->sendCommands(commands);
        for (const auto &c : commands)
            m_radio.countSent(c.robot);
    }
    for (const MotionCommand &m : motion) {
        // What the robot was told, in the field frame, for the next prediction.
        const auto *pr = world.predicted.robot(m.robot);
        Eigen::Vector2d v = Eigen::Vector2d::Zero();
        if (m.fieldVelocity_mps)
            v = *m.fieldVelocity_mps;
        else if (pr && !m.halt)
            v = toFieldFrame(m.robotVelocity_mps, pr->orientation_rad);
        m_world.recordCommand(m.robot, takenAt, v, m.halt ? 0.0 : m.omega_radps);
    }
    m_arrived.clear();
    m_atTarget.clear();
    for (const MotionCommand &m : motion) {
        m_arrived[m.robot] = m.arrived;
        m_atTarget[m.robot] = m.atTarget;
    }
    const qint64 afterOutput = m_wall.nsecsElapsed();

    // Capture → command leaving the sink: the age of the frame when it was
    // taken from the source, plus our own processing. On virtual time the
    // processing is not part of the simulated world's time (and wall-clock
    // jitter would make runs irreproducible): it is reported as the loop
    // time instead.
    const double latency = (takenAt - latestCapture) +
                           (m_virtualTime ? 0.0 : static_cast<double>(afterOutput - wallStart) * 1e-9);
    m_latency.add(latency);
    m_loopTime.add(static_cast<double>(afterOutput - wallStart) * 1e-9);
    m_timings.source_us = us(wallStart, afterSource);
    m_timings.world_us = us(afterSource, afterWorld);
    m_timings.strategy_us = us(afterWorld, afterStrategy);
    m_timings.motion_us = us(afterStrategy, afterMotion);
    m_timings.safety_us = us(afterMotion, afterSafety);
    m_timings.output_us = us(afterSafety, afterOutput);
    m_timings.snapshot_us = m_lastSnapshot_us;
    m_timings.total_us = us(wallStart, afterOutput);
    m_timings.beforeOutputCpu_us = cpuBeforeOutput_us;
    m_beforeOutput.add(static_cast<double>(afterSafety - afterSource) * 1e-9);
    m_beforeOutputRun.add(static_cast<double>(afterSafety - afterSource) * 1e-9);

    if (world.tracked.ball) {
        m_ballTrail.push_back(world.tracked.ball->position_m);
        while (static_cast<int>(m_ballTrail.size()) > m_config.ballTrailLength)
            m_ballTrail.pop_front();
    }

    m_lastWorld = std::move(world);
    m_lastMotion = std::move(motion);
    m_lastCommands = std::move(commands);

    // 6 Snapshot.
    const qint64 beforeSnapshot = m_wall.nsecsElapsed();
    WorldSnapshot s;
    s.cycle = ++m_cycle;
    fillCommon(s);
    SnapshotBuilder::Input bi{&*m_lastWorld, &m_lastMotion, &m_lastCommands, &m_strategy, &m_radio, takenAt};
    m_snapshots.fill(s, bi);
    fillSinkFeedback(s, m_sink.get());
    if (keepOut)
        s.ballKeepOut_m = m_config.stopBallDistance_m;
    s.detections = std::move(used);
    if (m_session)
        s.robotCollisions = m_session->world().robotCollisions();
    publish(std::move(s));
    m_lastSnapshot_us = us(beforeSnapshot, m_wall.nsecsElapsed());
}

void Engine::publishBetweenFrames(double takenAt)
{
    // The last frame's world with the telemetry, referee, tasks and the
    // simulator's truth as they are now; before the first frame (a silent
    // network source) an empty one.
    WorldSnapshot s = m_latest ? *m_latest : WorldSnapshot{};
    fillCommon(s);
    SnapshotBuilder::Input bi{m_lastWorld ? &*m_lastWorld : nullptr, &m_lastMotion, &m_lastCommands, &m_strategy,
                              &m_radio, takenAt};
    m_snapshots.fill(s, bi);
    fillSinkFeedback(s, m_sink.get());
    if (s.mode != GameMode::Stopped)
        s.ballKeepOut_m = 0.0;
    s.detections.clear();
    publish(std::move(s));
}

void Engine::fillCommon(WorldSnapshot &s) const
{
    s.sourceName = m_source ? m_source->sourceName() : QStringLiteral("none");
    s.sinkName = m_sink ? m_sink->sinkName() : QStringLiteral("none");
    s.field = m_session ? m_session->scenario().field : m_field;
    s.referee = m_refereeState;
    fillInputStats(s);
    s.ballTrail.assign(m_ballTrail.begin(), m_ballTrail.end());
    s.timings = m_timings;
    s.latency = summarise(m_latency);
    s.motionMode = m_config.motionMode;
    s.beforeOutput = summarise(m_beforeOutput);
    s.planner = summarisePlanner(m_planTime, m_planFrameTime);
    s.loopTime = summarise(m_loopTime);
    s.frameRate_hz = m_world.frameRate_hz();
    s.framesUsed = m_world.framesUsed();
    s.framesDropped = m_framesDropped;
    if (m_session) {
        s.simulated = true;
        s.truth = m_session->truth();
    }
    if (m_simControl) {
        s.simPaused = m_simControl->simulatorPaused();
        s.simSpeed = m_simControl->simulatorSpeed();
    }
}

void Engine::recordPlans(const std::vector<MotionCommand> &motion)
{
    double frame_us = 0.0;
    bool any = false;
    for (const MotionCommand &m : motion) {
        if (!m.plan)
            continue;
        any = true;
        frame_us += m.plan->planTime_us;
        m_planTime.add(m.plan->planTime_us);
        m_planTimeRun.add(m.plan->planTime_us);
        switch (m.plan->state) {
        case motion::TrajectoryPlanner::State::Direct:
            ++m_planStates.direct;
            break;
        case motion::TrajectoryPlanner::State::Detour:
            ++m_planStates.detour;
            break;
        case motion::TrajectoryPlanner::State::Braking:
            ++m_planStates.braking;
            break;
        }
        if (m.plan->goalBlocked)
            ++m_planStates.blocked;
    }
    if (any) {
        m_planFrameTime.add(frame_us);
        m_planFrameTimeRun.add(frame_us);
    }
}

PlannerSummary Engine::summarisePlanner(const LatencyStats &perRobot, const LatencyStats &perFrame) const
{
    PlannerSummary p = m_planStates;
    p.p50_us = perRobot.percentile(50.0);
    p.p99_us = perRobot.percentile(99.0);
    p.frameP99_us = perFrame.percentile(99.0);
    return p;
}

LatencySummary Engine::beforeOutputSummary() const
{
    return summarise(m_beforeOutputRun);
}

PlannerSummary Engine::plannerSummary() const
{
    return summarisePlanner(m_planTimeRun, m_planFrameTimeRun);
}

void Engine::publish(WorldSnapshot snapshot)
{
    m_latest = std::make_shared<const WorldSnapshot>(std::move(snapshot));
    m_lastPublish_ns = m_wall.nsecsElapsed();
    Q_EMIT snapshotReady(m_latest);
}

void Engine::runFor(double seconds)
{
    if (!m_session)
        return;
    // Physics step by physics step, polling after each like the wall-clock
    // loop does, so a frame is processed in the step it becomes available.
    const double step = m_session->world().config().physicsStep_s;
    const double end = m_session->time() + seconds - 1e-9;
    m_virtualTime = true;
    while (m_session->time() < end) {
        m_session->advance(step);
        cycle();
    }
    m_virtualTime = false;
}

void Engine::cycleVirtual()
{
    m_virtualTime = true;
    cycle();
    m_virtualTime = false;
}

void Engine::start()
{
    if (!m_timer) {
        m_timer = new QTimer(this);
        m_timer->setTimerType(Qt::PreciseTimer);
        connect(m_timer, &QTimer::timeout, this, &Engine::onTimer);
    }
    m_lastTick_ns = m_wall.nsecsElapsed();
    m_timer->start(kPollInterval_ms);
}

void Engine::stop()
{
    if (m_timer)
        m_timer->stop();
}

void Engine::onTimer()
{
    const qint64 t = m_wall.nsecsElapsed();
    if (m_session) {
        // Never let a stall (debugger, suspended laptop) turn into a burst
        // of simulated seconds.
        const double elapsed = std::min(static_cast<double>(t - m_lastTick_ns) * 1e-9, 0.1);
        m_session->advanceWallClock(elapsed);
    }
    m_lastTick_ns = t;
    cycle();
}

void Engine::simulator(const SimulatorRequest &request)
{
    if (!m_simControl) {
        Q_EMIT message(QStringLiteral("no simulator attached: the simulator controls do nothing"));
        return;
    }
    SimulatorControl &sim = *m_simControl;
    const auto can = [&](SimulatorControl::Capability c, const char *what) {
        if (sim.simulatorCapabilities() & c)
            return true;
        Q_EMIT message(QStringLiteral("%1: this simulator cannot %2").arg(m_sink ? m_sink->sinkName() : QString(),
                                                                           QLatin1String(what)));
        return false;
    };
    std::visit(Overloaded{[&](const SimPause &p) {
                              if (can(SimulatorControl::Pause, "pause"))
                                  sim.setSimulatorPaused(p.paused);
                          },
                          [&](const SimStep &) {
                              if (!can(SimulatorControl::Step, "step"))
                                  return;
                              sim.stepSimulator();
                              cycle();
                          },
                          [&](const SimSpeed &sp) {
                              if (!can(SimulatorControl::Speed, "change speed"))
                                  return;
                              try {
                                  sim.setSimulatorSpeed(sp.factor);
                              } catch (const std::invalid_argument &e) {
                                  Q_EMIT message(QString::fromUtf8(e.what()));
                              }
                          },
                          [&](const SimPlaceRobot &p) {
                              if (can(SimulatorControl::PlaceRobot, "place robots") &&
                                  sim.placeSimulatedRobot(p.robot, p.position_m, p.orientation_rad))
                                  m_motion.resetMotion(p.robot);
                          },
                          [&](const SimPlaceBall &p) {
                              if (can(SimulatorControl::PlaceBall, "place the ball"))
                                  sim.placeSimulatedBall(p.position_m, p.velocity_mps);
                          },
                          [&](const SimReset &) {
                              if (!can(SimulatorControl::Reset, "reset"))
                                  return;
                              sim.resetSimulator();
                              m_world.reset();
                              m_strategy.clear();
                              m_motion.clear();
                              m_radio.clear();
                              m_ballTrail.clear();
                              m_lastWorld.reset();
                              m_lastMotion.clear();
                              m_lastCommands.clear();
                              m_arrived.clear();
                              m_atTarget.clear();
                          }},
               request);
}

void Engine::wheelTest(const WheelRequest &request)
{
    ServiceLink *link = dynamic_cast<ServiceLink *>(m_sink.get());
    QString refused;
    std::visit(Overloaded{[&](const WheelStepRequest &r) {
                              if (m_strategy.mode() == GameMode::Halted)
                                  refused = m_wheelTests.refuse(QStringLiteral(
                                      "step test: the game is halted (HALT stops every wheel); resume first"));
                              else
                                  refused = m_wheelTests.start(r, link, m_radio, now());
                              // On the built-in simulator the confirmation lifts the robot.
                              if (refused.isEmpty() && m_session)
                                  if (sim::SimRobot *robot = m_session->world().robot(r.robot)) {
                                      robot->setLifted(true);
                                      m_liftedInSim = r.robot;
                                  }
                          },
                          [&](const WheelGainsRequest &r) { refused = m_wheelTests.start(r, link, m_radio, now()); },
                          [&](const WheelTestAbort &) {
                              if (const auto robot = m_wheelTests.abort(QStringLiteral("stopped by the operator"))) {
                                  if (m_sink) {
                                      m_sink->sendCommands({m_output.halt(*robot)}); // the halt flag stops it on board
                                      m_radio.countSent(*robot);
                                  }
                              }
                          }},
               request);
    if (!refused.isEmpty())
        reportRefusal(refused);
    publishWheelTests();
}

void Engine::pollWheelTests(double now_s)
{
    ServiceLink *link = dynamic_cast<ServiceLink *>(m_sink.get());
    if (m_wheelTests.poll(link, m_radio, now_s)) {
        publishWheelTests();
        for (const QString &m : m_robotConfigs.absorb(m_wheelTests.report()))
            Q_EMIT message(m);
    }
    for (const QString &m : m_robotConfigs.poll(link, m_radio, now_s)) {
        qCInfo(lcEngine).noquote() << m;
        Q_EMIT message(m);
    }
}

void Engine::setRobotConfigFolder(const QString &folder)
{
    for (const QString &e : m_robotConfigs.setFolder(folder))
        reportRefusal(e);
    updateRobotLimits();
}

void Engine::updateRobotLimits()
{
    // A robot's own file is more specific than the configuration's table.
    m_robotLimits = m_config.robotLimits;
    for (const auto &[robot, l] : m_robotConfigs.motionLimits())
        m_robotLimits[robot] = l;
}

void Engine::publishWheelTests()
{
    if (m_liftedInSim && !m_wheelTests.stepRunning()) {
        if (m_session)
            if (sim::SimRobot *robot = m_session->world().robot(*m_liftedInSim))
                robot->setLifted(false); // back on the ground
        m_liftedInSim.reset();
    }
    Q_EMIT wheelTestChanged(std::make_shared<const WheelTestReport>(m_wheelTests.report()));
}

void Engine::fillInputStats(WorldSnapshot &s) const
{
    s.visionInput.reset();
    s.refereeInput.reset();
    s.visionClocks.clear();
    if (const auto *vision = dynamic_cast<const net::SslVisionReceiver *>(m_source.get())) {
        s.visionInput = vision->stats();
        s.visionClocks = vision->clocks();
    }
    if (m_referee)
        s.refereeInput = m_referee->stats();
}

void Engine::resetTracking()
{
    m_world.reset();
    m_ballTrail.clear();
}

} // namespace ssl::loop
