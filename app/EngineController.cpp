#include "EngineController.h"

#include "loop/Engine.h"
#include "loop/SimulatedVisionSource.h"
#include "vision/ThresholdsFile.h"

#include <stdexcept>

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

void EngineController::startSimulation(const sim::Scenario &scenario, Source source, const loop::EngineConfig &config)
{
    shutdown();
    m_scenario = scenario;
    m_source = source;
    sim::SimulationSession::Options options;
    if (source == Source::SimCameras)
        options.output = sim::SimulationSession::Output::CameraFrames;
    m_session = std::make_shared<sim::SimulationSession>(scenario, options);
    if (source == Source::SimCameras) {
        const vision::ThresholdsLoad th = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath());
        if (!th.thresholds)
            throw std::runtime_error(th.error.toStdString());
        m_vision = std::make_shared<loop::SimulatedVisionSource>(m_session, *th.thresholds);
    }
    m_engine = new loop::Engine(config);
    m_engine->useSimulation(m_session);
    if (m_vision)
        m_engine->setSource(m_vision);
    m_thread = new QThread(this);
    m_thread->setObjectName(QStringLiteral("engine"));
    m_engine->moveToThread(m_thread);
    connect(m_thread, &QThread::finished, m_engine, &QObject::deleteLater);
    connect(m_engine, &loop::Engine::snapshotReady, this, [this](const loop::WorldSnapshotPtr &s) {
        m_latest = s;
        Q_EMIT snapshotUpdated(s);
    });
    connect(m_engine, &loop::Engine::message, this, &EngineController::message);
    m_thread->start();
    post([](loop::Engine &e) { e.start(); });
}

void EngineController::shutdown()
{
    if (!m_engine)
        return;
    // Stop the timer on the engine's own thread, then end the thread; the
    // engine is deleted there by finished → deleteLater.
    QMetaObject::invokeMethod(m_engine, [e = m_engine] { e->stop(); }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_engine = nullptr;
    m_session.reset();
    m_vision.reset();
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

void EngineController::setThresholds(const vision::ColorThresholds &thresholds)
{
    auto vision = m_vision;
    if (vision)
        post([vision, thresholds](loop::Engine &) { vision->setThresholds(thresholds); });
}

void EngineController::setIntent(const loop::Intent &intent)
{
    post([intent](loop::Engine &e) { e.setIntent(intent); });
}

void EngineController::setSink(Sink sink)
{
    auto session = m_session;
    post([sink, session](loop::Engine &e) {
        e.setSink(sink == Sink::Simulator ? std::static_pointer_cast<CommandSink>(session) : nullptr);
    });
}

void EngineController::setSimPaused(bool paused)
{
    post([paused](loop::Engine &e) { e.setSimPaused(paused); });
}

void EngineController::stepSim()
{
    post([](loop::Engine &e) { e.stepSim(); });
}

void EngineController::setSimSpeed(double factor)
{
    post([factor](loop::Engine &e) { e.setSimSpeed(factor); });
}

void EngineController::placeRobot(RobotId robot, double x_m, double y_m, double orientation_rad)
{
    post([=](loop::Engine &e) { e.placeRobot(robot, x_m, y_m, orientation_rad); });
}

void EngineController::placeBall(double x_m, double y_m)
{
    post([=](loop::Engine &e) { e.placeBall(x_m, y_m); });
}

void EngineController::resetSim()
{
    post([](loop::Engine &e) { e.resetSim(); });
}

} // namespace ssl::app
