// Vision accuracy on the synthetic camera with sensor noise, a lighting
// gradient and lens distortion on (the conditions), against its ground truth, on a
// fixed seed: 12 robots + ball placed at random every frame, both cameras of
// the thesis pair at 780 × 580. Targets (issue 5): position median ≤ 3 mm and
// p99 ≤ 10 mm, orientation median ≤ 1° and p99 ≤ 3°, id ≥ 99.9 %, no
// phantoms. CTest runs 150 frames (300 camera frames); `--long` runs 10,000
// frames (20,000 camera frames).
#include "sim/camera/CameraRig.h"
#include "sim/camera/SyntheticCamera.h"
#include "sim/camera/AccuracyEvaluator.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"

#include <QtTest>

#include <cstring>

using namespace ssl;
using namespace ssl::vision;

namespace {
int g_frames = 150;

sim::AccuracyEvaluator::Summary measure(sim::PixelFormat format, int frames, int width, int height, bool vignetting = false)
{
    const FieldGeometry field = FieldGeometry::divisionB();
    sim::CameraRig::Options ro;
    ro.width_px = width;
    ro.height_px = height;
    const sim::CameraRig rig = sim::CameraRig::thesisPair(field, ro);
    sim::SyntheticCamera::Options so;
    so.field = field;
    so.format = format;
    so.realism.lightingGradient = sim::RealismKnob::on();
    so.realism.vignetting.enabled = vignetting;
    so.realism.sensorNoise = sim::RealismKnob::on();
    so.realism.seed = 2024;
    std::vector<sim::SyntheticCamera> cams = sim::SyntheticCamera::fromRig(rig, so);
    const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
    if (!th.thresholds)
        qFatal("%s", qPrintable(th.error));
    std::vector<VisionPipeline> pipelines;
    for (const auto &c : cams)
        pipelines.emplace_back(c.cameraId(), *th.thresholds, sim::SimCameraBridge::calibrationOf(c.cameraId(), c.model()));
    sim::AccuracyEvaluator::Options eo;
    eo.width_px = width;
    eo.height_px = height;
    // Count robots whose whole top (0.09 m radius) is in the image: a 0.1 m margin in pixels.
    const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(0, cams[0].model());
    eo.margin_px = 0.1 / std::sqrt(calib.pixelFootprint_m2({0.5 * width, 0.5 * height}, 0.15));
    sim::AccuracyEvaluator eval(eo);
    sim::SyntheticScene scene(field, sim::SyntheticScene::twelveRobots(), true, 42);
    for (int f = 0; f < frames; ++f) {
        const sim::WorldTruth w = scene.next(f / 60.0);
        for (std::size_t i = 0; i < cams.size(); ++i) {
            const sim::CameraFrame frame = cams[i].render(w, std::uint64_t(f));
            eval.add(sim::SimCameraBridge::process(pipelines[i], frame).detections, frame.truth);
        }
    }
    return eval.summary();
}

void report(const char *what, const sim::AccuracyEvaluator::Summary &s)
{
    qInfo("%s: %lld robot-frames, %lld ball-frames; position median %.2f mm p99 %.2f mm (robots %.2f/%.2f, ball "
          "%.2f/%.2f); orientation median %.2f° p99 %.2f°; id %.4f %%; balls found %lld; phantoms %lld",
          what, (long long)s.robotFrames, (long long)s.ballFrames, s.positionMedian_mm, s.positionP99_mm,
          s.robotPositionMedian_mm, s.robotPositionP99_mm, s.ballPositionMedian_mm, s.ballPositionP99_mm,
          s.orientationMedian_deg, s.orientationP99_deg, 100.0 * s.idAccuracy, (long long)s.ballsFound,
          (long long)s.phantoms);
}

void checkTargets(const sim::AccuracyEvaluator::Summary &s)
{
    QVERIFY(s.robotFrames > 0 && s.ballFrames > 0);
    QVERIFY(s.positionMedian_mm <= 3.0);
    QVERIFY(s.positionP99_mm <= 10.0);
    QVERIFY(s.orientationMedian_deg <= 1.0);
    QVERIFY(s.orientationP99_deg <= 3.0);
    QVERIFY(s.idAccuracy >= 0.999);
    QCOMPARE(s.phantoms, std::int64_t(0));
    QVERIFY(s.ballsFound >= s.ballFrames * 999 / 1000);
}

} // namespace

class TstVisionAccuracy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void bgrMeetsTheTargets()
    {
        const auto s = measure(sim::PixelFormat::Bgr, g_frames, 780, 580);
        report("BGR 780x580", s);
        checkTargets(s);
    }
    void yuyvMeetsTheTargets()
    {
        // 4:2:2 halves the colour resolution; the targets still hold.
        const auto s = measure(sim::PixelFormat::Yuyv, std::max(50, g_frames / 3), 780, 580);
        report("YUYV 780x580", s);
        checkTargets(s);
    }
};

int main(int argc, char **argv)
{
    // `--long`: the 10,000 frames.
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--long") == 0)
            g_frames = 10000;
        else
            args.push_back(argv[i]);
    }
    TstVisionAccuracy t;
    return QTest::qExec(&t, int(args.size()), args.data());
}

#include "tst_visionaccuracy.moc"
