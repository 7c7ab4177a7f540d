#pragma once

#include "core/DetectionSource.h"
#include "vision/VisionRunner.h"

#include <memory>
#include <optional>
#include <vector>

namespace ssl::vision {

// Cameras + vision as the engine's DetectionSource: each camera's frames are
// captured on its own thread (CaptureWorker); takeDetections() — called by
// the engine loop — runs the VisionRunner (the newest frame of each camera
// that has one through its pipeline, ≈ 1 ms per 780 × 580 frame), so it
// never waits for a camera. Per camera, the last VisionResult and the
// capture status are kept for the tuning panel.
class VisionDetectionSource : public DetectionSource
{
public:
    VisionDetectionSource();
    ~VisionDetectionSource() override;

    // Starts capturing. The pipeline's camera id names the camera.
    void addCamera(std::unique_ptr<FrameSource> source, VisionPipeline pipeline,
                   const CaptureWorker::Options &options = {});
    int cameraCount() const { return m_runner->cameraCount(); }
    std::vector<int> cameraIds() const { return m_runner->cameraIds(); }

    QString sourceName() const override { return QStringLiteral("vision"); }
    std::vector<DetectionFrame> takeDetections() override;

    // All cameras (the panel sends new thresholds as a whole); the tables are
    // rebuilt off the engine thread and used from the first frame after.
    void setThresholds(const ColorThresholds &thresholds);
    void setConfig(const VisionConfig &config);
    // False for an unknown camera id.
    bool setCalibration(int cameraId, const CameraCalibration &calibration);

    const VisionResult *lastResult(int cameraId) const { return m_runner->lastResult(cameraId); }
    std::optional<CaptureWorker::Status> status(int cameraId) const { return m_runner->status(cameraId); }
    // What the tuning panel shows of a camera: the last frame as BGR,
    // down-scaled by `scale` (0 < scale ≤ 1; the blobs and pixels stay in
    // camera pixels), its result and the capture status. nullopt before the
    // first frame or for an unknown camera.
    std::optional<VisionSnapshot> snapshot(int cameraId, double scale = 1.0) const
    {
        return m_runner->snapshot(cameraId, scale);
    }
    VisionRunner &runner() { return *m_runner; }

private:
    std::unique_ptr<VisionRunner> m_runner;
};

} // namespace ssl::vision
