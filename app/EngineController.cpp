#include "EngineController.h"

#include "loop/Engine.h"
#include "loop/LogReplaySource.h"
#include "loop/Match.h"
#include "sim/MatchScenario.h"
#include "loop/SimulatedVisionSource.h"
#include "net/RefereeReceiver.h"
#include "net/XBeeSerialLink.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionDetectionSource.h"

#include <stdexcept>

#include <QPointer>
#include <QThread>

namespace ssl::app {

EngineController::EngineController(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<loop::WorldSnapshotPtr>("ssl::loop::WorldSnapshotPtr");
}

EngineController::~EngineController()
{
    shutdown();
}

template <class F>
void EngineController::post(F &&f)
{
    if (!m_engine)
        return;
    loop::Engine *engine = m_engine;
    QMetaObject::invokeMethod(
        engine, [engine, f = std::forward<F>(f)]() mutable { f(*engine); }, Qt::QueuedConnection);
}

template <class F>
void EngineController::blocking(F &&f) const
{
    if (!m_engine)
        return;
    loop::Engine *engine = m_engine;
    if (!m_thread || QThread::currentThread() == m_thread)
        f(*engine);
    else
        QMetaObject::invokeMethod(engine, [engine, &f] { f(*engine); }, Qt::BlockingQueuedConnection);
}

void EngineController::install(QThread *thread, loop::Engine *engine)
{
    m_thread = thread;
    m_engine = engine;
    connect(m_thread, &QThread::finished, m_engine, &QObject::deleteLater);
    connect(m_engine, &loop::Engine::snapshotReady, this, [this](const loop::WorldSnapshotPtr &s) {
        m_latest = s;
        Q_EMIT snapshotUpdated(s);
    });
    connect(m_engine, &loop::Engine::message, this, &EngineController::message);
    connect(m_engine, &loop::Engine::wheelTestChanged, this, &EngineController::wheelTestUpdated);
    post([folder = m_robotConfigFolder](loop::Engine &e) {
        e.setRobotConfigFolder(folder);
        e.start();
    });
}

bool EngineController::startLive(const QString &sourceSpec, const QString &sinkSpec,
                                 const loop::PortFactory::SourceOptions &options, const loop::EngineConfig &config,
                                 QString *error)
{
    // A fresh engine on a fresh thread; its sockets are created there.
    auto *thread = new QThread(this);
    thread->setObjectName(QStringLiteral("engine"));
    loop::EngineConfig ours = config;
    ours.ourTeam = m_ourTeam;
    ours.motionMode = m_motionMode;
    ours.playbook = m_playbook;
    auto *engine = new loop::Engine(ours);
    engine->moveToThread(thread);
    thread->start();
    QString why;
    std::shared_ptr<net::XBeeSerialLink> radio;
    std::shared_ptr<net::LogPlayer> logPlayer;
    bool ok = false;
    const bool referee = m_refereeOn;
    const QString refereeEndpoint = m_refereeEndpoint;
    QString refereeWhy;
    QMetaObject::invokeMethod(
        engine,
        [&] {
            const auto source = loop::PortFactory::createSource(sourceSpec, options, &why);
            if (!source)
                return;
            const auto sink = loop::PortFactory::createSink(sinkSpec, nullptr, &why, ours.ourTeam);
            if (!sink)
                return;
            loop::PortFactory::attach(*engine, *source);
            engine->setSink(sink->sink);
            radio = sink->radio;
            if (source->log)
                logPlayer = source->log->playerPtr();
            if (referee) {
                // The referee was on: keep it on (a failure here is reported, not fatal).
                if (auto r = loop::PortFactory::createReferee(refereeEndpoint, &refereeWhy))
                    engine->setReferee(std::move(r));
            }
            ok = true;
        },
        Qt::BlockingQueuedConnection);
    if (!ok) {
        // Drop the half-built engine on its own thread; the running loop stays.
        QMetaObject::invokeMethod(
            engine, [engine] { engine->setSource(nullptr); engine->setSink(nullptr); }, Qt::BlockingQueuedConnection);
        connect(thread, &QThread::finished, engine, &QObject::deleteLater);
        thread->quit();
        thread->wait();
        delete thread;
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    shutdown();
    m_sourceSpec = sourceSpec;
    m_sinkSpec = sinkSpec;
    m_radio = std::move(radio);
    m_source = Source::SimDetections;
    m_latest.reset(); // the old loop's picture is not this one's
    install(thread, engine);
    setLogPlayer(std::move(logPlayer));
    if (!refereeWhy.isEmpty())
        Q_EMIT message(refereeWhy);
    Q_EMIT message(QStringLiteral("source %1, sink %2").arg(sourceSpec, sinkSpec));
    return true;
}

bool EngineController::setSinkSpec(const QString &spec, QString *error)
{
    if (!m_engine) {
        if (error)
            *error = QStringLiteral("the loop is not running");
        return false;
    }
    QString why;
    bool ok = false;
    std::shared_ptr<net::XBeeSerialLink> radio;
    auto session = m_session;
    const Team team = m_ourTeam;
    blocking([&](loop::Engine &e) {
        const auto sink = loop::PortFactory::createSink(spec, session, &why, team);
        if (!sink)
            return;
        e.setSink(sink->sink);
        radio = sink->radio;
        ok = true;
    });
    if (!ok) {
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    auto old = std::move(m_radio);
    m_radio = std::move(radio);
    // The old radio's serial port closes on the engine thread.
    if (old)
        post([old](loop::Engine &) mutable { old.reset(); });
    m_sinkSpec = spec;
    return true;
}

bool EngineController::setReferee(bool on, const QString &endpoint, QString *error)
{
    if (!m_engine) {
        m_refereeOn = on;
        m_refereeEndpoint = endpoint;
        return true;
    }
    QString why;
    bool ok = false;
    blocking([&](loop::Engine &e) {
        if (!on) {
            e.setReferee(nullptr);
            ok = true;
            return;
        }
        if (auto r = loop::PortFactory::createReferee(endpoint, &why)) {
            e.setReferee(std::move(r));
            ok = true;
        }
    });
    if (!ok) {
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    m_refereeOn = on;
    m_refereeEndpoint = endpoint;
    return true;
}

std::vector<net::RadioLinkQuality> EngineController::linkQuality() const
{
    std::vector<net::RadioLinkQuality> out;
    if (!m_radio)
        return out;
    auto radio = m_radio;
    blocking([&](loop::Engine &) { out = radio->linkQuality(); });
    return out;
}

void EngineController::startSimulation(const sim::Scenario &scenario, Source source, const loop::EngineConfig &config)
{
    shutdown();
    m_scenario = scenario;
    m_source = source;
    sim::SimulationSession::Options options;
    if (source == Source::SimCameras)
        options.output = sim::SimulationSession::Output::CameraFrames;
    // The thesis's cameras (1.2.2): 780 × 580 at 60 fps, one over each half.
    options.rig.width_px = 780;
    options.rig.height_px = 580;
    m_session = std::make_shared<sim::SimulationSession>(scenario, options);
    m_realism = sim::SimRealism::of(scenario);
    if (source == Source::SimCameras) {
        const vision::ThresholdsLoad th = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath());
        if (!th.thresholds)
            throw std::runtime_error(th.error.toStdString());
        m_vision = std::make_shared<loop::SimulatedVisionSource>(m_session, *th.thresholds);
    }
    loop::EngineConfig ours = config;
    if (scenario.ourTeam)
        m_ourTeam = *scenario.ourTeam;
    ours.ourTeam = m_ourTeam;
    ours.motionMode = m_motionMode;
    ours.playbook = m_playbook;
    ours.ourSide = scenario.ourSide.value_or(ours.ourSide);
    m_engine = new loop::Engine(ours);
    m_engine->useSimulation(m_session);
    if (m_vision)
        m_engine->setSource(m_vision);
    auto *engine = m_engine;
    m_engine = nullptr;
    auto *thread = new QThread(this);
    thread->setObjectName(QStringLiteral("engine"));
    engine->moveToThread(thread);
    thread->start();
    m_sourceSpec = source == Source::SimCameras ? QStringLiteral("sim-frames") : QStringLiteral("sim");
    m_sinkSpec = QStringLiteral("simulator");
    install(thread, engine);
    setLogPlayer(nullptr);
    Q_EMIT simRealismChanged(m_realism);
    if (m_refereeOn) {
        QString why;
        const bool on = true;
        m_refereeOn = false;
        setReferee(on, m_refereeEndpoint, &why);
    }
}

void EngineController::shutdown()
{
    if (!m_engine)
        return;
    // Stop the timer on the engine's own thread, then end the thread; the
    // engine is deleted there by finished → deleteLater.
    // Ports (sockets, serial ports) are released there too.
    m_radio.reset();
    m_vision.reset();
    QMetaObject::invokeMethod(
        m_engine,
        [e = m_engine, match = m_match] {
            if (match)
                match->reset(); // its opponent engine and hook go first, on this thread
            e->stop();
            e->setReferee(nullptr);
            e->setCycleHook({});
            e->setClock({});
            e->setSource(nullptr);
            e->setSink(nullptr);
        },
        Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_engine = nullptr;
    m_session.reset();
    m_vision.reset();
    m_match.reset();
    m_matchOpponent.reset();
    m_simRefereeOn = false;
}

void EngineController::setLogPlayer(std::shared_ptr<net::LogPlayer> player)
{
    if (player == m_logPlayer)
        return;
    m_logPlayer = std::move(player);
    Q_EMIT logPlayerChanged();
}

std::optional<vision::VisionSnapshot> EngineController::visionSnapshot(int cameraId, double scale) const
{
    if (!m_vision)
        return std::nullopt;
    return m_vision->snapshot(cameraId, scale);
}

std::vector<int> EngineController::cameraIds() const
{
    return m_vision ? m_vision->cameraIds() : std::vector<int>{};
}

void EngineController::requestLiveVisionSnapshot(int cameraId, double scale)
{
    if (m_vision)
        return; // simulator cameras: visionSnapshot() reads them directly
    QPointer<EngineController> self(this);
    post([self, cameraId, scale](loop::Engine &e) {
        const auto *v = dynamic_cast<const vision::VisionDetectionSource *>(e.source());
        if (!v)
            return;
        const std::vector<int> ids = v->cameraIds();
        std::optional<vision::VisionSnapshot> s = v->snapshot(cameraId, scale);
        QMetaObject::invokeMethod(
            self.data(),
            [self, ids, s] {
                if (!self)
                    return;
                Q_EMIT self->liveCameraIds(ids);
                if (s && !s->image.empty())
                    Q_EMIT self->liveVisionSnapshot(*s);
            },
            Qt::QueuedConnection);
    });
}

void EngineController::setThresholds(const vision::ColorThresholds &thresholds)
{
    auto vision = m_vision;
    if (vision) {
        post([vision, thresholds](loop::Engine &) { vision->setThresholds(thresholds); });
        return;
    }
    post([thresholds](loop::Engine &e) {
        if (auto *v = dynamic_cast<vision::VisionDetectionSource *>(e.source()))
            v->setThresholds(thresholds);
    });
}

void EngineController::setVisionConfig(const vision::VisionConfig &config)
{
    auto vision = m_vision;
    if (vision) {
        post([vision, config](loop::Engine &) { vision->runner().setConfig(config); });
        return;
    }
    post([config](loop::Engine &e) {
        if (auto *v = dynamic_cast<vision::VisionDetectionSource *>(e.source()))
            v->setConfig(config);
    });
}

template <class F>
void EngineController::editVisionConfig(F edit)
{
    auto apply = [edit](vision::VisionRunner &runner) {
        vision::VisionConfig c = runner.config();
        edit(c);
        runner.setConfig(c);
    };
    auto vision = m_vision;
    if (vision) {
        post([vision, apply](loop::Engine &) { apply(vision->runner()); });
        return;
    }
    post([apply](loop::Engine &e) {
        if (auto *v = dynamic_cast<vision::VisionDetectionSource *>(e.source()))
            apply(v->runner());
    });
}

void EngineController::setOnlineColorUpdate(bool on)
{
    editVisionConfig([on](vision::VisionConfig &c) { c.onlineColorUpdate = on; });
}

void EngineController::setAutoExposure(bool on)
{
    editVisionConfig([on](vision::VisionConfig &c) { c.autoExposure = on; });
}

void EngineController::setOurTeam(Team team)
{
    m_ourTeam = team;
    post([team](loop::Engine &e) {
        loop::EngineConfig c = e.config();
        c.ourTeam = team;
        e.setConfig(c);
    });
    // The simulation protocol has a port per team: its sink follows our team.
    if (m_sinkSpec.startsWith(QLatin1String("sim-protocol")))
        setSinkSpec(m_sinkSpec);
}

void EngineController::setMotionMode(loop::MotionMode mode)
{
    m_motionMode = mode;
    post([mode](loop::Engine &e) {
        loop::EngineConfig c = e.config();
        c.motionMode = mode;
        e.setConfig(c);
    });
}

void EngineController::setPlaybook(loop::Playbook playbook)
{
    m_playbook = playbook;
    post([playbook](loop::Engine &e) {
        loop::EngineConfig c = e.config();
        c.playbook = playbook;
        e.setConfig(c);
    });
}

void EngineController::setCalibration(int cameraId, const vision::CameraCalibration &calibration)
{
    QPointer<EngineController> self(this);
    auto vision = m_vision;
    post([self, vision, cameraId, calibration](loop::Engine &e) {
        bool applied = false;
        if (vision)
            applied = vision->setCalibration(cameraId, calibration);
        else if (auto *v = dynamic_cast<vision::VisionDetectionSource *>(e.source()))
            applied = v->setCalibration(cameraId, calibration);
        if (applied)
            return;
        QMetaObject::invokeMethod(
            self.data(),
            [self, cameraId] {
                if (self)
                    Q_EMIT self->message(tr("calibration not applied: the source has no camera %1").arg(cameraId));
            },
            Qt::QueuedConnection);
    });
}

void EngineController::setIntent(const loop::Intent &intent)
{
    post([intent](loop::Engine &e) { e.setIntent(intent); });
}

void EngineController::wheelTest(const loop::WheelRequest &request)
{
    post([request](loop::Engine &e) { e.wheelTest(request); });
}

void EngineController::setRobotConfigFolder(const QString &folder)
{
    m_robotConfigFolder = folder;
    post([folder](loop::Engine &e) { e.setRobotConfigFolder(folder); });
}

void EngineController::setSink(Sink sink)
{
    m_sinkSpec = sink == Sink::Simulator ? QStringLiteral("simulator") : QStringLiteral("none");
    m_radio.reset();
    auto session = m_session;
    post([sink, session](loop::Engine &e) {
        e.setSink(sink == Sink::Simulator ? std::static_pointer_cast<CommandSink>(session) : nullptr);
    });
}

void EngineController::setSimPaused(bool paused)
{
    post([paused](loop::Engine &e) { e.simulator(loop::SimPause{paused}); });
}

void EngineController::stepSim()
{
    post([](loop::Engine &e) { e.simulator(loop::SimStep{}); });
}

void EngineController::setSimSpeed(double factor)
{
    post([factor](loop::Engine &e) { e.simulator(loop::SimSpeed{factor}); });
}

void EngineController::placeRobot(RobotId robot, double x_m, double y_m, double orientation_rad)
{
    post([=](loop::Engine &e) { e.simulator(loop::SimPlaceRobot{robot, {x_m, y_m}, orientation_rad}); });
}

void EngineController::placeBall(double x_m, double y_m)
{
    post([=](loop::Engine &e) { e.simulator(loop::SimPlaceBall{{x_m, y_m}, Eigen::Vector2d::Zero()}); });
}

bool EngineController::setSimRealism(const sim::SimRealism &realism, QString *error)
{
    QString why;
    if (!m_session || !m_engine)
        why = tr("the built-in simulator is not running (source %1): its knobs do nothing").arg(m_sourceSpec);
    else
        sim::SimRealism::validate(realism, &why);
    if (!why.isEmpty()) {
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    auto session = m_session;
    post([session, realism](loop::Engine &e) {
        try {
            session->setRealism(realism);
        } catch (const std::invalid_argument &ex) { // validated above; kept for safety
            Q_EMIT e.message(QString::fromUtf8(ex.what()));
        }
    });
    m_realism = realism;
    Q_EMIT simRealismChanged(m_realism);
    return true;
}

void EngineController::resetSim()
{
    post([](loop::Engine &e) { e.simulator(loop::SimReset{}); });
}

template <class F>
void EngineController::withMatch(F &&f)
{
    if (!m_engine)
        return;
    if (!m_session) {
        Q_EMIT message(tr("the station's referee needs the built-in simulator (a real field has its game controller)"));
        return;
    }
    if (!m_match)
        m_match = std::make_shared<std::unique_ptr<loop::Match>>();
    auto slot = m_match;
    auto session = m_session;
    const sim::Scenario scenario = m_scenario;
    post([slot, session, scenario, f = std::forward<F>(f)](loop::Engine &e) mutable {
        if (!*slot) {
            // The referee alone (no opponent), its rules off until asked for.
            loop::Match::Options o;
            const bool divisionA = scenario.field.length_m > 10.0;
            o.referee = sim::SimRefereeConfig::forDivision(divisionA);
            o.referee.field = scenario.field;
            o.refereeAutomatic = false;
            *slot = std::make_unique<loop::Match>(session, e, o);
            (*slot)->installHook();
        }
        f(**slot, session->time());
    });
}

void EngineController::refereeCommand(net::RefereeState::Command command, std::optional<Eigen::Vector2d> designated_m)
{
    QPointer<EngineController> self(this);
    withMatch([self, command, designated_m](loop::Match &m, double now) {
        const QString refused = m.referee().command(command, designated_m, now);
        m.update();
        if (!refused.isEmpty())
            QMetaObject::invokeMethod(
                self.data(), [self, refused] { if (self) Q_EMIT self->message(refused); }, Qt::QueuedConnection);
    });
}

void EngineController::refereeGoal(Team scorer)
{
    withMatch([scorer](loop::Match &m, double now) {
        m.referee().goal(scorer, now);
        m.update();
    });
}

void EngineController::refereeStage(net::RefereeState::Stage stage)
{
    withMatch([stage](loop::Match &m, double now) {
        m.referee().setStage(stage, now);
        m.update();
    });
}

void EngineController::setSimReferee(bool automatic)
{
    m_simRefereeOn = automatic;
    withMatch([automatic](loop::Match &m, double) {
        m.referee().setAutomatic(automatic);
        if (automatic && m.referee().state().commandCounter == 0)
            m.start(); // the first kickoff
    });
}

void EngineController::startMatch(loop::Playbook opponent, bool divisionA, loop::Playbook ours)
{
    // The match's playbook is ours from now on (startSimulation takes m_playbook).
    m_playbook = ours;
    loop::EngineConfig config;
    config.playbook = ours;
    config.ourSide = m_ourTeam == Team::Blue ? FieldSide::Negative : FieldSide::Positive; // the scenario's sides
    const sim::Scenario scenario = sim::MatchScenario::make(divisionA, 1);
    startSimulation(scenario, Source::SimDetections, config);
    m_match = std::make_shared<std::unique_ptr<loop::Match>>();
    auto slot = m_match;
    auto session = m_session;
    post([slot, session, opponent, divisionA](loop::Engine &e) {
        loop::Match::Options o;
        o.referee = sim::SimRefereeConfig::forDivision(divisionA);
        o.opponent = opponent;
        *slot = std::make_unique<loop::Match>(session, e, o);
        (*slot)->installHook();
        (*slot)->start();
    });
    m_matchOpponent = opponent;
    m_simRefereeOn = true;
    Q_EMIT message(tr("match: %1 (%2) against %3 (%4), division %5")
                       .arg(teamName(m_ourTeam), loop::playbookName(ours),
                            teamName(m_ourTeam == Team::Blue ? Team::Yellow : Team::Blue), loop::playbookName(opponent),
                            divisionA ? QStringLiteral("A") : QStringLiteral("B")));
}

} // namespace ssl::app
