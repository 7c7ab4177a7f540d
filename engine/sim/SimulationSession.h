#pragma once

#include "core/CommandSink.h"
#include "core/DetectionSource.h"
#include "core/ServiceLink.h"
#include "core/SimulatorControl.h"
#include "net/XBeeStationCodec.h"
#include "sim/CameraSplitDetector.h"
#include "sim/DetectionSimulator.h"
#include "sim/Scenario.h"
#include "sim/SimRealism.h"
#include "sim/WorldSimulator.h"
#include "sim/camera/CameraFrame.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SyntheticCamera.h"

#include <deque>
#include <memory>
#include <random>
#include <optional>
#include <vector>

namespace ssl::sim {

// The built-in simulator as the engine sees it: a DetectionSource (noisy
// detections drawn from the ground truth at the camera rate, or rendered
// camera frames for the vision pipeline) and a CommandSink (commands go over
// the simulated radio, as XBee API bytes, into the robots' firmware; their
// telemetry comes back the same way as from real robots). Time is virtual:
// advance() runs as fast as the CPU allows; advanceWallClock() paces it to
// real time × speed factor and honours pause. Controls for the GUI and tests:
// pause, single step, speed factor, place robot/ball, reset to the scenario.
class SimulationSession : public DetectionSource, public CommandSink, public SimulatorControl, public ServiceLink
{
public:
    enum class Output { Detections, CameraFrames, Both };
    struct Options
    {
        Output output = Output::Detections;
        double frameRate_hz = 60.0;            // detections and camera frames
        CameraRig::Options rig;                // camera mode: the thesis's two cameras by default
        SyntheticCamera::Options camera;       // field is taken from the scenario
        // The scenario's command links per team (delay ± jitter, loss of each
        // sendCommands batch) before the radio. Off for the protocol server,
        // which applies them per RobotControl itself.
        bool commandLinks = true;
    };

    explicit SimulationSession(const Scenario &scenario, const Options &options);
    explicit SimulationSession(const Scenario &scenario) : SimulationSession(scenario, Options{}) {}

    // Time.
    void advance(double simSeconds);          // regardless of pause
    void advanceWallClock(double elapsed_s);  // elapsed × speed factor, nothing while paused
    void step() { advance(m_world->config().physicsStep_s); }
    void pause() { m_paused = true; }
    void resume() { m_paused = false; }
    bool paused() const { return m_paused; }
    // Throws std::invalid_argument outside (0, 100].
    void setSpeedFactor(double factor);
    double speedFactor() const { return m_speed; }
    double time() const { return m_world->time(); }
    double frameRate() const { return m_options.frameRate_hz; }
    PixelFormat cameraFormat() const { return m_options.camera.format; }
    Output output() const { return m_options.output; }

    // Scene.
    void placeRobot(RobotId id, const Eigen::Vector2d &position, double orientation);
    void placeBall(const Eigen::Vector2d &position, const Eigen::Vector2d &velocity = Eigen::Vector2d::Zero());
    void reset(); // back to the scenario's start (same seed, fresh firmware), with the realism in use
    // The realism knobs (simulator dock), from the next step; they stay over
    // reset(). Throws std::invalid_argument (SimRealism::validate's message)
    // and keeps the last good ones.
    void setRealism(const SimRealism &realism);
    SimRealism realism() const { return SimRealism::of(m_scenario); }
    WorldSimulator &world() { return *m_world; }
    WorldTruth truth() const { return m_world->truth(); }
    const Scenario &scenario() const { return m_scenario; }
    const CameraRig *rig() const { return m_rig ? &*m_rig : nullptr; }

    // DetectionSource
    QString sourceName() const override { return QStringLiteral("simulator"); }
    std::vector<DetectionFrame> takeDetections() override;
    std::vector<CameraFrame> takeCameraFrames();
    // A rendering camera's exposure factor (SyntheticCamera::setExposure) from the next frame on; false: no such camera.
    bool setCameraExposure(int cameraId, double factor);
    bool setCameraWhiteBalance(int cameraId, double blue, double red); // SyntheticCamera::setWhiteBalance

    // CommandSink
    QString sinkName() const override { return QStringLiteral("simulator radio"); }
    void sendCommands(const std::vector<RobotCommand> &commands) override;
    std::vector<RobotTelemetry> takeTelemetry() override;
    // Ball contact at each robot's dribbler, as the simulation protocol reports it.
    std::optional<SinkFeedback> feedback() const override;

    // ServiceLink: gains and step tests over the same simulated radio.
    bool sendServiceMessage(RobotId robot, const std::vector<std::uint8_t> &message) override;
    std::vector<ReceivedStepChunk> takeStepChunks() override { return m_codec.takeStepChunks(); }

    // SimulatorControl: everything.
    unsigned simulatorCapabilities() const override { return Pause | Step | Speed | PlaceRobot | PlaceBall | Reset; }
    void setSimulatorPaused(bool p) override { p ? pause() : resume(); }
    bool simulatorPaused() const override { return paused(); }
    void stepSimulator() override;
    void setSimulatorSpeed(double factor) override { setSpeedFactor(factor); }
    double simulatorSpeed() const override { return speedFactor(); }
    bool placeSimulatedRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad) override
    {
        placeRobot(robot, position_m, orientation_rad);
        return true;
    }
    bool placeSimulatedBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps) override
    {
        placeBall(position_m, velocity_mps);
        return true;
    }
    void resetSimulator() override { reset(); }
    const net::XBeeStationCodec &radioCodec() const { return m_codec; }

private:
    void build();
    void produceFrames();
    void deliverCommands(); // what the command links let through by now


    Scenario m_scenario;
    Options m_options;
    std::unique_ptr<WorldSimulator> m_world;
    std::optional<DetectionSimulator> m_detector;
    std::optional<CameraSplitDetector> m_cameraSplit; // the scenario's vision realism, when it asks for any
    std::optional<CameraRig> m_rig;
    std::vector<SyntheticCamera> m_cameras;
    net::XBeeStationCodec m_codec{&WorldSimulator::moduleAddress};
    double m_nextFrame_s = 0.0;
    std::uint64_t m_frameNumber = 0;
    std::vector<DetectionFrame> m_detections;
    std::vector<CameraFrame> m_frames;
    std::vector<RobotTelemetry> m_telemetry;
    bool m_paused = false;
    double m_speed = 1.0;
    double m_wallDebt_s = 0.0; // paced time not yet simulated (less than one step)
    struct LinkBatch
    {
        double deliverAt_s;
        std::vector<RobotCommand> commands;
    };
    std::deque<LinkBatch> m_links[2]; // blue, yellow
    std::mt19937_64 m_linkRng;
};

} // namespace ssl::sim
