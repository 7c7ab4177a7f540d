#pragma once

#include "sim/WorldTruth.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/FrameSource.h"

#include <chrono>
#include <functional>

namespace ssl::sim {

// The simulator's synthetic camera as a frame source: every grab renders
// the world `world(frameNumber)` gives (with its ground truth attached).
// Endless unless frameLimit > 0; paced to frameRate_hz (0 = as fast as it renders).
class SyntheticFrameSource : public vision::FrameSource
{
public:
    using WorldProvider = std::function<WorldTruth(std::uint64_t frameNumber)>;

    SyntheticFrameSource(SyntheticCamera camera, WorldProvider world, std::uint64_t frameLimit = 0,
                         double frameRate_hz = 0.0);

    QString name() const override { return QStringLiteral("synthetic camera %1").arg(m_camera.cameraId()); }
    bool isLive() const override { return true; }
    bool open(QString &) override { return true; }
    void close() override {}
    Grab grab(vision::Frame &out, QString &error) override;
    // SyntheticCamera::setExposure from the next grab on.
    bool setExposure(double factor, QString &) override
    {
        m_camera.setExposure(factor);
        return true;
    }
    bool setWhiteBalance(double blue, double red, QString &) override
    {
        m_camera.setWhiteBalance(blue, red);
        return true;
    }

    const SyntheticCamera &camera() const { return m_camera; }
    // What the last grabbed frame really shows (vision frames carry no truth:
    // vision never depends on the simulator).
    const std::vector<ObjectTruth> &lastTruth() const { return m_lastTruth; }

private:
    SyntheticCamera m_camera;
    WorldProvider m_world;
    std::uint64_t m_limit;
    double m_period_s;
    std::uint64_t m_next = 0;
    std::vector<ObjectTruth> m_lastTruth;
    std::chrono::steady_clock::time_point m_due{};
};

} // namespace ssl::sim
