#pragma once

#include "core/DetectionFrame.h"
#include "loop/CommandPredictor.h"
#include "loop/EngineConfig.h"
#include "loop/World.h"
#include "tracking/Tracker.h"

#include <deque>
#include <vector>

namespace ssl::loop {

// Stage 1: detections → tracked world. The tracker takes every team's
// robots and the ball; across the latency our robots are predicted with the
// commands we sent (CommandPredictor), the other team by the tracker alone.
// Our team and our half come from one place: the referee when it has said
// which half is whose, else the configuration.
class WorldStage
{
public:
    struct Input
    {
        std::vector<DetectionFrame> frames; // the newest of each camera
        double takenAt_s = 0.0;
        double expectedLatency_s = 0.0;     // capture → sink, typical
        GameMode mode = GameMode::Running;
        const std::optional<net::RefereeState> *referee = nullptr;
        FieldGeometry field;
    };

    explicit WorldStage(const EngineConfig &config);
    void setConfig(const EngineConfig &config);

    World step(Input input);
    // What was sent this frame (field frame), for the next prediction.
    void recordCommand(RobotId robot, double sentAt_s, const Eigen::Vector2d &fieldVelocity_mps, double omega_radps);
    // The world without new frames: the last tracked state, read again.
    void reset();

    static FieldSide ourSide(const EngineConfig &config, const std::optional<net::RefereeState> &referee);

    const tracking::Tracker &tracker() const { return m_tracker; }
    tracking::Tracker &tracker() { return m_tracker; }
    std::uint64_t framesUsed() const { return m_framesUsed; }
    double frameRate_hz() const;

private:
    EngineConfig m_config;
    tracking::Tracker m_tracker;
    CommandPredictor m_predictor;
    double m_lastCycleTime = -1.0;
    std::uint64_t m_framesUsed = 0;
    std::deque<double> m_frameTimes; // engine clock of recent frames, for the rate
};

} // namespace ssl::loop
