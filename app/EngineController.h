#pragma once

#include "loop/EngineConfig.h"
#include "loop/Intent.h"
#include "loop/WorldSnapshot.h"
#include "sim/Scenario.h"
#include "sim/SimulationSession.h"
#include "vision/ColorThresholds.h"
#include "vision/VisionSnapshot.h"

#include <QObject>

class QThread;

namespace ssl::loop {
class Engine;
class SimulatedVisionSource;
}

namespace ssl::app {

// Owns the engine thread: creates the Engine with its ports, moves it onto a
// QThread and tears both down (finished → deleteLater). The GUI talks to the
// engine only through this object, whose calls are queued onto the engine
// thread as value types; snapshots come back as queued signals and the
// latest one is kept here for widgets that poll.
class EngineController : public QObject
{
    Q_OBJECT
public:
    enum class Sink { Simulator, None };
    // Where the loop's detections come from on the simulator: its noisy
    // detections directly, or its rendered camera frames through vision.
    enum class Source { SimDetections, SimCameras };

    explicit EngineController(QObject *parent = nullptr);
    ~EngineController() override;

    // (Re)starts the loop on the built-in simulator.
    // Throws std::runtime_error when the cameras cannot be set up (bad thresholds file).
    void startSimulation(const sim::Scenario &scenario, Source source = Source::SimDetections,
                         const loop::EngineConfig &config = {});
    Source source() const { return m_source; }
    // Camera path only: the latest frame of a camera for the tuning panel
    // (thread-safe read), the cameras, and new thresholds for the pipelines.
    std::optional<vision::VisionSnapshot> visionSnapshot(int cameraId, double scale) const;
    std::vector<int> cameraIds() const;
    void setThresholds(const vision::ColorThresholds &thresholds);
    void shutdown();
    bool running() const { return m_engine != nullptr; }
    const sim::Scenario &scenario() const { return m_scenario; }
    loop::WorldSnapshotPtr latest() const { return m_latest; }

    void setIntent(const loop::Intent &intent);
    void halt() { setIntent(loop::HaltIntent{}); }
    void stopGame() { setIntent(loop::StopIntent{}); }
    void resume() { setIntent(loop::ResumeIntent{}); }
    void setSink(Sink sink);
    void setSimPaused(bool paused);
    void stepSim();
    void setSimSpeed(double factor);
    void placeRobot(RobotId robot, double x_m, double y_m, double orientation_rad);
    void placeBall(double x_m, double y_m);
    void resetSim();

Q_SIGNALS:
    void snapshotUpdated(ssl::loop::WorldSnapshotPtr snapshot);
    void message(const QString &text);

private:
    template <class F>
    void post(F &&f);

    QThread *m_thread = nullptr;
    loop::Engine *m_engine = nullptr;
    std::shared_ptr<sim::SimulationSession> m_session;
    std::shared_ptr<loop::SimulatedVisionSource> m_vision;
    Source m_source = Source::SimDetections;
    sim::Scenario m_scenario;
    loop::WorldSnapshotPtr m_latest;
};

} // namespace ssl::app
