#pragma once

#include "core/DetectionFrame.h"
#include "core/FieldGeometry.h"
#include "sim/DetectionSimulator.h"
#include "sim/VisionRealism.h"
#include "sim/WorldTruth.h"

#include <Eigen/Core>

#include <QString>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace ssl::sim {

// SSL-Vision as several cameras over one field: the field (to its walls) is
// split into 1, 2 or 4 equal parts, each camera sees its part plus an overlap,
// and each captures one DetectionFrame per call with its own camera id and
// frame counter. Per object and camera: DetectionNoise's miss probability,
// plus VisionRealism's edge miss inside the edge band of the camera's view;
// Gaussian noise with the camera's σ. False balls appear at a rate per camera.
// Sent time is capture + latency ± jitter, never before the camera's previous
// frame's (a camera's frames stay in order). Seeded: a run is repeatable.
class CameraSplitDetector
{
public:
    struct View
    {
        Eigen::Vector2d min_m, max_m; // what the camera sees (its part + overlap)
    };

    // Throws std::invalid_argument for a camera count other than 1, 2, 4 or a negative knob.
    CameraSplitDetector(const FieldGeometry &field, const DetectionNoise &noise, const VisionRealism &realism,
                        std::uint64_t seed = 1);

    // One frame per camera of the world as it is now (truth.time_s is the capture time).
    std::vector<DetectionFrame> detect(const WorldTruth &truth);

    int cameraCount() const { return static_cast<int>(m_views.size()); }
    const View &view(int camera) const { return m_views[static_cast<size_t>(camera)]; }
    double noiseOf(int camera) const;
    const DetectionNoise &noise() const { return m_noise; }
    const VisionRealism &realism() const { return m_realism; }
    void setNoise(const DetectionNoise &noise, const VisionRealism &realism); // same checks as the constructor

    static bool validate(const DetectionNoise &noise, const VisionRealism &realism, QString *error);

private:
    bool sees(int camera, const Eigen::Vector2d &p) const;
    bool nearEdge(int camera, const Eigen::Vector2d &p) const;

    FieldGeometry m_field;
    DetectionNoise m_noise;
    VisionRealism m_realism;
    std::vector<View> m_views;
    std::vector<std::uint32_t> m_frameNumbers;
    std::vector<double> m_lastSent;
    std::optional<double> m_previousCapture_s;
    std::mt19937_64 m_rng;
};

} // namespace ssl::sim
