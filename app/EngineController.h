#pragma once

#include "loop/EngineConfig.h"
#include "loop/Playbook.h"
#include "net/RefereeState.h"
#include "loop/Intent.h"
#include "loop/PortFactory.h"
#include "loop/WheelTestReport.h"
#include "loop/WheelTestRequest.h"
#include "loop/WorldSnapshot.h"
#include "sim/Scenario.h"
#include "sim/SimRealism.h"
#include "sim/SimulationSession.h"
#include "vision/CameraCalibration.h"
#include "vision/ColorThresholds.h"
#include "vision/VisionConfig.h"
#include "vision/VisionSnapshot.h"

#include <QObject>

class QThread;

namespace ssl::loop {
class Engine;
class Match;
class SimulatedVisionSource;
}
namespace ssl::net {
class LogPlayer;
struct RadioLinkQuality;
class XBeeSerialLink;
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
    // (Re)starts the loop on a live or replayed source (PortFactory specs:
    // camera:SPEC, ssl-vision[:ADDR:PORT], log:FILE) with a sink spec (none,
    // grsim[:ADDR:PORT], radio:PORT[@BAUD]). The ports are built on the new
    // engine thread first: on any error nothing changes (the running loop
    // keeps going) and false comes back with the message.
    bool startLive(const QString &sourceSpec, const QString &sinkSpec,
                   const loop::PortFactory::SourceOptions &options = {}, const loop::EngineConfig &config = {},
                   QString *error = nullptr);
    // Replaces the sink of the running loop (also "simulator" when simulating).
    bool setSinkSpec(const QString &spec, QString *error = nullptr);
    // Attaches (endpoint: ADDR:PORT, empty = 224.5.23.1:10003) or detaches the referee receiver.
    bool setReferee(bool on, const QString &endpoint = {}, QString *error = nullptr);
    bool refereeAttached() const { return m_refereeOn; }
    QString sourceSpec() const { return m_sourceSpec; }
    QString sinkSpec() const { return m_sinkSpec; }
    // Log source only: its player, for the log player panel (thread-safe;
    // the engine thread advances it, the panel plays, pauses and seeks it).
    // Null otherwise; logPlayerChanged() says when it comes or goes.
    std::shared_ptr<net::LogPlayer> logPlayer() const { return m_logPlayer; }
    // Radio sink only: per-robot link quality (queried on the engine thread).
    std::vector<net::RadioLinkQuality> linkQuality() const;
    Source source() const { return m_source; }
    // Camera path only: the latest frame of a camera for the tuning panel
    // (thread-safe read), the cameras, and new thresholds for the pipelines.
    std::optional<vision::VisionSnapshot> visionSnapshot(int cameraId, double scale) const;
    std::vector<int> cameraIds() const;
    void setThresholds(const vision::ColorThresholds &thresholds);
    // The vision pipeline's configuration (patterns, geometry checks) for
    // the camera paths (simulated cameras or camera:), from the next frame.
    void setVisionConfig(const vision::VisionConfig &config);
    // VisionConfig::onlineColorUpdate alone, on the running vision's config (the camera panel's box).
    void setOnlineColorUpdate(bool on);
    // VisionConfig::autoExposure alone, the same way (the camera panel's "Auto exposure" box).
    void setAutoExposure(bool on);
    // A camera's new calibration (the camera panel's fit) for its pipeline,
    // queued onto the engine thread and used from the camera's next frame;
    // an unknown camera or a source without vision is reported by message().
    void setCalibration(int cameraId, const vision::CameraCalibration &calibration);
    // Live camera source (`camera:`): its frames live on the engine thread,
    // so the panel asks for one and gets it back as liveVisionSnapshot().
    // Also reports the live cameras' ids through liveCameraIds().
    void requestLiveVisionSnapshot(int cameraId, double scale);
    void shutdown();
    bool running() const { return m_engine != nullptr; }
    const sim::Scenario &scenario() const { return m_scenario; }
    loop::WorldSnapshotPtr latest() const { return m_latest; }

    void setIntent(const loop::Intent &intent);
    // The wheel workflow (step test, gains): answers come as wheelTestUpdated.
    void wheelTest(const loop::WheelRequest &request);
    // The per-robot wheel configuration folder, for this engine and every one started after.
    void setRobotConfigFolder(const QString &folder);
    // The team the station plays, for this engine and every one started after.
    void setOurTeam(Team team);
    Team ourTeam() const { return m_ourTeam; }
    // Planned trajectories or the thesis's go-to-point, for this and every later engine.
    void setMotionMode(loop::MotionMode mode);
    loop::MotionMode motionMode() const { return m_motionMode; }
    // Who plays our robots (operator, the match AI, the baseline), for this and every later engine.
    void setPlaybook(loop::Playbook playbook);
    loop::Playbook playbook() const { return m_playbook; }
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
    // The built-in simulator's realism knobs (the simulator dock): checked
    // here with the engine's own SimRealism::validate, then applied on the
    // engine thread from the simulator's next step. False with the message
    // (also message()) when refused or when the built-in simulator is not
    // running; the knobs in use stay.
    bool setSimRealism(const sim::SimRealism &realism, QString *error = nullptr);
    // The knobs in use (the scenario's at start, then the last accepted).
    const sim::SimRealism &simRealism() const { return m_realism; }
    bool builtInSimulator() const { return m_session != nullptr; }

    // The station's own referee on the built-in simulator (the referee dock):
    // a game controller operator's commands, goals and stages; its automatic
    // rules on or off (on: the match starts with a kickoff). Without the
    // simulator these do nothing but say so.
    void refereeCommand(net::RefereeState::Command command, std::optional<Eigen::Vector2d> designated_m);
    void refereeGoal(Team scorer);
    void refereeStage(net::RefereeState::Stage stage);
    void setSimReferee(bool automatic);
    bool simRefereeOn() const { return m_simRefereeOn; }
    // A live match: restarts on the match scenario of the division; this
    // engine plays our team with `ours`, a second engine the other team with
    // `opponent`, in the same simulator, the simulator referee on.
    void startMatch(loop::Playbook opponent, bool divisionA = false, loop::Playbook ours = loop::Playbook::Station);
    std::optional<loop::Playbook> matchOpponent() const { return m_matchOpponent; }

Q_SIGNALS:
    void snapshotUpdated(ssl::loop::WorldSnapshotPtr snapshot);
    void wheelTestUpdated(ssl::loop::WheelTestReportPtr report);
    void liveVisionSnapshot(const ssl::vision::VisionSnapshot &snapshot);
    void liveCameraIds(const std::vector<int> &ids);
    void message(const QString &text);
    void logPlayerChanged();
    // The realism knobs in use changed (a new simulation, an accepted change).
    void simRealismChanged(const ssl::sim::SimRealism &realism);

private:
    template <class F>
    void post(F &&f);
    // Runs f on the engine thread and waits (direct when there is no thread).
    template <class F>
    void blocking(F &&f) const;
    void install(QThread *thread, loop::Engine *engine);
    // Changes the running vision's config on the engine thread (the window's
    // own vision, else the engine's vision source; nothing without either).
    template <class F>
    void editVisionConfig(F edit);

    QThread *m_thread = nullptr;
    loop::Engine *m_engine = nullptr;
    QString m_robotConfigFolder;
    std::shared_ptr<sim::SimulationSession> m_session;
    std::shared_ptr<loop::SimulatedVisionSource> m_vision;
    Source m_source = Source::SimDetections;
    sim::Scenario m_scenario;
    sim::SimRealism m_realism;
    loop::WorldSnapshotPtr m_latest;
    QString m_sourceSpec = QStringLiteral("sim");
    QString m_sinkSpec = QStringLiteral("simulator");
    bool m_refereeOn = false;
    QString m_refereeEndpoint;
    std::shared_ptr<net::XBeeSerialLink> m_radio; // only read on the engine thread
    std::shared_ptr<net::LogPlayer> m_logPlayer;
    void setLogPlayer(std::shared_ptr<net::LogPlayer> player);
    Team m_ourTeam = Team::Blue;
    loop::MotionMode m_motionMode = loop::MotionMode::Planned;
    loop::Playbook m_playbook = loop::Playbook::Operator;
    // The simulator's referee and match: made, used and destroyed on the engine thread only.
    std::shared_ptr<std::unique_ptr<loop::Match>> m_match;
    bool m_simRefereeOn = false;
    std::optional<loop::Playbook> m_matchOpponent;
    // The match in m_match, made if there is none (engine thread).
    template <class F>
    void withMatch(F &&f);
};

} // namespace ssl::app
