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
// pipeline on YUYV and Bayer input, and on BGR with the sparse probe's vector
// path (LatticeProbe, AVX2 when the CPU has it) forbidden ("portable").
// Usage: bench_vision [--smoke] [--dump DIR]
//   --dump DIR: also write each case's frames (DIR/<case>/frame_NNN.ppm, RGB)
//   and its thresholds (DIR/<case>/thresholds.json), to time another
//   implementation on exactly these frames (README, issue 17).
#include "BenchTimer.h"

#include "sim/camera/CameraRig.h"
#include "sim/camera/PixelFormatConverter.h"
#include "sim/camera/SyntheticCamera.h"
#include "vision/AutoColorCalibrator.h"
#include "vision/GainProbeBits.h"
#include "vision/LatticeProbe.h"
#include "vision/PatternIdentifier.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionPipeline.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>

#include <cstdio>
#include <cstring>
#include <fstream>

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
        // Auto-calibrated thresholds are for the brightness-normalised image: the baseline normalises too.
        if (!m_t.brightness.isIdentity()) {
            if (m_gain.empty())
                m_gain = m_t.brightness.tiles(bgr.cols, bgr.rows);
            BrightnessModel::normaliseBgr(bgr, m_normalised, m_gain);
            cv::cvtColor(m_normalised, m_ycrcb, cv::COLOR_BGR2YCrCb);
        } else {
            cv::cvtColor(bgr, m_ycrcb, cv::COLOR_BGR2YCrCb);
        }
        const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
        std::vector<std::vector<FieldBlob>> perClass(m_t.classes.size());
        m_blobs.clear();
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
            }
        }
        // Mapped once all are found (the pointers stay valid).
        for (const Blob &b : m_blobs) {
            const auto p = m_calib.pixelToField(b.centroid, 0.15);
            if (p)
                perClass[std::size_t(b.classIndex)].push_back(
                    {&b, *p, colorOf(m_t.classes[std::size_t(b.classIndex)].name), double(b.area_px)});
        }
        // A class the thresholds do not have gives no blobs.
        const std::vector<FieldBlob> none;
        auto of = [&](const QString &name) -> const std::vector<FieldBlob> & {
            const int k = m_t.indexOf(name);
            return k < 0 ? none : perClass[std::size_t(k)];
        };
        std::vector<FieldBlob> markers = of(classnames::pink());
        const auto &green = of(classnames::green());
        markers.insert(markers.end(), green.begin(), green.end());
        const VisionConfig config;
        auto robots = PatternIdentifier::ssl(Team::Blue, of(classnames::blue()), markers, config);
        const auto y = PatternIdentifier::ssl(Team::Yellow, of(classnames::yellow()), markers, config);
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
    cv::Mat m_ycrcb, m_mask, m_normalised;
    BrightnessModel::Tiles m_gain;
    std::vector<Blob> m_blobs;
};

struct Case
{
    const char *name;
    int width, height;
    sim::CameraRealism realism;
    bool sslThresholds = true; // the shipped thresholds (else: auto-calibrated on other frames)
};

sim::CameraRealism cleanRealism()
{
    sim::CameraRealism r;
    r.lightingGradient = r.vignetting = r.sensorNoise = sim::RealismKnob::on();
    return r;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// A binary PPM (P6, RGB order) of a BGR frame.
bool writePpm(const cv::Mat &bgr, const QString &path)
{
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << "P6\n" << bgr.cols << " " << bgr.rows << "\n255\n";
    std::vector<char> row(std::size_t(bgr.cols) * 3);
    for (int y = 0; y < bgr.rows; ++y) {
        const std::uint8_t *p = bgr.ptr<std::uint8_t>(y);
        for (int x = 0; x < bgr.cols; ++x)
            row[std::size_t(3 * x)] = char(p[3 * x + 2]), row[std::size_t(3 * x + 1)] = char(p[3 * x + 1]),
                              row[std::size_t(3 * x + 2)] = char(p[3 * x]);
        out.write(row.data(), std::streamsize(row.size()));
    }
    return bool(out);
}

QString slug(const char *name)
{
    QString s = QString::fromLatin1(name);
    s.replace(QLatin1Char(','), QString()).replace(QLatin1Char(' '), QLatin1Char('_'));
    return s;
}

double loadAverage()
{
    std::ifstream in("/proc/loadavg");
    double l = 0.0;
    in >> l;
    return l;
}

} // namespace

int main(int argc, char **argv)
{
    bool smoke = false;
    QString dumpDir;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0) {
            smoke = true;
        } else if (std::strcmp(argv[i], "--dump") == 0 && i + 1 < argc) {
            dumpDir = QString::fromLocal8Bit(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: bench_vision [--smoke] [--dump DIR]\n");
            return 2;
        }
    }
    cv::setNumThreads(1); // one core
    const int frames = smoke ? 3 : 30;
    const int reps = smoke ? 1 : 5;
    const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
    if (!th.thresholds) {
        std::fprintf(stderr, "%s\n", qPrintable(th.error));
        return 1;
    }
    const FieldGeometry field = FieldGeometry::divisionB();
    std::printf("vision per frame, one core, camera 0 of the thesis pair, 12 robots + ball on the field; median of %d "
                "frames x %d\n"
                "clean: noise + lighting gradient + vignetting + lens distortion; hard: CameraRealism::hard (textured\n"
                "carpet variant 1, strong vignetting, white balance, colour cast, marker colours per robot), shipped "
                "thresholds\n(their green class fires on the carpet's texture); hard, auto: the same frames, thresholds from\n"
                "AutoColorCalibrator on 30 frames of another scene\n",
                frames, reps);
    std::printf("CPU: %s; load average at start %.2f; sparse probe: %s\n", cpuModel().c_str(), loadAverage(),
                LatticeProbe::vectorised() ? "AVX2" : "portable (no AVX2)");
    std::printf("%-16s %9s %8s %8s %8s %7s %8s %8s %8s %8s %8s %8s %7s %8s %8s %6s   robots (ours/baseline)\n", "frames",
                "baseline", "dense", "sparse", "portable", "ratio", "segment", "regions", "seg+reg", "identify", "yuyv",
                "bayer", "blobs", "rejected", "dropped", "tiles");
    const std::vector<Case> cases = {{"clean 780x580", 780, 580, cleanRealism()},
                                     {"clean 1280x1024", 1280, 1024, cleanRealism()},
                                     {"hard 780x580", 780, 580, sim::CameraRealism::hard(12, 1)},
                                     {"hard, auto", 780, 580, sim::CameraRealism::hard(12, 1), false}};
    for (const Case &cs : cases) {
        sim::CameraRig::Options ro;
        ro.width_px = cs.width;
        ro.height_px = cs.height;
        const sim::CameraRig rig = sim::CameraRig::thesisPair(field, ro);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.realism = cs.realism;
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
        ColorThresholds thresholds = *th.thresholds;
        if (!cs.sslThresholds) {
            // Thresholds AutoColorCalibrator made from 30 frames of another scene of this camera.
            AutoColorCalibrator cal(calib, {});
            sim::SyntheticScene other(field, sim::SyntheticScene::twelveRobots(), true, 4);
            for (int f = 0; f < 30; ++f)
                cal.addFrame(cam.render(other.next(), std::uint64_t(1000 + f)).image);
            const AutoCalibrationReport rep = cal.calibrate();
            if (!rep.thresholds) {
                std::printf("%-16s auto-calibration failed: %s\n", cs.name, qPrintable(rep.error));
                continue;
            }
            thresholds = *rep.thresholds;
        }
        if (!dumpDir.isEmpty()) {
            const QString dir = QDir(dumpDir).filePath(slug(cs.name));
            QDir().mkpath(dir);
            for (int f = 0; f < frames; ++f)
                if (!writePpm(bgr[std::size_t(f)], QDir(dir).filePath(QString::asprintf("frame_%03d.ppm", f)))) {
                    std::fprintf(stderr, "cannot write %s\n", qPrintable(dir));
                    return 1;
                }
            const QString err = ThresholdsFile::save(thresholds, QDir(dir).filePath(QStringLiteral("thresholds.json")));
            if (!err.isEmpty()) {
                std::fprintf(stderr, "%s\n", qPrintable(err));
                return 1;
            }
        }
        VisionConfig denseConfig;
        denseConfig.sparseSegmentation = false;
        VisionPipeline ours(0, thresholds, calib);
        VisionPipeline dense(0, thresholds, calib, denseConfig);
        ours.warmUp(ImageFormat::Bgr);
        ours.warmUp(ImageFormat::Yuyv);
        dense.warmUp(ImageFormat::Bgr);
        ThesisBaseline baseline(thresholds, calib);
        double foldMs = 0.0; // what the pipeline spends once per thresholds and image size on the vector probe's tables
        int foldLevels = 0;
        if (!thresholds.brightness.isIdentity()) {
            const ColorLut lut(thresholds);
            lut.table(ImageFormat::Bgr);
            const BrightnessModel::Tiles gainTiles = thresholds.brightness.tiles(cs.width, cs.height);
            GainProbeBits bits;
            foldMs = medianMs(5, [&] { bits.build(lut, ImageFormat::Bgr, gainTiles); });
            foldLevels = bits.levels();
        }

        std::size_t robotsOurs = 0, robotsBase = 0;
        std::vector<double> tOurs, tPortable, tDense, tBase, tYuyv, tBayer, tSeg, tReg, tSegReg, tId;
        double blobs = 0, rejected = 0, dropped = 0, tiles = 0;
        for (int f = 0; f < frames; ++f) {
            tBase.push_back(medianMs(reps, [&] { robotsBase += baseline.process(bgr[std::size_t(f)]); }));
            tDense.push_back(medianMs(reps, [&] {
                g_sink = g_sink + dense.process(bgr[std::size_t(f)], ImageFormat::Bgr, 0, 0.0).detections.robots.size();
            }));
            tOurs.push_back(medianMs(reps, [&] {
                const VisionResult r = ours.process(bgr[std::size_t(f)], ImageFormat::Bgr, std::uint32_t(f), 0.0);
                robotsOurs += r.detections.robots.size();
                tSeg.push_back(r.timings.segment_ms);
                tReg.push_back(r.timings.regions_ms);
                tSegReg.push_back(r.timings.segment_ms + r.timings.regions_ms);
                tId.push_back(r.timings.identify_ms);
                blobs += r.work.blobs;
                rejected += r.work.rejectedByArea;
                dropped += r.work.droppedByCap;
                tiles += r.work.tilesSegmented;
            }));
            const bool vectorOn = LatticeProbe::setVectorEnabled(false);
            tPortable.push_back(medianMs(reps, [&] {
                g_sink = g_sink + ours.process(bgr[std::size_t(f)], ImageFormat::Bgr, 0, 0.0).detections.robots.size();
            }));
            LatticeProbe::setVectorEnabled(vectorOn);
            tYuyv.push_back(medianMs(reps, [&] {
                g_sink = g_sink + ours.process(yuyv[std::size_t(f)], ImageFormat::Yuyv, 0, 0.0).detections.robots.size();
            }));
            tBayer.push_back(medianMs(reps, [&] {
                g_sink = g_sink + ours.process(bayer[std::size_t(f)], ImageFormat::BayerBg, 0, 0.0).detections.robots.size();
            }));
        }
        const double n = double(frames * reps);
        const double b = median(tBase), o = median(tOurs);
        std::printf("%-16s %9.3f %8.3f %8.3f %8.3f %6.1fx %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %7.0f %8.0f %8.0f %6.0f   "
                    "%.1f / %.1f\n",
                    cs.name, b, median(tDense), o, median(tPortable), b / o, median(tSeg), median(tReg), median(tSegReg),
                    median(tId), median(tYuyv),
                    median(tBayer), blobs / n, rejected / n, dropped / n, tiles / n, double(robotsOurs) / n,
                    double(robotsBase) / n);
        if (foldLevels > 0)
            std::printf("%-16s (once per thresholds, gain and image size: the vector probe's bits for %d gain levels, %.2f ms)\n",
                        "", foldLevels, foldMs);
    }
    std::printf("load average at end %.2f\n", loadAverage());
    return 0;
}
