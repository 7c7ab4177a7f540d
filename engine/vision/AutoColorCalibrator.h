#pragma once

#include "core/RobotPattern.h"
#include "vision/AutoCalibrationReport.h"
#include "vision/CameraCalibration.h"
#include "vision/VisionConfig.h"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace ssl::vision {

// Colour thresholds from a few frames of a running camera, with no clicks
// (issue 17). Per frame (addFrame):
//  1. the carpet: in each cell of a grid over the image, the peak of the
//     (Cr, Cb) histogram and the spread around it (the dominant colour, per
//     region because lighting differs between corners and centre);
//  2. candidates: pixels clearly coloured (chroma away from grey) and away
//     from their cell's carpet, grouped into connected blobs; blobs of the
//     size a dot would have there (from the calibration) are kept, two dots
//     that touch (the thesis pattern's 5 mm gap) split by 2-means on chroma;
//  3. the pattern geometry names their roles: an SSL centre has four blobs on
//     the 65 mm ring in the standard angular layout (front gap ~115°, rear
//     ~65°); a thesis robot is a pair 50 mm apart, the larger the centre; a
//     ball is a round, ball-sized, orange-hued blob away from every robot.
// Before all that, the camera's brightness over the image (BrightnessModel,
// fitted to the first frame's carpet) normalises every frame, and the
// thresholds carry it: classes are per camera and, through the gain, per
// region of the image.
// Then calibrate(): k-means (cv::kmeans) on the blobs' chroma within each
// role — centres into blue/yellow (blue has the larger Cb), SSL markers into
// pink/green (pink has the larger Cr), thesis fronts are purple — and per
// class a YCrCb box from its pixels' percentiles, shrunk until it holds
// (almost) none of the other pixels (carpet, lines, robot tops, other
// classes). Nothing here knows the colours a renderer paints; it knows the
// pattern geometry and which hue each colour name has.
class AutoColorCalibrator
{
public:
    struct Options
    {
        PatternScheme scheme = PatternScheme::SslStandard;
        VisionConfig config; // heights, thesis front window
        bool brightnessModel = true; // fit and apply a BrightnessModel (off: one box per class for the whole image)
    };

    AutoColorCalibrator(const CameraCalibration &calibration, const Options &options);

    // Adds one BGR frame (CV_8UC3 of the calibration's size); false (and
    // *error) for a wrong type or size.
    bool addFrame(const cv::Mat &bgr, QString *error = nullptr);
    int frames() const { return m_frames; }

    AutoCalibrationReport calibrate() const;

    // One click of the operator when the automatic pass is unsure (a class
    // missing or warned): `pixel_px` (image pixels) of the last frame added
    // is on the ball or on a robot (its centre dot). The blob under it seeds
    // its class: for the ball, the ball's class is then made of the blob
    // nearest the seed's colour in every frame (near a robot or not), not of
    // the automatic choice; for a robot, the dot becomes a team-colour centre
    // (SSL: the dots on its ring its markers) and the unconfirmed dots of
    // that colour in every frame join it. false (and *error) when there is
    // no frame yet, the pixel is outside the image, or no blob of the size
    // that object has there is under it.
    enum class SeedRole : std::uint8_t { Ball, Robot };
    bool addSeed(SeedRole role, const Eigen::Vector2d &pixel_px, QString *error = nullptr);
    int seeds() const { return int(m_seeds.size()); }

    // The candidate mask of the last frame added (CV_8U 0/255), for a view.
    const cv::Mat &lastCandidates() const { return m_lastCandidates; }

    enum class Role : std::uint8_t { None, Centre, Marker, Front, Ball };
    struct Sample
    {
        std::uint8_t y, cr, cb;
    };
    struct CandidateBlob
    {
        Role role = Role::None;
        int area_px = 0;
        bool larger = false; // thesis: the larger of its pair
        bool onTop = false;  // its surround is dark: a dot on a robot's top
        double cr = 0, cb = 0, y = 0;    // mean
        Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
        int frame = 0;                   // the frame it was seen in (0-based)
        int robot = -1;                  // the confirmed pattern it is part of (unique over frames), -1 none
        double angle_rad = 0.0;          // SSL marker: its bearing from its centre on the top plane
        std::vector<Sample> samples;     // its pixels (at most kMaxSamplesPerBlob)
        std::vector<std::uint8_t> region; // image region of each sample
    };

private:
    void assignRoles(std::vector<CandidateBlob> &blobs, const std::vector<Eigen::Vector2d> &top,
                     const std::vector<Eigen::Vector2d> &ball) const;

    BrightnessModel fitBrightness(const cv::Mat &ycc) const;

    // A blob no role was found for: kept for seeds to recruit. Its samples
    // are in m_background [bgBegin, bgEnd) when they were made negatives.
    struct Loose
    {
        CandidateBlob blob;
        std::size_t bgBegin = 0, bgEnd = 0;
        bool ballSized = false;
    };
    struct Seed
    {
        SeedRole role = SeedRole::Ball;
        CandidateBlob blob;                 // the blob under the click
        std::vector<CandidateBlob> markers; // SSL robot: the dots on its ring
    };

    CameraCalibration m_calibration;
    BrightnessModel m_brightness;            // from the first frame's carpet
    BrightnessModel::Tiles m_gainTiles;
    cv::Mat m_normalised;
    Options m_options;
    int m_frames = 0;
    std::vector<CandidateBlob> m_blobs;     // the ones with a role
    std::int64_t m_candidates = 0;
    int m_patterns = 0;
    std::vector<Sample> m_background;        // pixels that are no blob (subsampled)
    std::vector<Sample> m_carpet;            // pixels near their cell's carpet peak (subsampled)
    cv::Mat m_lastCandidates;
    std::vector<CandidateBlob> m_lastBlobs;  // every candidate blob of the last frame (for seeds)
    std::vector<Loose> m_loose;
    std::vector<Seed> m_seeds;
    cv::Mat m_footTop, m_footBall;           // expected pixel footprints, m², on a coarse grid
};

} // namespace ssl::vision
