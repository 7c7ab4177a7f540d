#include "tracking/Tracker.h"

#include <algorithm>
#include <cmath>

namespace ssl::tracking {

namespace {
// Initial velocity uncertainty of a new track: an SSL robot's top speed.
constexpr double kInitialVelocityStd_mps = 3.0;
// A frame older than a filter by more than this is not applied to it
// (predicting backwards would corrupt the velocity).
constexpr double kOutOfOrderTolerance_s = 0.005;
} // namespace

Tracker::Tracker(const TrackerConfig &config)
    : m_config(config)
{
}

void Tracker::setConfig(const TrackerConfig &config)
{
    m_config = config;
    clear(); // the noise models live in the filters
}

void Tracker::clear()
{
    m_robots.clear();
    m_balls.clear();
}

Tracker::RobotFilter Tracker::newRobotFilter() const
{
    const double q = m_config.robotAccelerationNoise;
    return RobotFilter({q, q, m_config.robotAngularAccelerationNoise},
                       {m_config.robotPositionNoise_m, m_config.robotPositionNoise_m, m_config.robotOrientationNoise_rad},
                       {false, false, true});
}

Tracker::BallFilter Tracker::newBallFilter() const
{
    const double q = m_config.ballAccelerationNoise;
    return BallFilter({q, q}, {m_config.ballPositionNoise_m, m_config.ballPositionNoise_m});
}

void Tracker::update(std::vector<DetectionFrame> frames)
{
    std::stable_sort(frames.begin(), frames.end(),
                     [](const DetectionFrame &a, const DetectionFrame &b) { return a.captureTime_s < b.captureTime_s; });
    for (const DetectionFrame &f : frames) {
        ++m_stats.framesUsed;
        m_latestCapture = std::max(m_latestCapture, f.captureTime_s);
        for (const RobotDetection &d : f.robots) {
            if (d.confidence < m_config.minConfidence) {
                ++m_stats.lowConfidence;
                continue;
            }
            applyRobot(d, f.captureTime_s);
        }
        applyBalls(f.balls, f.captureTime_s);
    }
}

void Tracker::applyRobot(const RobotDetection &d, double t)
{
    const Eigen::Vector3d z(d.position_m.x(), d.position_m.y(), d.orientation_rad);
    auto it = m_robots.find(d.robot);
    if (it == m_robots.end()) {
        RobotTrack track{newRobotFilter(), t, 0};
        track.filter.initialise(z, t, kInitialVelocityStd_mps);
        m_robots.emplace(d.robot, std::move(track));
        return;
    }
    RobotTrack &track = it->second;
    if (t < track.filter.time() - kOutOfOrderTolerance_s) {
        ++m_stats.framesTooOld;
        return;
    }
    track.filter.predict(t);
    Eigen::Vector3d y = track.filter.innovation(z);
    if (!d.hasOrientation)
        y.z() = 0.0;
    if (y.head<2>().norm() > m_config.robotGate_m) {
        ++m_stats.robotOutliers;
        if (++track.outliersInRow < m_config.outliersToReset)
            return;
        ++m_stats.robotTrackResets;
        track.filter = newRobotFilter();
        track.filter.initialise(z, t, kInitialVelocityStd_mps);
        track.outliersInRow = 0;
        track.lastSeen = t;
        return;
    }
    track.outliersInRow = 0;
    Eigen::Vector3d measured = z;
    if (!d.hasOrientation)
        measured.z() = track.filter.state()[2];
    track.filter.update(measured);
    track.lastSeen = t;
}

void Tracker::applyBalls(const std::vector<BallDetection> &balls, double t)
{
    // Greedy gated nearest neighbour: each detection goes to the closest
    // predicted track not yet updated in this frame.
    std::vector<bool> used(m_balls.size(), false);
    for (const BallDetection &b : balls) {
        if (b.confidence < m_config.minConfidence) {
            ++m_stats.lowConfidence;
            continue;
        }
        int best = -1;
        double bestDistance = m_config.ballGate_m;
        for (size_t i = 0; i < m_balls.size(); ++i) {
            if (used[i] || t < m_balls[i].filter.time() - kOutOfOrderTolerance_s)
                continue;
            const Eigen::Vector4d p = m_balls[i].filter.predictedState(t);
            const double distance = (p.head<2>() - b.position_m).norm();
            if (distance < bestDistance) {
                bestDistance = distance;
                best = static_cast<int>(i);
            }
        }
        if (best < 0) {
            BallTrack track{newBallFilter(), t, 1};
            track.filter.initialise(b.position_m, t, kInitialVelocityStd_mps);
            m_balls.push_back(std::move(track));
            used.push_back(true);
            ++m_stats.ballTracksCreated;
            continue;
        }
        BallTrack &track = m_balls[static_cast<size_t>(best)];
        track.filter.predict(t);
        track.filter.update(b.position_m);
        track.lastSeen = t;
        ++track.hits;
        used[static_cast<size_t>(best)] = true;
    }
}

void Tracker::expire(double now_s)
{
    for (auto it = m_robots.begin(); it != m_robots.end();) {
        if (now_s - it->second.lastSeen > m_config.robotTimeout_s) {
            it = m_robots.erase(it);
            ++m_stats.robotTracksDropped;
        } else {
            ++it;
        }
    }
    const auto stale = [&](const BallTrack &b) { return now_s - b.lastSeen > m_config.ballTimeout_s; };
    const auto removed = std::count_if(m_balls.begin(), m_balls.end(), stale);
    m_stats.ballTracksDropped += static_cast<std::uint64_t>(removed);
    m_balls.erase(std::remove_if(m_balls.begin(), m_balls.end(), stale), m_balls.end());
}

TrackedWorld Tracker::world(double time_s) const
{
    TrackedWorld w;
    w.time_s = time_s;
    w.robots.reserve(m_robots.size());
    for (const auto &[id, track] : m_robots) {
        const auto &f = track.filter;
        // Covariance extrapolated the same way as the state: P + dt²Pv + q dt³/3 (diagonal terms).
        const double dt = std::max(0.0, time_s - f.time());
        const auto &P = f.covariance();
        const double q = m_config.robotAccelerationNoise;
        const double var = 0.5 * (P(0, 0) + P(1, 1) + 2.0 * dt * (P(0, 3) + P(1, 4)) + dt * dt * (P(3, 3) + P(4, 4))) +
                           q * dt * dt * dt / 3.0;
        const auto x = f.predictedState(time_s);
        TrackedRobot r;
        r.robot = id;
        r.position_m = x.head<2>();
        r.orientation_rad = x[2];
        r.velocity_mps = x.segment<2>(3);
        r.angularVelocity_radps = x[5];
        r.positionStd_m = std::sqrt(std::max(var, 0.0));
        r.lastSeen_s = track.lastSeen;
        r.visible = m_latestCapture - track.lastSeen <= m_config.visibleWithin_s;
        w.robots.push_back(r);
    }
    const BallTrack *best = nullptr;
    for (const BallTrack &b : m_balls) {
        if (b.hits < m_config.ballHitsToConfirm)
            continue;
        if (!best || b.lastSeen > best->lastSeen || (b.lastSeen == best->lastSeen && b.hits > best->hits))
            best = &b;
    }
    if (best) {
        const auto &f = best->filter;
        const double dt = std::max(0.0, time_s - f.time());
        const auto &P = f.covariance();
        const double q = m_config.ballAccelerationNoise;
        const double var = 0.5 * (P(0, 0) + P(1, 1) + 2.0 * dt * (P(0, 2) + P(1, 3)) + dt * dt * (P(2, 2) + P(3, 3))) +
                           q * dt * dt * dt / 3.0;
        const auto x = f.predictedState(time_s);
        TrackedBall b;
        b.position_m = x.head<2>();
        b.velocity_mps = x.tail<2>();
        b.positionStd_m = std::sqrt(std::max(var, 0.0));
        b.lastSeen_s = best->lastSeen;
        b.visible = m_latestCapture - best->lastSeen <= m_config.visibleWithin_s;
        w.ball = b;
    }
    return w;
}

} // namespace ssl::tracking
