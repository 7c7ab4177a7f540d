#include "vision/VisionPipeline.h"

#include "vision/ColorSegmenter.h"
#include "vision/FieldBlob.h"
#include "vision/LatticeProbe.h"
#include "vision/PatchCentroid.h"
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
// Grid of the footprint look-up: the footprint changes by well under a per
// cent over 16 px, far less than the area check's [0.2, 2.5] window.
constexpr int kFootprintStep_px = 16;
// The grid's check is this much wider; the exact one follows only for blobs
// within this factor of the window's edges (the grid is within ~1 % of the
// exact footprint, tst_boundedcost), which saves three mappings per blob.
constexpr double kFootprintSlack = 1.1;

} // namespace

VisionPipeline::VisionPipeline(int cameraId, const ColorThresholds &thresholds, const CameraCalibration &calibration,
                               const VisionConfig &config)
    : m_cameraId(cameraId), m_calibration(calibration), m_config(config)
{
    m_online.status().enabled = config.onlineColorUpdate;
    m_exposure.status().enabled = config.autoExposure;
    setThresholds(thresholds);
}

void VisionPipeline::setConfig(const VisionConfig &config)
{
    if (config.onlineColorUpdate != m_config.onlineColorUpdate) {
        // Switched on: from the thresholds in use; switched off: back to those it started from.
        if (!config.onlineColorUpdate && m_config.onlineColorUpdate && !m_pending.valid()
            && m_online.base() != m_thresholds) {
            m_thresholds = m_online.base();
            m_lut.compile(m_thresholds);
            resolveClasses();
        }
        m_online.status().enabled = config.onlineColorUpdate;
        m_online.reset(m_thresholds);
    }
    if (config.autoExposure != m_config.autoExposure) {
        // On: from the carpet as it is now; off: the camera back to its own exposure (factor 1).
        m_exposure = ExposureControl();
        m_exposure.status().enabled = config.autoExposure;
    }
    m_config = config;
    m_footprints.clear();
}

void VisionPipeline::setThresholds(const ColorThresholds &thresholds)
{
    m_thresholds = thresholds;
    m_lut.compile(thresholds);
    resolveClasses();
    m_online.reset(thresholds);
    m_exposure.reset();
}

void VisionPipeline::applyOnline(const OnlineColorUpdate::Step &step)
{
    ColorThresholds next = m_online.current();
    if (step.boxesChanged) {
        if (m_config.onlineUpdateBlocking) {
            const auto t0 = Clock::now();
            m_thresholds = std::move(next);
            m_lut.compile(m_thresholds);
            m_lut.table(m_lastFormat == ImageFormat::BayerBg ? ImageFormat::Bgr : m_lastFormat);
            resolveClasses(false); // the same classes, moved
            m_online.status().rebuild_ms += msSince(t0);
        } else {
            // The gain now (the samples of the next frames are normalised with it), the boxes when built.
            if (next.brightness != m_thresholds.brightness) {
                m_thresholds.brightness = next.brightness;
                m_gainWidth = m_gainHeight = 0;
                m_foldedYuyv.clear();
                m_probeBitsBgr.clear();
            }
            const ImageFormat format = m_lastFormat == ImageFormat::BayerBg ? ImageFormat::Bgr : m_lastFormat;
            m_pending = std::async(std::launch::async, [next = std::move(next), format] {
                const auto t0 = Clock::now();
                Compiled c{next, std::make_unique<ColorLut>(next), true, 0.0};
                c.lut->table(format);
                c.build_ms = msSince(t0);
                return c;
            });
        }
    } else if (step.gainChanged) {
        // The gain alone: the same table, new per-tile scale tables (and YUYV's folded table).
        m_thresholds.brightness = next.brightness;
        m_gainWidth = m_gainHeight = 0;
        m_foldedYuyv.clear();
        m_probeBitsBgr.clear();
    }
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

void VisionPipeline::resolveClasses(bool warn)
{
    m_gainWidth = m_gainHeight = 0; // the brightness tiles follow the thresholds
    m_gain = {};
    m_foldedYuyv.clear();
    m_probeBitsBgr.clear();
    m_ball = m_thresholds.indexOf(classnames::ball());
    m_blue = m_thresholds.indexOf(classnames::blue());
    m_yellow = m_thresholds.indexOf(classnames::yellow());
    m_pink = m_thresholds.indexOf(classnames::pink());
    m_green = m_thresholds.indexOf(classnames::green());
    m_purple = m_thresholds.indexOf(classnames::purple());
    for (const QString &n : {classnames::ball(), classnames::blue(), classnames::yellow(), classnames::pink(),
                             classnames::green(), classnames::purple()})
        if (warn && m_thresholds.indexOf(n) < 0)
            qCWarning(lcVision) << "camera" << m_cameraId << ": no colour class" << n << "- objects needing it are not found";
}

void VisionPipeline::warmUp(ImageFormat format)
{
    m_lut.table(format == ImageFormat::BayerBg ? ImageFormat::Bgr : format);
}

VisionResult VisionPipeline::process(const cv::Mat &image, ImageFormat format, std::uint32_t frameNumber,
                                     double captureTime_s, double exposure, const std::array<double, 2> &balance)
{
    if (m_pending.valid() && m_pending.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        Compiled c = m_pending.get();
        m_thresholds = std::move(c.thresholds);
        m_lut = std::move(*c.lut);
        resolveClasses(!c.online);
        if (c.online)
            m_online.status().rebuild_ms += c.build_ms;
        else
            m_online.reset(m_thresholds), m_exposure.reset();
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
    if (input->cols != m_gainWidth || input->rows != m_gainHeight) {
        m_gain = m_thresholds.brightness.tiles(input->cols, input->rows);
        m_gainWidth = input->cols;
        m_gainHeight = input->rows;
        m_foldedYuyv.clear();
        m_probeBitsBgr.clear();
    }
    const BrightnessModel::Tiles *gain = m_gain.empty() ? nullptr : &m_gain;
    const GainFoldedLut *folded = nullptr;
    if (gain && fmt == ImageFormat::Yuyv) {
        if (m_foldedYuyv.empty())
            m_foldedYuyv.build(m_lut, fmt, m_gain); // once per thresholds and image size
        folded = &m_foldedYuyv;
    }
    const GainProbeBits *probeBits = nullptr;
    if (gain && fmt == ImageFormat::Bgr && m_config.sparseSegmentation && LatticeProbe::vectorised()) {
        if (m_probeBitsBgr.empty())
            m_probeBitsBgr.build(m_lut, fmt, m_gain); // < 1 ms, once per thresholds, gain and image size
        probeBits = &m_probeBitsBgr;
    }

    const auto t1 = Clock::now();
    if (m_config.morphology || m_config.keepLabels) {
        ColorSegmenter::labels(*input, fmt, m_lut, m_labels, gain);
        if (m_config.morphology)
            ColorSegmenter::open(m_labels, m_lut.classCount());
        ColorSegmenter::encodeLabels(m_labels, m_runs);
        if (m_config.keepLabels)
            result.labels = m_labels.clone();
    } else if (m_config.sparseSegmentation) {
        result.work.tilesSegmented = ColorSegmenter::encodeSparse(*input, fmt, m_lut, m_runs, gain, folded, probeBits);
        result.work.tilesTotal = ColorSegmenter::tileCount(*input);
    } else {
        ColorSegmenter::encode(*input, fmt, m_lut, m_runs, gain, folded);
    }
    result.runs = static_cast<int>(m_runs.runs.size());
    result.timings.segment_ms = msSince(t1);

    const auto t2 = Clock::now();
    result.blobs = RegionFinder::find(m_runs, m_thresholds);
    result.work.blobs = static_cast<int>(result.blobs.size());
    result.timings.regions_ms = msSince(t2);

    const auto t3 = Clock::now();
    DetectionFrame &d = result.detections;
    d.frameNumber = frameNumber;
    d.cameraId = m_cameraId;
    d.captureTime_s = captureTime_s;
    m_frame = input;
    m_frameFormat = fmt;
    identify(result.blobs, d, result.work);
    m_frame = nullptr;
    result.timings.identify_ms = msSince(t3);
    if (m_config.onlineColorUpdate || m_config.autoExposure) {
        const auto t4 = Clock::now();
        // One sample for both: the exposure loop first (its next exposure is what
        // the colour update's step prepares the gain and boxes for).
        std::optional<OnlineColorUpdate::Samples> s = m_online.due(*input, fmt, gain, d, m_calibration, m_config, exposure, balance);
        double next = exposure;
        if (s && m_config.autoExposure)
            next = m_exposure.update(s->raw);
        // While a rebuilt table is on its way, no colour step (it would start from the old boxes).
        if (s && m_config.onlineColorUpdate && !m_pending.valid())
            applyOnline(m_online.step(std::move(*s), m_config.autoExposure ? next : 0.0));
        if (m_config.onlineColorUpdate) {
            OnlineUpdateStatus &st = m_online.status();
            st.frame_ms = msSince(t4);
            st.meanPerFrame_ms += (st.frame_ms - st.meanPerFrame_ms) / double(++st.frames);
            result.online = st;
        }
        if (m_config.autoExposure)
            result.exposure = m_exposure.status();
    }
    result.timings.total_ms = msSince(t0);
    d.sentTime_s = captureTime_s + 1e-3 * result.timings.total_ms;
    return result;
}

void VisionPipeline::buildFootprints(int width, int height)
{
    m_footprintCols = (width - 1 + kFootprintStep_px - 1) / kFootprintStep_px + 1;
    m_footprintRows = (height - 1 + kFootprintStep_px - 1) / kFootprintStep_px + 1;
    const std::size_t n = std::size_t(m_footprintCols) * std::size_t(m_footprintRows);
    m_footprints.assign(2 * n, 0.0);
    for (int j = 0; j < m_footprintRows; ++j)
        for (int i = 0; i < m_footprintCols; ++i) {
            const Eigen::Vector2d px(i * kFootprintStep_px, j * kFootprintStep_px);
            const std::size_t k = std::size_t(j) * std::size_t(m_footprintCols) + std::size_t(i);
            m_footprints[k] = m_calibration.pixelFootprint_m2(px, m_config.robotHeight_m);
            m_footprints[n + k] = m_calibration.pixelFootprint_m2(px, m_config.ballRadius_m);
        }
}

double VisionPipeline::approxFootprint_m2(const Eigen::Vector2d &pixel, bool top)
{
    const double gx = std::clamp(pixel.x() / kFootprintStep_px, 0.0, double(m_footprintCols - 1));
    const double gy = std::clamp(pixel.y() / kFootprintStep_px, 0.0, double(m_footprintRows - 1));
    const int i = std::min(int(gx), m_footprintCols - 2 < 0 ? 0 : m_footprintCols - 2);
    const int j = std::min(int(gy), m_footprintRows - 2 < 0 ? 0 : m_footprintRows - 2);
    const double fx = gx - i, fy = gy - j;
    const double *g = m_footprints.data() + (top ? 0 : std::size_t(m_footprintCols) * std::size_t(m_footprintRows));
    auto at = [&](int a, int b) {
        return g[std::size_t(std::min(b, m_footprintRows - 1)) * std::size_t(m_footprintCols)
                 + std::size_t(std::min(a, m_footprintCols - 1))];
    };
    const double v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
    if (!(v00 > 0.0 && v10 > 0.0 && v01 > 0.0 && v11 > 0.0))
        return 0.0; // a node off the plane: the exact check decides
    return (v00 * (1 - fx) + v10 * fx) * (1 - fy) + (v01 * (1 - fx) + v11 * fx) * fy;
}

Eigen::Vector2d VisionPipeline::refinePatch(const Blob &b, int label)
{
    if (m_gain.empty())
        return PatchCentroid::refine(*m_frame, m_lut.table(ImageFormat::Bgr), b, label);
    // The patch and its surround as the segmenter saw them (brightness-normalised), in a crop.
    constexpr int kCropMargin_px = 4; // PatchCentroid reads a rim of a few pixels around the region
    const cv::Rect box = cv::Rect(b.left - kCropMargin_px, b.top - kCropMargin_px, b.right - b.left + 1 + 2 * kCropMargin_px,
                                  b.bottom - b.top + 1 + 2 * kCropMargin_px)
                         & cv::Rect(0, 0, m_frame->cols, m_frame->rows);
    BrightnessModel::normaliseBgr((*m_frame)(box), m_crop, m_gain, box.tl());
    Blob local = b;
    local.left -= box.x, local.right -= box.x, local.top -= box.y, local.bottom -= box.y;
    local.centroid -= Eigen::Vector2d(box.x, box.y);
    return PatchCentroid::refine(m_crop, m_lut.table(ImageFormat::Bgr), local, label) + Eigen::Vector2d(box.x, box.y);
}

void VisionPipeline::identify(const std::vector<Blob> &blobs, DetectionFrame &out, WorkCounters &work)
{
    if (!m_calibration.isValid())
        return;
    if (m_footprints.empty())
        buildFootprints(m_runs.width, m_runs.height);
    const double hTop = m_config.robotHeight_m;
    const std::size_t cap = std::size_t(std::max(0, m_config.maxCandidatesPerClass));
    // Blobs come sorted by class: each class's range once.
    auto range = [&](int cls) {
        const auto lo = std::lower_bound(blobs.begin(), blobs.end(), cls,
                                         [](const Blob &b, int c) { return b.classIndex < c; });
        auto hi = lo;
        while (hi != blobs.end() && hi->classIndex == cls)
            ++hi;
        return std::make_pair(lo, hi);
    };
    // Blobs whose area fits a disc of `radius` there (phantom rejection),
    // mapped to the plane at `height`. First the cheap checks on every blob
    // (edge, area against the grid's footprint), then at most `cap` of the
    // most plausible ones, then the exact footprint and the mapping.
    auto collect = [&](int cls, RobotPatternColor color, double radius, double height, bool refine = false) {
        std::vector<FieldBlob> outBlobs;
        if (cls < 0)
            return outBlobs;
        const bool top = height == hTop;
        const double disc = M_PI * radius * radius;
        // (|log area ratio|, blob, the grid's ratio is inside the window by the slack: no exact check needed)
        struct Plausible
        {
            double score;
            const Blob *blob;
            bool sure;
        };
        std::vector<Plausible> plausible;
        const auto [lo, hi] = range(cls);
        for (auto it = lo; it != hi; ++it) {
            const Blob &b = *it;
            // Cut by the image edge: its centroid is not the object's (and the
            // neighbouring camera sees it whole).
            if (b.left == 0 || b.top == 0 || b.right == m_runs.width - 1 || b.bottom == m_runs.height - 1) {
                ++work.rejectedByArea;
                continue;
            }
            const double approx = top || height == m_config.ballRadius_m ? approxFootprint_m2(b.centroid, top) : 0.0;
            double ratio = 1.0;
            bool sure = false;
            if (approx > 0.0) {
                ratio = double(b.area_px) * approx / disc;
                if (ratio < m_config.minAreaRatio / kFootprintSlack || ratio > m_config.maxAreaRatio * kFootprintSlack) {
                    ++work.rejectedByArea;
                    continue;
                }
                // The grid is far closer than the slack (tst_boundedcost): the exact check would pass too.
                sure = ratio >= m_config.minAreaRatio * kFootprintSlack && ratio <= m_config.maxAreaRatio / kFootprintSlack;
            }
            plausible.push_back({std::abs(std::log(ratio)), &b, sure});
        }
        if (plausible.size() > cap) {
            std::nth_element(plausible.begin(), plausible.begin() + std::ptrdiff_t(cap), plausible.end(),
                             [](const Plausible &a, const Plausible &b) { return a.score < b.score; });
            work.droppedByCap += int(plausible.size() - cap);
            plausible.resize(cap);
            // Back to the regions' order (by area), so results do not depend on the partition.
            std::sort(plausible.begin(), plausible.end(),
                      [](const Plausible &a, const Plausible &b) { return a.blob < b.blob; });
        }
        refine = refine && m_config.refineThesisPatches && m_frame && m_frameFormat == ImageFormat::Bgr;
        for (const Plausible &pb : plausible) {
            const Blob &b = *pb.blob;
            const Eigen::Vector2d pixel = refine ? refinePatch(b, cls + 1) : b.centroid;
            const auto p = m_calibration.pixelToField(pixel, height);
            if (!p) {
                ++work.rejectedByArea;
                continue;
            }
            if (!pb.sure) { // near the window's edge (or off the grid): the exact footprint decides (3 more mappings)
                const double footprint = m_calibration.pixelFootprint_m2(pixel, height);
                const double ratio = double(b.area_px) * footprint / disc;
                if (!(footprint > 0.0) || ratio < m_config.minAreaRatio || ratio > m_config.maxAreaRatio) {
                    ++work.rejectedByArea;
                    continue;
                }
            }
            outBlobs.push_back({&b, *p, color, double(b.area_px)});
        }
        work.candidates += int(outBlobs.size());
        return outBlobs;
    };
    const auto blue = collect(m_blue, RobotPatternColor::Blue, RobotPattern::kSslCenterDotRadius_m, hTop,
                              m_config.blueScheme == PatternScheme::Thesis);
    const auto yellow = collect(m_yellow, RobotPatternColor::Yellow, RobotPattern::kSslCenterDotRadius_m, hTop,
                                m_config.yellowScheme == PatternScheme::Thesis);
    std::vector<FieldBlob> markers = collect(m_pink, RobotPatternColor::Pink, RobotPattern::kSslMarkerDotRadius_m, hTop);
    const auto green = collect(m_green, RobotPatternColor::Green, RobotPattern::kSslMarkerDotRadius_m, hTop);
    markers.insert(markers.end(), green.begin(), green.end());
    const bool anyThesis =
        m_config.blueScheme == PatternScheme::Thesis || m_config.yellowScheme == PatternScheme::Thesis;
    const auto purple = anyThesis ? collect(m_purple, RobotPatternColor::Purple,
                                            RobotPattern::kThesisFrontPatchRadius_m, hTop, true)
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
