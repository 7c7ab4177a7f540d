#include "sim/DetectionSimulator.h"

#include "core/Angle.h"
#include <cmath>

namespace ssl::sim {

DetectionSimulator::DetectionSimulator(const DetectionNoise &noise, std::uint64_t seed, int cameraId)
    : m_noise(noise)
    , m_rng(seed)
    , m_cameraId(cameraId)
{
}

DetectionFrame DetectionSimulator::detect(const WorldTruth &truth)
{
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    DetectionFrame f;
    f.frameNumber = m_frame++;
    f.cameraId = m_cameraId;
    f.captureTime_s = truth.time_s;
    f.sentTime_s = truth.time_s + m_noise.latency_s;
    for (const RobotTruth &r : truth.robots) {
        // Draw every number whether or not the robot is missed, so the noise a
        // robot gets does not depend on the others' misses.
        const double miss = unit(m_rng), nx = gauss(m_rng), ny = gauss(m_rng), na = gauss(m_rng);
        if (miss < m_noise.missProbability)
            continue;
        RobotDetection d;
        d.robot = r.robot;
        d.position_m = r.position_m + m_noise.position_m * Eigen::Vector2d(nx, ny);
        d.orientation_rad = wrapAngle(r.orientation_rad + m_noise.orientation_rad * na);
        d.height_m = r.height_m;
        f.robots.push_back(d);
    }
    if (truth.ball) {
        const double miss = unit(m_rng), nx = gauss(m_rng), ny = gauss(m_rng);
        if (miss >= m_noise.missProbability) {
            BallDetection b;
            b.position_m = truth.ball->position_m.head<2>() + m_noise.position_m * Eigen::Vector2d(nx, ny);
            b.height_m = truth.ball->position_m.z();
            f.balls.push_back(b);
        }
    }
    return f;
}

} // namespace ssl::sim
