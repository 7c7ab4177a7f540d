#pragma once

#include "core/DetectionFrame.h"
#include "vision/BrightnessModel.h"
#include "vision/CameraCalibration.h"
#include "vision/ColorThresholds.h"
#include "vision/ExposureControl.h"
#include "vision/ImageFormat.h"
#include "vision/OnlineUpdateStatus.h"
#include "vision/VisionConfig.h"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

namespace ssl::vision {

// The slow online colour update of issue 17: follows daylight without
// letting a class drift onto the carpet. Every VisionConfig::
// onlineUpdateEvery_frames frames it samples the frame (as the segmenter
// sees it: brightness-normalised, in YCrCb) only where the pipeline has
// confirmed what is there — the interior of every dot of every identified
// robot (from its pose and id, so a dot that is already half out of its box
// is still sampled whole), the ball when it was seen in two consecutive
// frames close together, and a lattice over the rest of the image (the
// carpet). From the last kWindow sampled frames it then makes one step:
//  1. the overall gain: the brightness model times a factor (in the model's
//     own 1.5 % levels, at most kMaxGainLevels a step) that brings the
//     carpet's median brightness back to what it was when the thresholds
//     were set — the hall's light level, for every class at once, without
//     rebuilding the look-up table;
//  2. per class with ≥ kMinDots confirmed dot readings: the box is the one it
//     was given, translated by the median shift of its dots since each was
//     first seen (per robot and dot, so paint that differs between robots
//     cancels; at most kMaxStep levels per channel a step, kMaxOffset in
//     total, no step of kDeadband levels or less), and each face moved out
//     (at most kMaxWiden) to reach the 5 % / 95 % of its dots' readings when
//     they spread (a channel clipping in bright light compresses some robots' dots more); a step after which the box would hold
//     more than kMaxCarpetShare of the carpet samples is halved, then
//     refused (counted), so a class never moves onto the carpet. With no
//     confirmed pixels (no robots in view) a class does not move at all:
//     its own blobs, which on a drifting carpet would be carpet, are never used.
// One instance per camera, owned by its VisionPipeline.
class OnlineColorUpdate
{
public:
    static constexpr int kWindow = 4;
    static constexpr int kMinDots = 8; // confirmed dot readings of a class in the window to move it
    static constexpr int kMinCarpetSamples = 400;
    static constexpr int kMaxStep = 4;
    static constexpr int kMaxWiden = 24;   // levels a face may move out beyond the translated box
    static constexpr int kWidenMargin = 2; // levels beyond the dots' 5 % / 95 % readings
    static constexpr int kMaxOffset = 40;
    static constexpr int kDeadband = 2;
    static constexpr double kMaxCarpetShare = 0.002;
    static constexpr int kMaxGainLevels = 3;
    static constexpr int kCarpetStep_px = 16; // lattice of the carpet samples

    using Ycc = std::array<std::uint8_t, 3>;
    // One confirmed dot (or the ball) in one frame: the median YCrCb of its interior pixels.
    struct Dot
    {
        int classIndex = 0;
        std::uint32_t key = 0; // which dot of which robot (team, id, dot), or the ball
        std::array<double, 3> median{{0.0, 0.0, 0.0}};
        int pixels = 0;
    };
    static std::uint32_t dotKey(const RobotId &robot, int dot)
    {
        return (robot.team == Team::Blue ? 0u : 1u) << 16 | std::uint32_t(robot.id & 0xff) << 8 | std::uint32_t(dot);
    }
    static constexpr std::uint32_t kBallKey = 0xffffffu;
    // What one sampled frame gave, normalised by the gain in use then.
    struct Samples
    {
        std::vector<Dot> dots;
        std::vector<Ycc> carpet;
        double gain = 1.0; // the overall factor they were normalised with
        double exposure = 1.0; // the camera's exposure factor the frame was taken with
        int width = 0, height = 0;
        // The same places raw, as the camera delivered them (ExposureControl's measure).
        ExposureControl::Measure raw;
    };
    struct Step
    {
        bool gainChanged = false;
        bool boxesChanged = false;
    };

    // The thresholds the update starts from (after a calibration or an
    // operator's change): offsets and gain back to nothing, window emptied.
    void reset(const ColorThresholds &base);
    const ColorThresholds &base() const { return m_base; }
    // The base with the update's offsets and gain applied.
    ColorThresholds current() const;

    // Per frame, after identification: counts the frame, keeps the ball for
    // the next frame, and on every `every`-th frame samples and steps. `image`
    // is BGR or YUYV (Bayer: its demosaiced BGR), `gain` the tiles it was
    // normalised with (nullptr: none). Returns what changed; the new
    // thresholds are current().
    Step frame(const cv::Mat &image, ImageFormat format, const BrightnessModel::Tiles *gain,
               const DetectionFrame &detections, const CameraCalibration &calibration, const VisionConfig &config);
    // frame()'s first half: counts the frame and keeps the ball; on every
    // `every`-th frame the samples (taken at camera exposure `exposure` and
    // white balance `balance`, blue and red gains),
    // else nothing. step() them (after the exposure loop chose its next value).
    std::optional<Samples> due(const cv::Mat &image, ImageFormat format, const BrightnessModel::Tiles *gain,
                               const DetectionFrame &detections, const CameraCalibration &calibration,
                               const VisionConfig &config, double exposure = 1.0,
                               const std::array<double, 2> &balance = {{1.0, 1.0}});

    // The two halves, public for tests: what one frame gives, and one step from a sampled frame.
    Samples sample(const cv::Mat &image, ImageFormat format, const BrightnessModel::Tiles *gain,
                   const DetectionFrame &detections, const CameraCalibration &calibration,
                   const VisionConfig &config, double exposure = 1.0,
                   const std::array<double, 2> &balance = {{1.0, 1.0}}) const;
    // `nextExposure`: the camera exposure the next frames will be taken with
    // (the auto-exposure loop's; ≤ 0: the samples' own). The window's samples
    // are rescaled to it as to the gain, so the gain and boxes are chosen
    // for the frames to come.
    Step step(Samples samples, double nextExposure = 0.0);

    const OnlineUpdateStatus &status() const { return m_status; }
    OnlineUpdateStatus &status() { return m_status; }

    // Share (0–1) of `carpet` inside a box.
    static double shareInside(const std::vector<Ycc> &carpet, const std::array<std::uint8_t, 3> &low,
                              const std::array<std::uint8_t, 3> &high);

private:
    // Faces moved out beyond the translation: low faces down, high faces up (≥ 0 levels).
    struct Widening
    {
        std::array<int, 3> low{{0, 0, 0}}, high{{0, 0, 0}};
        bool operator!=(const Widening &o) const { return low != o.low || high != o.high; }
    };
    ColorClass movedClass(std::size_t k, const std::array<int, 3> &offset) const;
    ColorClass movedClass(std::size_t k, const std::array<int, 3> &offset, const Widening &w) const;
    void rescaleWindow(double factor);

    ColorThresholds m_base;
    std::vector<std::array<int, 3>> m_offset;        // per class
    std::vector<Widening> m_widen;                   // per class
    // Per dot: its colour as it would have been when the thresholds were set
    // (first reading minus the class's offset then).
    std::map<std::uint32_t, std::array<double, 3>> m_reference;
    std::optional<double> m_referenceCarpetY;
    int m_gainLevel = 0; // overall gain = (1 + kLevelStep)^level
    double m_exposureNow = 1.0; // the camera exposure the current gain and boxes are for
    std::deque<Samples> m_window;
    std::uint64_t m_frames = 0;
    std::optional<BallDetection> m_lastBall; // the previous frame's (for a ball seen twice)
    OnlineUpdateStatus m_status;
};

} // namespace ssl::vision
