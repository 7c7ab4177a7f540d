#pragma once

#include "motion/BallKeepOut.h"
#include "motion/CollisionGuard.h"
#include "motion/OmniKinematics.h"
#include "core/CommandSink.h"
#include "core/DetectionSource.h"
#include "loop/CommandPredictor.h"
#include "loop/EngineConfig.h"
#include "loop/Intent.h"
#include "loop/LatencyStats.h"
#include "loop/RobotTask.h"
#include "loop/WorldSnapshot.h"
#include "tracking/Tracker.h"
#include "core/FieldGeometry.h"
#include "net/RefereeState.h"

#include <QElapsedTimer>
#include <QObject>

#include <deque>
#include <functional>
#include <tuple>
#include <map>
#include <memory>

class QTimer;

namespace ssl::sim {
class SimulationSession;
}
namespace ssl::net {
class RefereeReceiver;
}

namespace ssl::loop {

// The match loop: DetectionSource → Tracker → robot tasks (go-to-point …) →
// CommandSink, once per camera frame. It lives on the thread EngineController
// gives it and is driven either by its own timer against the wall clock
// (start()) or, for tests and headless runs, on virtual time (runFor()).
//
// Late frames are dropped, never queued: when several frames of one camera
// are waiting, only the newest is used. Every iteration publishes an
// immutable WorldSnapshot with per-stage timings and the capture→command
// latency, which is also the horizon the tracker predicts to.
//
// All slots are meant to be called through queued connections from the GUI
// thread; none blocks.
class Engine : public QObject
{
    Q_OBJECT
public:
    explicit Engine(const EngineConfig &config = {}, QObject *parent = nullptr);
    ~Engine() override;

    // Ports. A simulation session is source, sink and clock at once; another
    // source or sink can be set afterwards to replace one side (e.g. the
    // simulator's camera frames through vision). A null sink is "none".
    void useSimulation(std::shared_ptr<sim::SimulationSession> session);
    void setSource(std::shared_ptr<DetectionSource> source);
    // The current source (engine thread only).
    DetectionSource *source() const { return m_source.get(); }
    void setSink(std::shared_ptr<CommandSink> sink);
    sim::SimulationSession *simulation() const { return m_session.get(); }

    // Live and replayed sources. The clock is the engine's time when not
    // simulating (a log's replay time; empty: Unix seconds, as SSL-Vision
    // stamps captures). The field is what snapshots show without a
    // simulation (SSL-Vision geometry; default division B). The referee
    // receiver is polled at the top of every cycle: a new HALT → HaltIntent,
    // STOP → StopIntent, any other command → ResumeIntent; its latest state
    // goes into every snapshot. The cycle hook runs at the top of every
    // cycle too (the port factory uses it to follow geometry packets).
    using Clock = std::function<double()>;
    using CycleHook = std::function<void(Engine &)>;
    void setClock(Clock clock);
    void setField(const FieldGeometry &field) { m_field = field; }
    const FieldGeometry &field() const { return m_field; }
    void setReferee(std::shared_ptr<net::RefereeReceiver> referee);
    // One referee state (from the receiver or a log): acts on a new command.
    void applyReferee(const net::RefereeState &state);
    const std::optional<net::RefereeState> &referee() const { return m_refereeState; }
    void setCycleHook(CycleHook hook) { m_hook = std::move(hook); }
    // Forgets what was tracked (robots, ball, trail, command history) but
    // keeps the robots' tasks: for a source whose time jumped (a log seek).
    void resetTracking();

    // Virtual time (simulation only): frame by frame, as fast as the CPU allows.
    void runFor(double seconds);
    // One loop iteration now (polls the source; does nothing more without frames).
    void cycle();

    WorldSnapshotPtr snapshot() const { return m_latest; }
    const tracking::Tracker &tracker() const { return m_tracker; }
    const EngineConfig &config() const { return m_config; }
    GameMode mode() const { return m_mode; }
    double now() const;

public Q_SLOTS:
    void start(); // wall-clock loop on this object's thread
    void stop();
    void setIntent(const ssl::loop::Intent &intent);
    void setConfig(const ssl::loop::EngineConfig &config);
    // Simulator controls (ignored without a simulation).
    void setSimPaused(bool paused);
    void stepSim();
    void setSimSpeed(double factor);
    void placeRobot(ssl::RobotId robot, double x_m, double y_m, double orientation_rad);
    void placeBall(double x_m, double y_m);
    void resetSim();

Q_SIGNALS:
    void snapshotReady(ssl::loop::WorldSnapshotPtr snapshot);
    void message(const QString &text); // for the status bar / log

private:
    struct RadioBook
    {
        std::optional<RobotTelemetry> telemetry;
        std::uint64_t sent = 0;
        std::uint64_t received = 0;
        std::optional<std::uint16_t> lastRxOk;
        std::uint64_t rxOk = 0; // the robot's good-frame count, unwrapped
        // (time, sent, rxOk) at recent reports: loss over the last second.
        std::deque<std::tuple<double, std::uint64_t, std::uint64_t>> window;
        double loss = std::numeric_limits<double>::quiet_NaN();
    };

    void onTimer();
    void process(std::vector<DetectionFrame> frames, double takenAt, qint64 wallStart_ns);
    void absorbTelemetry();
    void sendHalt();
    void guardCollisions(const tracking::TrackedWorld &predicted);
    motion::BallKeepOut::Params ballKeepOutParams() const;
    void keepOutOfBall(const motion::BallKeepOut &keepOut, const tracking::TrackedWorld &predicted,
                       const motion::MotionLimits &limits);
    void publish(WorldSnapshot snapshot);
    void fillInputStats(WorldSnapshot &s) const;
    RobotTask &task(RobotId robot);
    std::vector<RobotId> knownRobots(const tracking::TrackedWorld &world) const;
    RobotCommand finish(RobotCommand command) const;

    EngineConfig m_config;
    motion::OmniKinematics m_kinematics;
    motion::CollisionGuard m_guard;
    std::shared_ptr<sim::SimulationSession> m_session;
    std::shared_ptr<DetectionSource> m_source;
    std::shared_ptr<CommandSink> m_sink;
    tracking::Tracker m_tracker;
    CommandPredictor m_predictor;
    std::map<RobotId, RobotTask> m_tasks;
    std::map<RobotId, RadioBook> m_radio;
    std::map<RobotId, RobotTask::Output> m_lastOutputs;
    GameMode m_mode = GameMode::Running;

    QTimer *m_timer = nullptr;
    QElapsedTimer m_wall;
    qint64 m_lastTick_ns = 0;
    qint64 m_lastPublish_ns = 0;
    double m_lastCycleTime = -1.0;
    std::uint64_t m_cycle = 0;
    bool m_virtualTime = false; // inside runFor(): latency on the simulation clock only, so runs are deterministic
    std::uint64_t m_framesUsed = 0;
    std::uint64_t m_framesDropped = 0;
    double m_lastFrameAt = -1.0;       // engine clock of the last frame (lost-source stop)
    bool m_sourceLostStopSent = false;
    std::deque<double> m_frameTimes; // engine clock of recent frames, for the rate
    std::deque<Eigen::Vector2d> m_ballTrail;
    LatencyStats m_latency;
    LatencyStats m_loopTime;
    StageTimings m_timings;
    WorldSnapshotPtr m_latest;
    Clock m_clock;
    FieldGeometry m_field = FieldGeometry::divisionB();
    std::shared_ptr<net::RefereeReceiver> m_referee;
    std::optional<net::RefereeState> m_refereeState;
    CycleHook m_hook;
};

} // namespace ssl::loop
