#pragma once

#include "loop/EngineConfig.h"
#include "loop/Intent.h"
#include "loop/WorldSnapshot.h"
#include "sim/Scenario.h"
#include "sim/SimulationSession.h"

#include <QObject>

class QThread;

namespace ssl::loop {
class Engine;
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

    explicit EngineController(QObject *parent = nullptr);
    ~EngineController() override;

    // (Re)starts the loop on the built-in simulator.
    void startSimulation(const sim::Scenario &scenario, const loop::EngineConfig &config = {},
                         const sim::SimulationSession::Options &options = {});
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
    sim::Scenario m_scenario;
    loop::WorldSnapshotPtr m_latest;
};

} // namespace ssl::app
