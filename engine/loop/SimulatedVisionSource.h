#pragma once

#include "core/DetectionSource.h"
#include "vision/VisionConfig.h"
#include "vision/VisionRunner.h"
#include "vision/VisionSnapshot.h"

#include <memory>
#include <vector>

namespace ssl::sim {
class SimulationSession;
}

namespace ssl::loop {

// The whole camera path on the simulator: the session renders its synthetic
// camera frames, which reach the VisionRunner through the simulator's
// FrameSource (sim::SessionFrameSource, one per camera); one vision pipeline
// per camera (calibrated with the synthetic camera's own model) turns them
// into detections and the tracker fuses the cameras. The session must
// produce camera frames (Output::CameraFrames or Both). Keeps the latest
// frame of each camera for the tuning panel.
class SimulatedVisionSource : public DetectionSource
{
public:
    SimulatedVisionSource(std::shared_ptr<sim::SimulationSession> session, const vision::ColorThresholds &thresholds,
                          const vision::VisionConfig &config = {});

    QString sourceName() const override { return QStringLiteral("simulated cameras + vision"); }
    std::vector<DetectionFrame> takeDetections() override;

    // Built on a worker thread; the next frames use them when ready.
    void setThresholds(const vision::ColorThresholds &thresholds);
    const vision::ColorThresholds &thresholds() const { return m_runner->thresholds(); }
    // Replaces a camera's calibration from the next frame on (false for an unknown camera).
    bool setCalibration(int cameraId, const vision::CameraCalibration &calibration);
    // The latest frame of a camera, down-scaled (for the panel); empty image
    // before the first frame. Thread-safe.
    vision::VisionSnapshot snapshot(int cameraId, double scale) const;
    std::vector<int> cameraIds() const { return m_runner->cameraIds(); }
    double lastVisionTime_us() const { return m_lastVision_us; }
    vision::VisionRunner &runner() { return *m_runner; }

private:
    std::shared_ptr<sim::SimulationSession> m_session;
    std::unique_ptr<vision::VisionRunner> m_runner;
    double m_lastVision_us = 0.0;
};

} // namespace ssl::loop
