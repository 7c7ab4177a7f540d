#pragma once

#include "core/DetectionSource.h"
#include "vision/CaptureWorker.h"
#include "vision/VisionPipeline.h"
#include "vision/VisionSnapshot.h"

#include <memory>
#include <optional>
#include <vector>

namespace ssl::vision {

// Cameras + vision as the engine's DetectionSource: each camera's frames are
// captured on its own thread (CaptureWorker); takeDetections() — called by
// the engine loop — takes the newest frame of each camera that has one and
// runs its pipeline (≈ 1 ms per 780 × 580 frame), so it never waits for a
// camera. Per camera, the last VisionResult and the capture status are kept
// for the tuning panel.
class VisionDetectionSource : public DetectionSource
{
public:
    VisionDetectionSource() = default;
    ~VisionDetectionSource() override;

    // Starts capturing. The pipeline's camera id names the camera.
    void addCamera(std::unique_ptr<FrameSource> source, VisionPipeline pipeline,
                   const CaptureWorker::Options &options = {});
    int cameraCount() const { return static_cast<int>(m_cameras.size()); }
    std::vector<int> cameraIds() const;

    QString sourceName() const override { return QStringLiteral("vision"); }
    std::vector<DetectionFrame> takeDetections() override;

    // All cameras (the panel sends new thresholds as a whole); the tables are
    // rebuilt off the engine thread and used from the first frame after.
    void setThresholds(const ColorThresholds &thresholds);
    void setConfig(const VisionConfig &config);
    // False for an unknown camera id.
    bool setCalibration(int cameraId, const CameraCalibration &calibration);

    const VisionResult *lastResult(int cameraId) const;
    std::optional<CaptureWorker::Status> status(int cameraId) const;
    // The image of the last processed frame (for the panel's live view).
    const cv::Mat *lastImage(int cameraId, ImageFormat *format = nullptr) const;
    // What the tuning panel shows of a camera: the last frame as BGR,
    // down-scaled by `scale` (0 < scale ≤ 1; the blobs and pixels stay in
    // camera pixels), its result and the capture status. nullopt before the
    // first frame or for an unknown camera.
    std::optional<VisionSnapshot> snapshot(int cameraId, double scale = 1.0) const;

private:
    struct Camera
    {
        std::unique_ptr<CaptureWorker> capture;
        std::unique_ptr<VisionPipeline> pipeline;
        std::optional<VisionResult> last;
        cv::Mat lastImage;
        ImageFormat lastFormat = ImageFormat::Bgr;
    };
    Camera *find(int cameraId);
    const Camera *find(int cameraId) const;

    std::vector<Camera> m_cameras;
};

} // namespace ssl::vision
