#pragma once

#include "vision/CameraCalibration.h"
#include "vision/ColorLut.h"
#include "vision/ColorThresholds.h"
#include "vision/ExposureControl.h"
#include "vision/GainFoldedLut.h"
#include "vision/GainProbeBits.h"
#include "vision/ImageFormat.h"
#include "vision/OnlineColorUpdate.h"
#include "vision/RunLengthImage.h"
#include "vision/VisionConfig.h"
#include "vision/VisionResult.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <future>
#include <memory>

namespace ssl::vision {

// One camera's vision (thesis Fig. 4.1 / 4.4, built the ssl-vision way):
//   demosaic (Bayer only) → one table look-up per pixel for all colour
//   classes, run-length encoded → connected components with area limits and
//   sub-pixel centroids → blobs mapped to the field on their object's plane →
//   robots (thesis or SSL patterns, per team) and the ball → duplicate and
//   phantom rejection → a DetectionFrame in field metres.
// Not thread-safe; one instance per camera. Changing thresholds or
// calibration takes effect on the next frame.
class VisionPipeline
{
public:
    VisionPipeline(int cameraId, const ColorThresholds &thresholds, const CameraCalibration &calibration,
                   const VisionConfig &config = {});

    int cameraId() const { return m_cameraId; }
    // Takes effect on the next frame, which then rebuilds the look-up table
    // (40–170 ms once). Restarts the online colour update from these thresholds.
    void setThresholds(const ColorThresholds &thresholds);
    // The same without the stall, for a running engine: the table is built on
    // a worker thread and swapped in at the first frame after it is ready;
    // until then frames use the old thresholds. Throws like setThresholds.
    void setThresholdsInBackground(const ColorThresholds &thresholds);
    bool thresholdsPending() const { return m_pending.valid(); }
    // In use now (with the online update's moves, when it is on).
    const ColorThresholds &thresholds() const { return m_thresholds; }
    // The online colour update (VisionConfig::onlineColorUpdate) and what it has done.
    const OnlineUpdateStatus &onlineStatus() const { return m_online.status(); }
    // The auto-exposure loop (VisionConfig::autoExposure): the exposure factor to
    // set on the camera for the next frames is exposureStatus().exposure (1 when off).
    const ExposureStatus &exposureStatus() const { return m_exposure.status(); }
    // The camera cannot take the exposure it was asked for (FrameSource::setExposure failed).
    void setExposureUnsupported(const QString &why) { m_exposure.setUnsupported(why); }
    void setBalanceUnsupported(const QString &why) { m_exposure.setBalanceUnsupported(why); }
    void setCalibration(const CameraCalibration &calibration)
    {
        m_calibration = calibration;
        m_footprints.clear();
    }
    const CameraCalibration &calibration() const { return m_calibration; }
    void setConfig(const VisionConfig &config);
    const VisionConfig &config() const { return m_config; }
    const ColorLut &lut() const { return m_lut; }

    // Builds the look-up table for a format now instead of on the first frame (≈ 40 ms).
    void warmUp(ImageFormat format);

    // Processes one frame, taken with the camera's exposure factor `exposure`
    // (Frame::exposure) and white balance `balance` (blue, red). Throws std::invalid_argument for an image that
    // does not match its format (type, even width for YUYV, even size for Bayer).
    VisionResult process(const cv::Mat &image, ImageFormat format, std::uint32_t frameNumber, double captureTime_s,
                         double exposure = 1.0, const std::array<double, 2> &balance = {{1.0, 1.0}});

private:
    void resolveClasses(bool warn = true); // warn: about classes identification needs and lacks
    // The online update's step: new gain (tiles only) and/or boxes (a table rebuild).
    void applyOnline(const OnlineColorUpdate::Step &step);
    void identify(const std::vector<Blob> &blobs, DetectionFrame &out, WorkCounters &work);
    Eigen::Vector2d refinePatch(const Blob &b, int label); // PatchCentroid on the normalised frame
    // Footprint of a pixel (m²) on the robot-top plane (top) or the ball's,
    // bilinear between grid nodes kFootprintStep_px apart: the area check
    // runs on every blob before any is mapped to the field.
    double approxFootprint_m2(const Eigen::Vector2d &pixel, bool top);
    void buildFootprints(int width, int height);

    int m_cameraId;
    ColorThresholds m_thresholds;
    CameraCalibration m_calibration;
    VisionConfig m_config;
    ColorLut m_lut;
    BrightnessModel::Tiles m_gain; // m_thresholds.brightness for the last image size (empty: identity)
    int m_gainWidth = 0, m_gainHeight = 0;
    // m_lut with m_gain folded in, for YUYV input only (empty until needed): measured with
    // auto-calibrated thresholds (README, issue 17), it makes the YUYV probe ~10 % cheaper
    // and the BGR one ~8 % dearer (27 folded 32 KB tables miss L1 where BGR's three 256-byte
    // scale tables and the one coarse table do not).
    GainFoldedLut m_foldedYuyv;
    // For BGR input with a gain, the vector probe's bit tables (only when LatticeProbe is vectorised).
    GainProbeBits m_probeBitsBgr;
    RunLengthImage m_runs;
    cv::Mat m_bgr;    // demosaic buffer
    cv::Mat m_labels; // morphology / mask view buffer
    cv::Mat m_crop;   // a brightness-normalised patch for PatchCentroid
    const cv::Mat *m_frame = nullptr; // the BGR/YUYV image being processed (during process() only)
    ImageFormat m_frameFormat = ImageFormat::Bgr;
    std::vector<double> m_footprints; // [top grid, ball grid], empty until the first frame after a change
    int m_footprintCols = 0, m_footprintRows = 0;
    struct Compiled
    {
        ColorThresholds thresholds;
        std::unique_ptr<ColorLut> lut;
        bool online = false; // from the online update (keeps its state) or from outside (restarts it)
        double build_ms = 0.0;
    };
    std::future<Compiled> m_pending;
    ImageFormat m_lastFormat = ImageFormat::Bgr;
    OnlineColorUpdate m_online;
    ExposureControl m_exposure;
    int m_ball = -1, m_blue = -1, m_yellow = -1, m_pink = -1, m_green = -1, m_purple = -1;
};

} // namespace ssl::vision
