#pragma once

#include "core/DetectionFrame.h"
#include "tracking/ConstantVelocityFilter.h"
#include "tracking/TrackedWorld.h"
#include "tracking/TrackerConfig.h"

#include <cstdint>
#include <map>
#include <vector>

namespace ssl::tracking {

// Turns detections from any number of cameras into one estimated world
// (thesis 4.3): a Kalman filter per robot (x, y, θ, vx, vy, ω) associated by
// id, and per ball candidate (x, y, vx, vy) associated by gated nearest
// neighbour. Detections are applied in capture-time order, so two cameras
// seeing the same robot in their overlap are fused as two measurements.
// Unseen objects coast with growing uncertainty and are dropped after a
// timeout; a robot detected far from its track several frames in a row (it
// was carried, or re-entered elsewhere) starts a new track.
// world(t) predicts every object to time t — the engine asks for the moment
// its command will take effect, which covers the capture→command latency.
class Tracker
{
public:
    struct Stats
    {
        std::uint64_t framesUsed = 0;
        std::uint64_t framesTooOld = 0;      // older than every filter: discarded
        std::uint64_t robotOutliers = 0;     // detections outside the gate
        std::uint64_t robotTrackResets = 0;
        std::uint64_t robotTracksDropped = 0;
        std::uint64_t ballTracksCreated = 0;
        std::uint64_t ballTracksDropped = 0;
        std::uint64_t lowConfidence = 0;
    };

    explicit Tracker(const TrackerConfig &config = {});
    void setConfig(const TrackerConfig &config);
    const TrackerConfig &config() const { return m_config; }

    // Frames in any order; they are sorted by capture time.
    void update(std::vector<DetectionFrame> frames);
    // Drops tracks unseen for longer than their timeout at time now_s.
    void expire(double now_s);
    void clear();

    // Every track predicted to time_s (filters unchanged). Robots sorted by id;
    // the ball is the confirmed candidate seen most recently.
    TrackedWorld world(double time_s) const;
    double latestCaptureTime() const { return m_latestCapture; }
    const Stats &stats() const { return m_stats; }

private:
    using RobotFilter = ConstantVelocityFilter<3>;
    using BallFilter = ConstantVelocityFilter<2>;
    struct RobotTrack
    {
        RobotFilter filter;
        double lastSeen = 0.0;
        int outliersInRow = 0;
    };
    struct BallTrack
    {
        BallFilter filter;
        double lastSeen = 0.0;
        int hits = 0;
    };

    RobotFilter newRobotFilter() const;
    BallFilter newBallFilter() const;
    void applyRobot(const RobotDetection &d, double t);
    void applyBalls(const std::vector<BallDetection> &balls, double t);

    TrackerConfig m_config;
    std::map<RobotId, RobotTrack> m_robots;
    std::vector<BallTrack> m_balls;
    double m_latestCapture = 0.0;
    Stats m_stats;
};

} // namespace ssl::tracking
