#include "vision/VisionPipeline.h"

#include "vision/ColorSegmenter.h"
#include "vision/FieldBlob.h"
#include "vision/PatternIdentifier.h"
#include "vision/RegionFinder.h"
#include "vision/VisionLog.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ssl::vision {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A ball under a robot's top cannot be seen through it: an orange blob this
// close to a robot centre is colour on the robot, not the ball.
constexpr double kBallInsideRobot_m = 0.06;
// Roundness of a ball blob (a disc fills π/4 ≈ 0.785 of its box; small discs
// on a pixel grid a bit more or less).
constexpr double kMaxBallAspect = 2.0;
constexpr double kMinBallFill = 0.45;
// Less than this fraction of a ball's area is a speck of orange (a colour
// fringe on a robot's marker), not a ball; markers are allowed less (0.2) as
// the identification cross-checks them.
constexpr double kMinBallAreaRatio = 0.4;

} // namespace

VisionPipeline::VisionPipeline(int cameraId, const ColorThresholds &thresholds, const CameraCalibration &calibration,
                               const VisionConfig &config)
    : m_cameraId(cameraId), m_calibration(calibration), m_config(config)
{
    setThresholds(thresholds);
}

void VisionPipeline::setThresholds(const ColorThresholds &thresholds)
{
    m_thresholds = thresholds;
    m_lut.compile(thresholds);
    resolveClasses();
}

void VisionPipeline::setThresholdsInBackground(const ColorThresholds &thresholds)
{
    if (thresholds.classes.size() > std::size_t(ColorThresholds::kMaxClasses))
        throw std::invalid_argument("VisionPipeline: more than 32 colour classes");
    const ImageFormat format = m_lastFormat == ImageFormat::BayerBg ? ImageFormat::Bgr : m_lastFormat;
    // A newer request replaces an older one still being built (the old one finishes and is dropped).
    m_pending = std::async(std::launch::async, [thresholds, format] {
        Compiled c{thresholds, std::make_unique<ColorLut>(thresholds)};
        c.lut->table(format);
        return c;
    });
}

void VisionPipeline::resolveClasses()
{
    m_ball = m_thresholds.indexOf(classnames::ball());
    m_blue = m_thresholds.indexOf(classnames::blue());
    m_yellow = m_thresholds.indexOf(classnames::yellow());
    m_pink = m_thresholds.indexOf(classnames::pink());
    m_green = m_thresholds.indexOf(classnames::green());
    m_purple = m_thresholds.indexOf(classnames::purple());
    for (const QString &n : {classnames::ball(), classnames::blue(), classnames::yellow(), classnames::pink(),
                             classnames::green(), classnames::purple()})
        if (m_thresholds.indexOf(n) < 0)
            qCWarning(lcVision) << "camera" << m_cameraId << ": no colour class" << n << "- objects needing it are not found";
}

void VisionPipeline::warmUp(ImageFormat format)
{
    m_lut.table(format == ImageFormat::BayerBg ? ImageFormat::Bgr : format);
}

VisionResult VisionPipeline::process(const cv::Mat &image, ImageFormat format, std::uint32_t frameNumber,
                                     double captureTime_s)
{
    if (m_pending.valid() && m_pending.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        Compiled c = m_pending.get();
        m_thresholds = std::move(c.thresholds);
        m_lut = std::move(*c.lut);
        resolveClasses();
    }
    m_lastFormat = format;
    const auto t0 = Clock::now();
    VisionResult result;
    const cv::Mat *input = &image;
    ImageFormat fmt = format;
    if (format == ImageFormat::BayerBg) {
        if (image.type() != CV_8UC1 || image.cols % 2 || image.rows % 2)
            throw std::invalid_argument("VisionPipeline: Bayer input must be CV_8UC1 with even size");
        cv::cvtColor(image, m_bgr, cv::COLOR_BayerBG2BGR); // thesis 4.1: Bayer → RGB first
        input = &m_bgr;
        fmt = ImageFormat::Bgr;
    }
    result.timings.convert_ms = msSince(t0);

    const auto t1 = Clock::now();
    if (m_config.morphology || m_config.keepLabels) {
        ColorSegmenter::labels(*input, fmt, m_lut, m_labels);
        if (m_config.morphology)
            ColorSegmenter::open(m_labels, m_lut.classCount());
        ColorSegmenter::encodeLabels(m_labels, m_runs);
        if (m_config.keepLabels)
            result.labels = m_labels.clone();
    } else {
        ColorSegmenter::encode(*input, fmt, m_lut, m_runs);
    }
    result.runs = static_cast<int>(m_runs.runs.size());
    result.timings.segment_ms = msSince(t1);

    const auto t2 = Clock::now();
    result.blobs = RegionFinder::find(m_runs, m_thresholds);
    result.timings.regions_ms = msSince(t2);

    const auto t3 = Clock::now();
    DetectionFrame &d = result.detections;
    d.frameNumber = frameNumber;
    d.cameraId = m_cameraId;
    d.captureTime_s = captureTime_s;
    identify(result.blobs, d);
    result.timings.identify_ms = msSince(t3);
    result.timings.total_ms = msSince(t0);
    d.sentTime_s = captureTime_s + 1e-3 * result.timings.total_ms;
    return result;
}

void VisionPipeline::identify(const std::vector<Blob> &blobs, DetectionFrame &out) const
{
    if (!m_calibration.isValid())
        return;
    const double hTop = m_config.robotHeight_m;
    // Blobs whose area fits a disc of `radius` there (phantom rejection), mapped to the plane at `height`.
    auto collect = [&](int cls, RobotPatternColor color, double radius, double height) {
        std::vector<FieldBlob> outBlobs;
        if (cls < 0)
            return outBlobs;
        for (const Blob &b : blobs) {
            if (b.classIndex != cls)
                continue;
            // Cut by the image edge: its centroid is not the object's (and the
            // neighbouring camera sees it whole).
            if (b.left == 0 || b.top == 0 || b.right == m_runs.width - 1 || b.bottom == m_runs.height - 1)
                continue;
            const double footprint = m_calibration.pixelFootprint_m2(b.centroid, height);
            const auto p = m_calibration.pixelToField(b.centroid, height);
            if (!p || !(footprint > 0.0))
                continue;
            const double ratio = double(b.area_px) * footprint / (M_PI * radius * radius);
            if (ratio < m_config.minAreaRatio || ratio > m_config.maxAreaRatio)
                continue;
            outBlobs.push_back({&b, *p, color, double(b.area_px)});
        }
        return outBlobs;
    };
    const auto blue = collect(m_blue, RobotPatternColor::Blue, RobotPattern::kSslCenterDotRadius_m, hTop);
    const auto yellow = collect(m_yellow, RobotPatternColor::Yellow, RobotPattern::kSslCenterDotRadius_m, hTop);
    std::vector<FieldBlob> markers = collect(m_pink, RobotPatternColor::Pink, RobotPattern::kSslMarkerDotRadius_m, hTop);
    const auto green = collect(m_green, RobotPatternColor::Green, RobotPattern::kSslMarkerDotRadius_m, hTop);
    markers.insert(markers.end(), green.begin(), green.end());
    const bool anyThesis =
        m_config.blueScheme == PatternScheme::Thesis || m_config.yellowScheme == PatternScheme::Thesis;
    const auto purple = anyThesis ? collect(m_purple, RobotPatternColor::Purple,
                                            RobotPattern::kThesisFrontPatchRadius_m, hTop)
                                  : std::vector<FieldBlob>{};

    auto team = [&](Team t, PatternScheme scheme, const std::vector<FieldBlob> &centres, int thesisId) {
        return scheme == PatternScheme::Thesis ? PatternIdentifier::thesis(t, thesisId, centres, purple, m_config)
                                               : PatternIdentifier::ssl(t, centres, markers, m_config);
    };
    std::vector<RobotDetection> robots = team(Team::Blue, m_config.blueScheme, blue, m_config.thesisBlueId);
    const auto ys = team(Team::Yellow, m_config.yellowScheme, yellow, m_config.thesisYellowId);
    robots.insert(robots.end(), ys.begin(), ys.end());
    PatternIdentifier::removeDuplicates(robots, m_config);
    out.robots = robots;

    for (const FieldBlob &b : collect(m_ball, RobotPatternColor::BallOrange, m_config.ballRadius_m,
                                      m_config.ballRadius_m)) {
        // A ball is round: its box is about as wide as high and it fills
        // π/4 of it; thin colour fringes along edges do not.
        const int w = b.blob->right - b.blob->left + 1, h = b.blob->bottom - b.blob->top + 1;
        const double fill = double(b.blob->area_px) / double(w * h);
        if (std::max(w, h) > kMaxBallAspect * std::min(w, h) || fill < kMinBallFill)
            continue;
        const double footprint = m_calibration.pixelFootprint_m2(b.blob->centroid, m_config.ballRadius_m);
        const double ratio = double(b.blob->area_px) * footprint / (M_PI * m_config.ballRadius_m * m_config.ballRadius_m);
        if (ratio < kMinBallAreaRatio)
            continue;
        bool onRobot = false;
        for (const RobotDetection &r : out.robots)
            onRobot = onRobot || (r.position_m - b.position_m).norm() < kBallInsideRobot_m;
        if (onRobot)
            continue;
        BallDetection ball;
        ball.position_m = b.position_m;
        ball.height_m = m_config.ballRadius_m;
        ball.area_px = b.blob->area_px;
        ball.pixel = b.blob->centroid;
        ball.confidence = std::clamp(1.0 - std::abs(std::log(ratio)), 0.05, 1.0);
        out.balls.push_back(ball);
    }
    std::sort(out.balls.begin(), out.balls.end(),
              [](const BallDetection &a, const BallDetection &b) { return a.confidence > b.confidence; });
}

} // namespace ssl::vision
