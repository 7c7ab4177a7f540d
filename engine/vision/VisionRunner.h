#pragma once

#include "core/DetectionFrame.h"
#include "vision/CameraCalibration.h"
#include "vision/CaptureWorker.h"
#include "vision/ColorThresholds.h"
#include "vision/FrameSource.h"
#include "vision/VisionConfig.h"
#include "vision/VisionPipeline.h"
#include "vision/VisionSnapshot.h"

#include <QString>

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace ssl::vision {

// The one path from frame sources to detections, used by every caller:
// the engine on cameras (VisionDetectionSource), the engine on the
// simulator's rendered frames (loop::SimulatedVisionSource, through a
// FrameSource the simulator implements), the tuning panel on its own
// (widgets::VisionPanelDriver) and `ssl-station vision`.
//
// One pipeline per camera. step() takes the frames each camera has
// (Capture::Threaded: the newest one its CaptureWorker captured, never
// waiting; Capture::Inline: grabbed here, up to Options::maxFramesPerStep
// until the source says NoFrame), runs the pipelines (in parallel across
// cameras when Options::parallel), merges the cameras (CameraMerger) and
// keeps each camera's last frame and result for the tuning panel
// (snapshot(), thread-safe). Thresholds, calibration and config changes
// take effect on the next frame.
class VisionRunner
{
public:
    enum class Capture {
        Threaded, // a CaptureWorker thread grabs; step() takes its newest frame
        Inline,   // step() grabs on the calling thread
    };
    struct Options
    {
        // Inline cameras: frames taken per camera and step (the simulator
        // may have rendered several since the last one; the CLI wants one).
        int maxFramesPerStep = 1;
        // Run the cameras' pipelines on worker threads (all but the last).
        bool parallel = true;
    };
    // What became of one camera in one step.
    struct Event
    {
        enum class Kind {
            GrabError,    // the source reported an error (message)
            End,          // a finite source has no more frames
            ProcessError, // the pipeline rejected the frame (message)
            ExposureRefused, // VisionConfig::autoExposure, and the source cannot set its exposure (message; once)
        };
        int cameraId = 0;
        Kind kind = Kind::GrabError;
        QString message;
        bool live = false; // the source is live (it may come back)
    };
    struct CameraResult
    {
        int cameraId = 0;
        Frame frame;               // the image as captured (shared pixels)
        VisionResult result;       // detections (field metres), timings, blobs, labels
        double grabbedUnix_s = 0.; // wall clock (Unix) when the frame was in hand
    };
    struct Step
    {
        std::vector<CameraResult> cameras; // frame-major: every camera's first frame, then the second …
        std::vector<Event> events;
        DetectionFrame merged;             // CameraMerger over all results of the step
        bool ended = false;                // some camera's source ended
        double wall_us = 0.0;              // time the step took (grab + pipelines), when it had a frame
    };

    VisionRunner(const ColorThresholds &thresholds, const VisionConfig &config = {});
    VisionRunner(const ColorThresholds &thresholds, const VisionConfig &config, const Options &options);
    ~VisionRunner();
    VisionRunner(const VisionRunner &) = delete;
    VisionRunner &operator=(const VisionRunner &) = delete;

    // Adds a camera with its pipeline. Threaded: the capture thread starts
    // (and opens the source, retrying). Inline: the source is opened here;
    // false (and *error) when that fails, and the camera is not added.
    bool addCamera(int cameraId, std::unique_ptr<FrameSource> source, const CameraCalibration &calibration,
                   Capture capture, const CaptureWorker::Options &captureOptions = {}, QString *error = nullptr);
    // The same with a pipeline already made (its id names the camera).
    bool addCamera(VisionPipeline pipeline, std::unique_ptr<FrameSource> source, Capture capture,
                   const CaptureWorker::Options &captureOptions = {}, QString *error = nullptr);
    // Stops every capture thread (idempotent; the destructor does it too).
    void stop();

    int cameraCount() const { return static_cast<int>(m_cameras.size()); }
    std::vector<int> cameraIds() const;
    // Builds every pipeline's look-up table for a format now (not in the first frame).
    void warmUp(ImageFormat format);

    Step step();

    // Synchronously (the next frame rebuilds the tables) or in the
    // background (a running engine: no stall; until ready the old ones).
    void setThresholds(const ColorThresholds &thresholds, bool inBackground);
    const ColorThresholds &thresholds() const { return m_thresholds; }
    void setConfig(const VisionConfig &config);
    const VisionConfig &config() const { return m_config; }
    // False for an unknown camera id.
    bool setCalibration(int cameraId, const CameraCalibration &calibration);
    const VisionPipeline *pipeline(int cameraId) const;
    FrameSource *source(int cameraId); // inline cameras only (null otherwise)

    // The camera's capture status: the capture thread's, or for an inline
    // camera the frames taken, the rate from the frames' capture times and the last error.
    std::optional<CaptureWorker::Status> status(int cameraId) const;
    const VisionResult *lastResult(int cameraId) const; // engine thread only
    // What the tuning panel shows (thread-safe): the last frame as BGR,
    // down-scaled by scale (0 < scale ≤ 1; ≤ 0 = full size), its result and
    // the status. nullopt before the first frame or for an unknown camera.
    std::optional<VisionSnapshot> snapshot(int cameraId, double scale = 1.0) const;

private:
    struct Camera;
    Camera *find(int cameraId);
    const Camera *find(int cameraId) const;

    ColorThresholds m_thresholds;
    VisionConfig m_config;
    Options m_options;
    std::vector<std::unique_ptr<Camera>> m_cameras;
    mutable std::mutex m_latestMutex; // guards every camera's `latest` and inline status
};

} // namespace ssl::vision
