#pragma once

#include "core/DetectionSource.h"
#include "sim/camera/PixelFormat.h"
#include "vision/VisionConfig.h"
#include "vision/VisionPipeline.h"
#include "vision/VisionSnapshot.h"

#include <memory>
#include <mutex>
#include <vector>

namespace ssl::sim {
class SimulationSession;
}

namespace ssl::loop {

// The whole camera path on the simulator: the session renders its synthetic
// camera frames, one vision pipeline per camera turns them into detections
// (calibrated with the synthetic camera's own model), and the tracker fuses
// the cameras. The session must produce camera frames (Output::CameraFrames
// or Both). Keeps the latest frame of each camera for the tuning panel.
class SimulatedVisionSource : public DetectionSource
{
public:
    SimulatedVisionSource(std::shared_ptr<sim::SimulationSession> session, const vision::ColorThresholds &thresholds,
                          const vision::VisionConfig &config = {});

    QString sourceName() const override { return QStringLiteral("simulated cameras + vision"); }
    std::vector<DetectionFrame> takeDetections() override;

    // Built on a worker thread; the next frames use them when ready.
    void setThresholds(const vision::ColorThresholds &thresholds);
    const vision::ColorThresholds &thresholds() const { return m_thresholds; }
    // The latest frame of a camera, down-scaled (for the panel); empty image
    // before the first frame. Thread-safe.
    vision::VisionSnapshot snapshot(int cameraId, double scale) const;
    std::vector<int> cameraIds() const;
    double lastVisionTime_us() const { return m_lastVision_us; }

private:
    std::shared_ptr<sim::SimulationSession> m_session;
    vision::ColorThresholds m_thresholds;
    std::vector<std::unique_ptr<vision::VisionPipeline>> m_pipelines;
    mutable std::mutex m_latestMutex;
    std::vector<vision::VisionSnapshot> m_latest; // per pipeline, image as rendered
    std::vector<sim::PixelFormat> m_formats;      // of each latest image
    double m_lastVision_us = 0.0;
};

} // namespace ssl::loop
