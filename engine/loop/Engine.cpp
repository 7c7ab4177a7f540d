#include "loop/Engine.h"

#include "net/RefereeReceiver.h"
#include "net/SslVisionReceiver.h"
#include "sim/SimulationSession.h"

#include <QLoggingCategory>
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
// Frame rate is measured over this window of engine-clock time.
constexpr double kRateWindow_s = 1.0;
// Packet loss is measured over this window, once it holds enough commands.
constexpr double kLossWindow_s = 1.0;
constexpr std::uint64_t kMinCommandsForLoss = 10;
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
} // namespace

Engine::Engine(const EngineConfig &config, QObject *parent)
    : QObject(parent)
    , m_config(config)
    , m_tracker(config.tracker)
    , m_predictor({config.commandDelay_s, config.robotResponse_s})
{
    qRegisterMetaType<WorldSnapshotPtr>("ssl::loop::WorldSnapshotPtr");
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
    m_tracker.clear();
    m_radio.clear();
}

void Engine::setSource(std::shared_ptr<DetectionSource> source)
{
    m_source = std::move(source);
    m_tracker.clear();
    m_lastFrameAt = -1.0;
}

void Engine::setSink(std::shared_ptr<CommandSink> sink)
{
    if (m_sink && m_sink != sink)
        sendHalt(); // the sink being let go stops what it drove
    m_sink = std::move(sink);
    m_radio.clear();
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
    m_tracker.clear();
    m_lastCycleTime = -1.0;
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
    m_tracker.setConfig(config.tracker);
    m_predictor.setParams({config.commandDelay_s, config.robotResponse_s});
}

RobotTask &Engine::task(RobotId robot)
{
    auto it = m_tasks.find(robot);
    if (it == m_tasks.end())
        it = m_tasks.emplace(robot, RobotTask(robot)).first;
    return it->second;
}

void Engine::setIntent(const Intent &intent)
{
    const double t = now();
    std::visit(Overloaded{[&](const HaltIntent &) {
                              m_mode = GameMode::Halted;
                              sendHalt(); // now, not at the next frame
                              qCInfo(lcEngine) << "HALT";
                          },
                          [&](const StopIntent &) {
                              if (m_mode == GameMode::Halted)
                                  for (auto &[id, tk] : m_tasks)
                                      tk.resetMotion();
                              m_mode = GameMode::Stopped;
                          },
                          [&](const ResumeIntent &) {
                              if (m_mode == GameMode::Halted)
                                  for (auto &[id, tk] : m_tasks)
                                      tk.resetMotion();
                              m_mode = GameMode::Running;
                          },
                          [&](const auto &robotIntent) { task(robotIntent.robot).assign(robotIntent, t); }},
               intent);
}

std::vector<RobotId> Engine::knownRobots(const tracking::TrackedWorld &world) const
{
    std::vector<RobotId> ids;
    for (const auto &r : world.robots)
        ids.push_back(r.robot);
    for (const auto &[id, t] : m_tasks)
        ids.push_back(id);
    for (const auto &[id, b] : m_radio)
        if (b.telemetry)
            ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

RobotCommand Engine::finish(RobotCommand c) const
{
    if (m_config.wheelSpeedRobots.count(c.robot)) {
        const auto rpm = m_kinematics.motorRpm({c.vx_mps, c.vy_mps, c.omega_radps}); // thesis eq. 5.29
        c.wheelRpm = std::array<double, 4>{rpm[0], rpm[1], rpm[2], rpm[3]};
    }
    return c;
}

void Engine::sendHalt()
{
    if (!m_sink)
        return;
    std::vector<RobotCommand> commands;
    // Which robots, not where: no clock needed (the destructor's clock may be gone).
    for (RobotId id : knownRobots(m_tracker.world(std::max(0.0, m_lastCycleTime)))) {
        RobotCommand c = RobotCommand::stop(id);
        c.halt = true;
        commands.push_back(finish(c));
        ++m_radio[id].sent;
    }
    for (auto &[id, t] : m_tasks)
        t.resetMotion();
    if (!commands.empty())
        m_sink->sendCommands(commands);
}

void Engine::absorbTelemetry()
{
    if (!m_sink)
        return;
    for (RobotTelemetry &t : m_sink->takeTelemetry()) {
        RadioBook &b = m_radio[t.robot];
        ++b.received;
        // Loss = 1 − (frames the robot counted as received) / (commands we
        // sent) over the last second of reports.
        if (b.lastRxOk)
            b.rxOk += static_cast<std::uint16_t>(t.report.rxFramesOk - *b.lastRxOk);
        b.lastRxOk = t.report.rxFramesOk;
        b.window.emplace_back(t.receivedAt_s, b.sent, b.rxOk);
        while (b.window.size() > 2 && std::get<0>(b.window.front()) < t.receivedAt_s - kLossWindow_s)
            b.window.pop_front();
        const auto &[t0, sent0, rx0] = b.window.front();
        const std::uint64_t sent = b.sent - sent0;
        if (sent >= kMinCommandsForLoss)
            b.loss = std::clamp(1.0 - static_cast<double>(b.rxOk - rx0) / static_cast<double>(sent), 0.0, 1.0);
        b.telemetry = std::move(t);
    }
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
    absorbTelemetry();

    if (frames.empty()) {
        // Source lost: a simulator (grSim) keeps a robot's last velocity, so
        // every robot gets one stop; the next frame drives them again.
        if (!m_sourceLostStopSent && m_lastFrameAt >= 0.0 && takenAt - m_lastFrameAt > kSourceLost_s) {
            m_sourceLostStopSent = true;
            qCWarning(lcEngine) << "no detections for" << kSourceLost_s << "s: robots stopped";
            sendHalt();
        }
        if (m_wall.nsecsElapsed() - m_lastPublish_ns > kIdlePublish_ns) {
            // Same picture, fresh simulator truth and telemetry; before the
            // first frame (a silent network source) an empty one.
            WorldSnapshot s = m_latest ? *m_latest : WorldSnapshot{};
            s.sourceName = m_source ? m_source->sourceName() : QStringLiteral("none");
            s.sinkName = m_sink ? m_sink->sinkName() : QStringLiteral("none");
            s.time_s = takenAt;
            s.mode = m_mode;
            if (m_mode != GameMode::Stopped)
                s.ballKeepOut_m = 0.0;
            s.referee = m_refereeState;
            fillInputStats(s);
            if (!m_session)
                s.field = m_field;
            s.detections.clear();
            if (m_session) {
                s.truth = m_session->truth();
                s.simPaused = m_session->paused();
                s.simSpeed = m_session->speedFactor();
            }
            for (auto &r : s.robots) {
                const auto it = m_radio.find(r.robot);
                if (it != m_radio.end() && it->second.telemetry) {
                    r.telemetry = it->second.telemetry;
                    r.telemetryAge_s = takenAt - it->second.telemetry->receivedAt_s;
                }
            }
            publish(std::move(s));
        }
        return;
    }

    m_lastFrameAt = takenAt;
    m_sourceLostStopSent = false;

    // Tracking.
    double latestCapture = -std::numeric_limits<double>::infinity();
    for (const auto &f : frames)
        latestCapture = std::max(latestCapture, f.captureTime_s);
    m_tracker.update(frames);
    m_tracker.expire(takenAt);
    m_framesUsed += frames.size();
    for (size_t i = 0; i < frames.size(); ++i)
        m_frameTimes.push_back(takenAt);
    while (!m_frameTimes.empty() && m_frameTimes.front() < takenAt - kRateWindow_s)
        m_frameTimes.pop_front();
    const qint64 afterTracking = m_wall.nsecsElapsed();

    // AI: every robot's task on its state predicted to the moment the
    // command takes effect.
    const double processing_s = m_virtualTime ? 0.0 : static_cast<double>(afterTracking - wallStart) * 1e-9;
    const double expectedLatency = m_latency.count() ? m_latency.percentile(50.0) : takenAt - latestCapture + processing_s;
    const double horizon = std::max(0.0, expectedLatency + m_config.commandDelay_s);
    const tracking::TrackedWorld tracked = m_tracker.world(latestCapture);
    const tracking::TrackedWorld predicted =
        m_predictor.predict(tracked, m_tracker.world(latestCapture + horizon), latestCapture + horizon);
    const double dt = m_lastCycleTime >= 0.0 ? std::clamp(takenAt - m_lastCycleTime, 1e-3, 0.1) : 1.0 / 60.0;
    m_lastCycleTime = takenAt;

    motion::MotionLimits limits = m_config.limits;
    // STOP (SSL rules): at most 1.5 m/s, and 0.5 m between every robot and
    // the ball — a circle that follows the ball where it is predicted to be.
    std::optional<motion::BallKeepOut> keepOut;
    if (m_mode == GameMode::Stopped) {
        limits.maxSpeed_mps = std::min(limits.maxSpeed_mps, m_config.stopSpeed_mps);
        if (predicted.ball)
            keepOut.emplace(predicted.ball->position_m, ballKeepOutParams());
    }
    std::vector<RobotCommand> commands;
    m_lastOutputs.clear();
    for (RobotId id : knownRobots(predicted)) {
        RobotTask::Output out;
        if (m_mode == GameMode::Halted) {
            out.command = RobotCommand::stop(id);
            out.command.halt = true;
        } else {
            out = task(id).step(predicted.robot(id), takenAt, dt, limits, keepOut ? &*keepOut : nullptr);
        }
        m_lastOutputs[id] = std::move(out);
    }
    if (m_mode != GameMode::Halted)
        guardCollisions(predicted);
    if (keepOut)
        keepOutOfBall(*keepOut, predicted, limits);
    for (auto &[id, out] : m_lastOutputs) {
        out.command = finish(out.command);
        commands.push_back(out.command);
    }
    const qint64 afterAi = m_wall.nsecsElapsed();

    if (m_sink) {
        m_sink->sendCommands(commands);
        for (const auto &c : commands)
            ++m_radio[c.robot].sent;
    }
    for (const auto &[id, out] : m_lastOutputs) {
        // What the robot was told, in the field frame, for the next prediction.
        const auto *pr = predicted.robot(id);
        Eigen::Vector2d v = Eigen::Vector2d::Zero();
        if (out.fieldVelocity_mps)
            v = *out.fieldVelocity_mps;
        else if (pr && !out.command.halt) {
            const double c = std::cos(pr->orientation_rad), s = std::sin(pr->orientation_rad);
            v = {c * out.command.vx_mps - s * out.command.vy_mps, s * out.command.vx_mps + c * out.command.vy_mps};
        }
        m_predictor.recordCommand(id, takenAt, v, out.command.halt ? 0.0 : out.command.omega_radps);
    }
    const qint64 afterSink = m_wall.nsecsElapsed();

    // Capture → command leaving the sink: the age of the frame when it was
    // taken from the source, plus our own processing.
    // On virtual time the processing is not part of the simulated world's
    // time (and wall-clock jitter would make runs irreproducible): it is
    // reported as the loop time instead.
    const double latency =
        (takenAt - latestCapture) + (m_virtualTime ? 0.0 : static_cast<double>(afterSink - wallStart) * 1e-9);
    m_latency.add(latency);
    m_loopTime.add(static_cast<double>(afterSink - wallStart) * 1e-9);
    m_timings = {static_cast<double>(afterSource - wallStart) / kNsPerUs,
                 static_cast<double>(afterTracking - afterSource) / kNsPerUs,
                 static_cast<double>(afterAi - afterTracking) / kNsPerUs,
                 static_cast<double>(afterSink - afterAi) / kNsPerUs,
                 static_cast<double>(afterSink - wallStart) / kNsPerUs};

    if (tracked.ball) {
        m_ballTrail.push_back(tracked.ball->position_m);
        while (static_cast<int>(m_ballTrail.size()) > m_config.ballTrailLength)
            m_ballTrail.pop_front();
    }

    WorldSnapshot s;
    s.cycle = ++m_cycle;
    s.time_s = takenAt;
    s.mode = m_mode;
    s.sourceName = m_source ? m_source->sourceName() : QStringLiteral("none");
    s.sinkName = m_sink ? m_sink->sinkName() : QStringLiteral("none");
    s.field = m_session ? m_session->scenario().field : m_field;
    s.referee = m_refereeState;
    fillInputStats(s);
    if (keepOut)
        s.ballKeepOut_m = m_config.stopBallDistance_m;
    s.detections = std::move(frames);
    s.tracked = tracked;
    s.predicted = predicted;
    s.predictionHorizon_s = horizon;
    for (RobotId id : knownRobots(predicted)) {
        RobotStatus r;
        r.robot = id;
        if (const auto *tr = tracked.robot(id))
            r.tracked = *tr;
        const auto t = m_tasks.find(id);
        r.task = t != m_tasks.end() ? t->second.name() : QStringLiteral("idle");
        const auto o = m_lastOutputs.find(id);
        if (o != m_lastOutputs.end()) {
            r.target = o->second.target;
            r.path = o->second.path;
            r.arrived = o->second.arrived;
            r.command = o->second.command;
        }
        const auto b = m_radio.find(id);
        if (b != m_radio.end()) {
            r.commandsSent = b->second.sent;
            r.telemetryReceived = b->second.received;
            r.packetLoss = b->second.loss;
            if (b->second.telemetry) {
                const auto &rep = b->second.telemetry->report;
                r.telemetry = b->second.telemetry;
                r.telemetryAge_s = takenAt - b->second.telemetry->receivedAt_s;
                for (int w = 0; w < 4; ++w) {
                    r.commandedWheel_hz[w] = rep.wheelSetpointDeciHz[w] / 10.0;
                    r.measuredWheel_hz[w] = rep.wheelSpeedDeciHz[w] / 10.0;
                }
                r.wheelOdometry = m_kinematics.bodyVelocityFromHall(r.measuredWheel_hz);
                Eigen::Vector4d rim;
                for (int w = 0; w < 4; ++w)
                    rim[w] = m_kinematics.hallHzToRimSpeed(r.measuredWheel_hz[w]);
                r.wheelSlip_mps = m_kinematics.slipResidual(rim);
            }
        }
        s.robots.push_back(std::move(r));
    }
    s.ballTrail.assign(m_ballTrail.begin(), m_ballTrail.end());
    s.timings = m_timings;
    s.latency = summarise(m_latency);
    s.loopTime = summarise(m_loopTime);
    s.frameRate_hz = static_cast<double>(m_frameTimes.size()) / kRateWindow_s;
    s.framesUsed = m_framesUsed;
    s.framesDropped = m_framesDropped;
    if (m_session) {
        s.simulated = true;
        s.simPaused = m_session->paused();
        s.simSpeed = m_session->speedFactor();
        s.truth = m_session->truth();
        s.robotCollisions = m_session->world().robotCollisions();
    }
    publish(std::move(s));
}

void Engine::guardCollisions(const tracking::TrackedWorld &predicted)
{
    // Every tracked robot is an obstacle; ours with an AI velocity may give way.
    std::vector<motion::CollisionGuard::Body> bodies;
    std::vector<RobotId> ids;
    for (const auto &r : predicted.robots) {
        motion::CollisionGuard::Body b;
        b.position_m = r.position_m;
        b.velocity_mps = r.velocity_mps;
        const auto o = m_lastOutputs.find(r.robot);
        if (o != m_lastOutputs.end() && o->second.fieldVelocity_mps) {
            b.velocity_mps = *o->second.fieldVelocity_mps;
            b.driven = true;
        }
        bodies.push_back(b);
        ids.push_back(r.robot);
    }
    std::vector<Eigen::Vector2d> before;
    for (const auto &b : bodies)
        before.push_back(b.velocity_mps);
    if (m_guard.apply(bodies) == 0)
        return;
    for (size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].driven && bodies[i].velocity_mps != before[i])
            task(ids[i]).overrideVelocity(m_lastOutputs[ids[i]], bodies[i].velocity_mps);
}

motion::BallKeepOut::Params Engine::ballKeepOutParams() const
{
    motion::BallKeepOut::Params p;
    p.distance_m = m_config.stopBallDistance_m;
    p.robotRadius_m = m_config.robotRadius_m;
    p.margin_m = m_config.stopBallMargin_m;
    return p;
}

void Engine::keepOutOfBall(const motion::BallKeepOut &keepOut, const tracking::TrackedWorld &predicted,
                           const motion::MotionLimits &limits)
{
    // Last word on the AI's velocities, after the collision guard's
    // sidesteps: nothing closes in on the ball faster than it could stop at
    // the circle. (Manual drive was limited in its task.)
    for (auto &[id, out] : m_lastOutputs) {
        const auto *pr = predicted.robot(id);
        if (!pr || !out.fieldVelocity_mps)
            continue;
        const Eigen::Vector2d v = keepOut.limitVelocity(pr->position_m, *out.fieldVelocity_mps, limits.maxDeceleration_mps2);
        if (v != *out.fieldVelocity_mps)
            task(id).overrideVelocity(out, v);
    }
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

void Engine::setSimPaused(bool paused)
{
    if (!m_session)
        return;
    paused ? m_session->pause() : m_session->resume();
}

void Engine::stepSim()
{
    if (!m_session)
        return;
    m_session->pause();
    m_session->advance(1.0 / m_session->frameRate());
    cycle();
}

void Engine::setSimSpeed(double factor)
{
    if (!m_session)
        return;
    try {
        m_session->setSpeedFactor(factor);
    } catch (const std::invalid_argument &e) {
        Q_EMIT message(QString::fromUtf8(e.what()));
    }
}

void Engine::placeRobot(RobotId robot, double x_m, double y_m, double orientation_rad)
{
    if (!m_session)
        return;
    m_session->placeRobot(robot, {x_m, y_m}, orientation_rad);
    task(robot).resetMotion();
}

void Engine::placeBall(double x_m, double y_m)
{
    if (m_session)
        m_session->placeBall({x_m, y_m});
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
    m_tracker.clear();
    m_predictor.clear();
    m_ballTrail.clear();
    m_frameTimes.clear();
    m_lastCycleTime = -1.0;
}

void Engine::resetSim()
{
    if (!m_session)
        return;
    m_session->reset();
    m_tracker.clear();
    m_predictor.clear();
    m_tasks.clear();
    m_radio.clear();
    m_ballTrail.clear();
    m_lastCycleTime = -1.0;
}

} // namespace ssl::loop
