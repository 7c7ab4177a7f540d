#pragma once

#include "core/FieldGeometry.h"
#include "core/RobotPattern.h"
#include "sim/WorldTruth.h"
#include "sim/camera/CameraFrame.h"
#include "sim/camera/CameraModel.h"
#include "sim/camera/CameraRealism.h"
#include "sim/camera/CameraRig.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace ssl::sim {

// Renders what one overhead camera sees of a WorldTruth: carpet, lines and
// goals (static, rendered once into a cached background through the
// per-pixel ray map, lighting and vignetting baked in), then per frame only
// the dynamic objects in small ROIs — robot tops with their patterns at the
// robots' height (the side of the body where the view is oblique), the ball
// as the exact silhouette of a sphere at its own height. Edges are
// anti-aliased by pixel coverage, so blob centroids are unbiased to well
// below a pixel. Not thread-safe per instance; one instance per camera.
class SyntheticCamera
{
public:
    struct Options
    {
        FieldGeometry field = FieldGeometry::divisionB();
        PatternScheme blueScheme = PatternScheme::SslStandard;
        PatternScheme yellowScheme = PatternScheme::SslStandard;
        PixelFormat format = PixelFormat::Bgr;
        CameraRealism realism;
    };

    // Throws std::invalid_argument for a bad field geometry.
    SyntheticCamera(int cameraId, const CameraModel &model, const Options &options);

    // One camera per camera of the rig.
    static std::vector<SyntheticCamera> fromRig(const CameraRig &rig, const Options &options);

    // The frame this camera captures of `world` (timestamp world.time_s).
    // Deterministic: the same (world, frameNumber, options) give identical
    // bytes. Throws std::invalid_argument for a robot with a non-finite pose
    // or, under the SSL scheme, an id outside 0–15. Objects outside the image
    // are simply not drawn; an empty world gives the bare field.
    CameraFrame render(const WorldTruth &world, std::uint64_t frameNumber);
    // Same, numbering frames 0, 1, 2, … itself.
    CameraFrame renderNext(const WorldTruth &world) { return render(world, m_nextFrame++); }

    // Benchmark baseline: the same frame (BGR), but the background is
    // re-rendered per pixel instead of copied from the cache.
    CameraFrame renderWithoutCache(const WorldTruth &world, std::uint64_t frameNumber);

    // Ground truth alone (no rendering) — what render() lists.
    std::vector<ObjectTruth> groundTruth(const WorldTruth &world) const;

    // CameraRealism::daylight's gain (B, G, R) on every pixel at time t_s: the
    // light level times the colour cast; (1, 1, 1) when the knob is off.
    static cv::Vec3f daylightGain(const CameraRealism &realism, double t_s);
    // Its light level alone (the cast's mean over the channels excluded).
    static double daylightLevel(const CameraRealism &realism, double t_s);

    // The camera's exposure as a factor of its nominal one (what an
    // auto-exposure loop controls; 1 by default): it multiplies the light on
    // the sensor, so it acts with the daylight before the sensor's noise and
    // before the 255 clip — a shorter exposure brings a clipping marker back,
    // a longer one lifts a dark frame out of the noise. Clamped to
    // [kMinExposure, kMaxExposure]. The scene itself is rendered in 8 bits at
    // nominal light (the brightest marker channel 240–250), so below 1 it
    // cannot recover what already clips at nominal light (no marker does).
    static constexpr double kMinExposure = 0.05, kMaxExposure = 20.0;
    void setExposure(double factor);
    double exposure() const { return m_exposure; }
    // White balance: gains on the blue and red channels, the same way (before
    // the clip and the noise); within [kMinBalance, kMaxBalance], 1 by default.
    static constexpr double kMinBalance = 0.5, kMaxBalance = 2.0;
    void setWhiteBalance(double blue, double red);
    double balanceBlue() const { return m_balanceBlue; }
    double balanceRed() const { return m_balanceRed; }

    int cameraId() const { return m_id; }
    const CameraModel &model() const { return m_model; }
    const Options &options() const { return m_options; }
    // The cached static scene (BGR, lighting/vignetting/colour shift applied).
    const cv::Mat &background() const { return m_background; }

private:
    struct Drawable;

    void buildStatics();
    void renderBackgroundInto(cv::Mat &out) const;
    cv::Vec3f backgroundColor(int u, int v) const;
    // The carpet's colour at a floor point (variant and texture).
    cv::Vec3f carpetAt(const Eigen::Vector2d &p) const;
    // A dot's colour on one robot (marker variation).
    cv::Vec3f dotColor(const RobotTruth &robot, RobotPatternColor color) const;
    cv::Vec3f finalColor(const cv::Vec3f &premultiplied, float alpha, float gain) const;
    CameraFrame renderImpl(const WorldTruth &world, std::uint64_t frameNumber, bool useCache);
    std::vector<Drawable> drawables(const WorldTruth &world) const;
    // A ball, a robot's body (topLayer false) or a robot's top with its pattern.
    void drawObject(cv::Mat &frame, const Drawable &d, double exposure_s, bool topLayer);
    void addNoise(cv::Mat &frame, std::uint64_t frameNumber) const;
    double metresPerPixel(const Eigen::Vector2d &pixel, double height_m) const;
    bool ballHiddenByRobot(const BallTruth &ball, const WorldTruth &world) const;

    struct Box
    {
        Eigen::Vector2d center, half;
    };

    int m_id;
    CameraModel m_model;
    Options m_options;
    cv::Mat m_rays;       // CV_32FC2, CameraModel::rayMap()
    cv::Mat m_gain;       // CV_32FC1, lighting × vignetting per pixel
    cv::Vec3f m_colorGain{1.f, 1.f, 1.f};
    cv::Vec3f m_colorOffset{0.f, 0.f, 0.f};
    cv::Vec3f m_carpet{0.f, 0.f, 0.f}; // the carpet variant's colour
    cv::Mat m_background; // CV_8UC3
    std::vector<FieldGeometry::Segment> m_segments;
    std::vector<FieldGeometry::Arc> m_arcs;
    std::vector<Box> m_goalWalls; // footprints at goal height
    std::vector<cv::Mat> m_noisePositive, m_noiseNegative; // noise bank (see addNoise)
    std::vector<cv::Vec4f> m_accumulator; // per-ROI premultiplied colour + alpha
    std::uint64_t m_nextFrame = 0;
    double m_exposure = 1.0;
    double m_balanceBlue = 1.0, m_balanceRed = 1.0;
};

} // namespace ssl::sim
