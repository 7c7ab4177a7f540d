#pragma once

#include "core/DetectionFrame.h"
#include "sim/WorldTruth.h"

#include <cstdint>
#include <random>

namespace ssl::sim {

struct DetectionNoise
{
    double position_m = 0.002;        // σ of each coordinate
    double orientation_rad = 0.01;    // σ
    double missProbability = 0.0;     // an object is not detected in a frame
    double latency_s = 0.0;           // capture → sent
};

// The cheap mode of the simulator: detections drawn from the ground truth
// with Gaussian noise and misses, no rendering. For AI tests and large runs.
class DetectionSimulator
{
public:
    explicit DetectionSimulator(const DetectionNoise &noise = {}, std::uint64_t seed = 1, int cameraId = 0);

    DetectionFrame detect(const WorldTruth &truth);
    const DetectionNoise &noise() const { return m_noise; }
    void setNoise(const DetectionNoise &n) { m_noise = n; }

private:
    DetectionNoise m_noise;
    std::mt19937_64 m_rng;
    int m_cameraId;
    std::uint32_t m_frame = 0;
};

} // namespace ssl::sim
