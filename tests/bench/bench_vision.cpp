// Vision pipeline speed per frame on one core, against a thesis-style
// OpenCV baseline measured in the same run on the same frames (issue 5):
//   baseline: cvtColor BGR→YCrCb, inRange per colour class, a 3 × 3
//   morphological opening per class, findContours, moments → centroids,
//   then the same field mapping and pattern identification;
//   ours: VisionPipeline (one table look-up per pixel for all classes,
//   run-length encoding, region merge, identification).
// Frames: the synthetic camera (camera 0 of the thesis pair, noise, lighting
// gradient, vignetting, lens distortion) at 780 × 580 and 1280 × 1024 with
// 12 robots + ball (about half of them in this camera's view). Also our
// pipeline on YUYV and Bayer input.
// Usage: bench_vision [--smoke]
#include "BenchTimer.h"

#include "sim/camera/CameraRig.h"
#include "sim/camera/PixelFormatConverter.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/PatternIdentifier.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionPipeline.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstring>

using namespace ssl;
using namespace ssl::vision;

namespace {

volatile std::size_t g_sink = 0;

// The thesis's way (4.2.1–4.2.3) with OpenCV calls, one binary image per colour.
class ThesisBaseline
{
public:
    ThesisBaseline(const ColorThresholds &t, const CameraCalibration &c) : m_t(t), m_calib(c) {}

    std::size_t process(const cv::Mat &bgr)
    {
        cv::cvtColor(bgr, m_ycrcb, cv::COLOR_BGR2YCrCb);
        const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
        std::vector<std::vector<FieldBlob>> perClass(m_t.classes.size());
        m_blobs.clear();
        m_blobs.reserve(512);
        for (std::size_t k = 0; k < m_t.classes.size(); ++k) {
            const ColorClass &c = m_t.classes[k];
            cv::inRange(m_ycrcb, cv::Scalar(c.low[0], c.low[1], c.low[2]), cv::Scalar(c.high[0], c.high[1], c.high[2]),
                        m_mask);
            cv::morphologyEx(m_mask, m_mask, cv::MORPH_OPEN, kernel);
            std::vector<std::vector<cv::Point>> contours;
            cv::findContours(m_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
            for (const auto &contour : contours) {
                const cv::Moments m = cv::moments(contour);
                if (m.m00 < c.minArea_px || m.m00 > c.maxArea_px)
                    continue;
                Blob b;
                b.classIndex = int(k);
                b.area_px = int(m.m00);
                b.centroid = {m.m10 / m.m00, m.m01 / m.m00};
                m_blobs.push_back(b);
                const auto p = m_calib.pixelToField(b.centroid, 0.15);
                if (p)
                    perClass[k].push_back({&m_blobs.back(), *p, colorOf(c.name), double(b.area_px)});
            }
        }
        std::vector<FieldBlob> markers = perClass[std::size_t(m_t.indexOf(classnames::pink()))];
        const auto &green = perClass[std::size_t(m_t.indexOf(classnames::green()))];
        markers.insert(markers.end(), green.begin(), green.end());
        const VisionConfig config;
        auto robots = PatternIdentifier::ssl(Team::Blue, perClass[std::size_t(m_t.indexOf(classnames::blue()))], markers, config);
        const auto y = PatternIdentifier::ssl(Team::Yellow, perClass[std::size_t(m_t.indexOf(classnames::yellow()))], markers, config);
        robots.insert(robots.end(), y.begin(), y.end());
        PatternIdentifier::removeDuplicates(robots, config);
        return robots.size();
    }

private:
    static RobotPatternColor colorOf(const QString &name)
    {
        if (name == classnames::pink())
            return RobotPatternColor::Pink;
        if (name == classnames::green())
            return RobotPatternColor::Green;
        if (name == classnames::yellow())
            return RobotPatternColor::Yellow;
        return RobotPatternColor::Blue;
    }

    ColorThresholds m_t;
    CameraCalibration m_calib;
    cv::Mat m_ycrcb, m_mask;
    std::vector<Blob> m_blobs;
};

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    cv::setNumThreads(1); // one core
    const int frames = smoke ? 3 : 30;
    const int reps = smoke ? 1 : 5;
    const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
    if (!th.thresholds) {
        std::fprintf(stderr, "%s\n", qPrintable(th.error));
        return 1;
    }
    const FieldGeometry field = FieldGeometry::divisionB();
    std::printf("vision per frame, one core, camera 0 of the thesis pair, 12 robots + ball on the field,\n"
                "noise + lighting gradient + vignetting + lens distortion; median of %d frames x %d\n", frames, reps);
    std::printf("%-11s %12s %9s %9s %10s %8s %10s %10s   robots (ours/baseline)\n", "resolution", "baseline ms",
                "ours ms", "ratio", "segment", "regions", "yuyv ms", "bayer ms");
    for (const auto &res : {std::pair<int, int>{780, 580}, std::pair<int, int>{1280, 1024}}) {
        sim::CameraRig::Options ro;
        ro.width_px = res.first;
        ro.height_px = res.second;
        const sim::CameraRig rig = sim::CameraRig::thesisPair(field, ro);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.realism.lightingGradient = so.realism.vignetting = so.realism.sensorNoise = sim::RealismKnob::on();
        sim::SyntheticCamera cam(0, rig.camera(0), so);
        sim::SyntheticScene scene(field, sim::SyntheticScene::twelveRobots(), true, 3);
        std::vector<cv::Mat> bgr, yuyv, bayer;
        for (int f = 0; f < frames; ++f) {
            const sim::WorldTruth w = scene.next();
            bgr.push_back(cam.render(w, std::uint64_t(f)).image);
            yuyv.push_back(sim::PixelFormatConverter::fromBgr(bgr.back(), sim::PixelFormat::Yuyv));
            bayer.push_back(sim::PixelFormatConverter::fromBgr(bgr.back(), sim::PixelFormat::BayerBg));
        }
        const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(0, rig.camera(0));
        VisionPipeline ours(0, *th.thresholds, calib);
        ours.warmUp(ImageFormat::Bgr);
        ours.warmUp(ImageFormat::Yuyv);
        ThesisBaseline baseline(*th.thresholds, calib);

        std::size_t robotsOurs = 0, robotsBase = 0;
        std::vector<double> tOurs, tBase, tYuyv, tBayer, tSeg, tReg;
        for (int f = 0; f < frames; ++f) {
            tBase.push_back(medianMs(reps, [&] { robotsBase += baseline.process(bgr[std::size_t(f)]); }));
            tOurs.push_back(medianMs(reps, [&] {
                const VisionResult r = ours.process(bgr[std::size_t(f)], ImageFormat::Bgr, std::uint32_t(f), 0.0);
                robotsOurs += r.detections.robots.size();
                tSeg.push_back(r.timings.segment_ms);
                tReg.push_back(r.timings.regions_ms);
            }));
            tYuyv.push_back(medianMs(reps, [&] {
                g_sink = g_sink + ours.process(yuyv[std::size_t(f)], ImageFormat::Yuyv, 0, 0.0).detections.robots.size();
            }));
            tBayer.push_back(medianMs(reps, [&] {
                g_sink = g_sink + ours.process(bayer[std::size_t(f)], ImageFormat::BayerBg, 0, 0.0).detections.robots.size();
            }));
        }
        auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        };
        const double b = median(tBase), o = median(tOurs);
        std::printf("%4d x %-4d %12.3f %9.3f %8.1fx %10.3f %8.3f %10.3f %10.3f   %.1f / %.1f\n", res.first, res.second,
                    b, o, b / o, median(tSeg), median(tReg), median(tYuyv), median(tBayer),
                    double(robotsOurs) / double(frames * reps), double(robotsBase) / double(frames * reps));
    }
    return 0;
}
