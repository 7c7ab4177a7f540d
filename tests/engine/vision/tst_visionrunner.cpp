// VisionRunner, the one path from frame sources to detections: inline
// cameras give what their pipelines give run by hand on the same frames
// (merged by CameraMerger), several frames per step come frame-major, a new
// calibration moves the detections from the next frame, and ends, errors
// and bad frames come back as events.
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticCamera.h"
#include "sim/camera/SyntheticFrameSource.h"
#include "vision/CameraMerger.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionRunner.h"

#include <QtTest>

#include <deque>

using namespace ssl;
using namespace ssl::vision;

namespace {

// A polled source with frames queued by the test: NoFrame when empty.
class QueueSource : public FrameSource
{
public:
    explicit QueueSource(std::deque<Frame> *frames) : m_frames(frames) {}
    QString name() const override { return QStringLiteral("queue"); }
    bool isLive() const override { return true; }
    bool open(QString &) override { return true; }
    void close() override {}
    Grab grab(Frame &out, QString &) override
    {
        if (m_frames->empty())
            return Grab::NoFrame;
        out = m_frames->front();
        m_frames->pop_front();
        return Grab::Frame;
    }

private:
    std::deque<Frame> *m_frames;
};

// A file-like source: `good` frames, one unreadable one, then the end.
class ShortFileSource : public FrameSource
{
public:
    QString name() const override { return QStringLiteral("short file"); }
    bool isLive() const override { return false; }
    bool open(QString &) override { return true; }
    void close() override {}
    Grab grab(Frame &out, QString &error) override
    {
        ++m_n;
        if (m_n == 1) {
            out.image = cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 0));
            return Grab::Frame;
        }
        if (m_n == 2) {
            error = QStringLiteral("short file: frame 2 unreadable");
            return Grab::Error;
        }
        if (m_n == 3) { // odd width: YUYV needs an even one
            out.image = cv::Mat(4, 5, CV_8UC2, cv::Scalar(0, 0));
            out.format = ImageFormat::Yuyv;
            return Grab::Frame;
        }
        return Grab::End;
    }

private:
    int m_n = 0;
};

sim::WorldTruth oneRobotAndBall()
{
    sim::WorldTruth world;
    sim::RobotTruth a;
    a.robot = {Team::Blue, 5};
    a.position_m = {-0.1, 0.5}; // in the overlap of both cameras
    a.orientation_rad = 1.0;
    world.robots.push_back(a);
    sim::BallTruth ball;
    ball.position_m = {-2.0, -1.0, ball.radius_m};
    world.ball = ball;
    return world;
}

} // namespace

class TestVisionRunner : public QObject
{
    Q_OBJECT

private:
    ColorThresholds m_thresholds;
    std::optional<sim::CameraRig> m_rig;
    FieldGeometry m_field = FieldGeometry::divisionB();

private Q_SLOTS:
    void initTestCase()
    {
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        m_thresholds = *th.thresholds;
        sim::CameraRig::Options ro;
        ro.width_px = 780;
        ro.height_px = 580;
        m_rig.emplace(sim::CameraRig::thesisPair(m_field, ro));
    }

    void inlineCamerasAsThePipelinesByHand()
    {
        sim::SyntheticCamera::Options so;
        so.field = m_field;
        const sim::WorldTruth world = oneRobotAndBall();
        VisionRunner runner(m_thresholds);
        std::vector<sim::SyntheticCamera> byHand;
        std::vector<VisionPipeline> pipelines;
        for (const auto &cam : m_rig->cameras()) {
            const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(cam.id, cam.model);
            QVERIFY(runner.addCamera(cam.id,
                                     std::make_unique<sim::SyntheticFrameSource>(
                                         sim::SyntheticCamera(cam.id, cam.model, so), [world](std::uint64_t) { return world; }),
                                     calib, VisionRunner::Capture::Inline));
            byHand.emplace_back(cam.id, cam.model, so);
            pipelines.emplace_back(cam.id, m_thresholds, calib);
        }
        QCOMPARE(runner.cameraIds(), (std::vector<int>{0, 1}));
        QVERIFY(!runner.snapshot(0)); // nothing yet
        const VisionRunner::Step step = runner.step();
        QVERIFY(step.events.empty());
        QCOMPARE(int(step.cameras.size()), 2);
        std::vector<DetectionFrame> ref;
        for (std::size_t i = 0; i < 2; ++i) {
            const sim::CameraFrame f = byHand[i].render(world, 0);
            ref.push_back(sim::SimCameraBridge::process(pipelines[i], f).detections);
            const DetectionFrame &got = step.cameras[i].result.detections;
            QCOMPARE(step.cameras[i].cameraId, int(i));
            QCOMPARE(got.robots.size(), ref[i].robots.size());
            QCOMPARE(got.balls.size(), ref[i].balls.size());
            for (std::size_t r = 0; r < got.robots.size(); ++r)
                QVERIFY(got.robots[r].position_m == ref[i].robots[r].position_m);
        }
        const DetectionFrame merged = CameraMerger::merge(ref);
        QCOMPARE(step.merged.robots.size(), std::size_t(1));
        QVERIFY(step.merged.robots[0].position_m == merged.robots[0].position_m);
        QCOMPARE(step.merged.balls.size(), std::size_t(1));
        QVERIFY((step.merged.robots[0].position_m - world.robots[0].position_m).norm() < 0.005);

        const auto snap = runner.snapshot(1, 0.5);
        QVERIFY(snap);
        QCOMPARE(snap->image.cols, 390);
        QCOMPARE(snap->status.frames, std::uint64_t(1));
        QVERIFY(!runner.snapshot(7));
        QVERIFY(!runner.setCalibration(7, CameraCalibration{}));

        // A calibration whose camera stands 0.25 m further along y maps
        // every pixel 0.25 m further along y: t' = t − R·Δ.
        const CameraCalibration truth = sim::SimCameraBridge::calibrationOf(1, m_rig->camera(1));
        const Eigen::Matrix3d R = LensModel::rotationOf(truth.rvec());
        const Eigen::Vector3d t = Eigen::Vector3d(truth.tvec()[0], truth.tvec()[1], truth.tvec()[2])
                                  - R * Eigen::Vector3d(0.0, 0.25, 0.0);
        QVERIFY(runner.setCalibration(1, CameraCalibration(1, truth.intrinsics(), truth.rvec(), {t.x(), t.y(), t.z()})));
        const VisionRunner::Step moved = runner.step();
        QCOMPARE(int(moved.cameras.size()), 2);
        QCOMPARE(moved.cameras[1].result.detections.robots.size(), std::size_t(1));
        const Eigen::Vector2d expected = world.robots[0].position_m + Eigen::Vector2d(0.0, 0.25);
        QVERIFY((moved.cameras[1].result.detections.robots[0].position_m - expected).norm() < 0.005);
        QVERIFY((moved.cameras[0].result.detections.robots[0].position_m - world.robots[0].position_m).norm() < 0.005);
    }

    void severalFramesPerStepComeFrameMajor()
    {
        std::deque<Frame> q0, q1;
        for (int k = 0; k < 3; ++k)
            for (std::deque<Frame> *q : {&q0, &q1}) {
                Frame f;
                f.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 0, 0));
                f.frameNumber = std::uint64_t(k);
                f.captureTime_s = k / 60.0;
                q->push_back(f);
            }
        q1.pop_back(); // camera 1 has one frame fewer
        VisionRunner::Options o;
        o.maxFramesPerStep = 8;
        VisionRunner runner(m_thresholds, {}, o);
        QVERIFY(runner.addCamera(3, std::make_unique<QueueSource>(&q0), CameraCalibration{}, VisionRunner::Capture::Inline));
        QVERIFY(runner.addCamera(4, std::make_unique<QueueSource>(&q1), CameraCalibration{}, VisionRunner::Capture::Inline));
        const VisionRunner::Step step = runner.step();
        std::vector<std::pair<int, std::uint64_t>> order;
        for (const auto &c : step.cameras)
            order.emplace_back(c.cameraId, c.frame.frameNumber);
        const std::vector<std::pair<int, std::uint64_t>> expected{{3, 0}, {4, 0}, {3, 1}, {4, 1}, {3, 2}};
        QCOMPARE(order, expected);
        QVERIFY(step.events.empty());
        QVERIFY(!step.ended);
        // Rate from the frames' capture times: 60 Hz.
        QVERIFY(std::abs(runner.status(3)->fps - 60.0) < 1e-6);
        QCOMPARE(runner.status(3)->frames, std::uint64_t(3));
        QVERIFY(runner.step().cameras.empty()); // NoFrame: nothing, no event
    }

    void endsErrorsAndBadFramesAreEvents()
    {
        VisionRunner runner(m_thresholds);
        QVERIFY(runner.addCamera(0, std::make_unique<ShortFileSource>(), CameraCalibration{}, VisionRunner::Capture::Inline));
        QCOMPARE(int(runner.step().cameras.size()), 1);
        const VisionRunner::Step error = runner.step();
        QVERIFY(error.cameras.empty());
        QCOMPARE(int(error.events.size()), 1);
        QCOMPARE(error.events[0].kind, VisionRunner::Event::Kind::GrabError);
        QVERIFY(!error.events[0].live);
        QVERIFY(error.events[0].message.contains(QLatin1String("unreadable")));
        const VisionRunner::Step bad = runner.step();
        QVERIFY(bad.cameras.empty());
        QCOMPARE(int(bad.events.size()), 1);
        QCOMPARE(bad.events[0].kind, VisionRunner::Event::Kind::ProcessError);
        const VisionRunner::Step end = runner.step();
        QVERIFY(end.ended);
        QCOMPARE(end.events[0].kind, VisionRunner::Event::Kind::End);
        QCOMPARE(runner.status(0)->errors, std::uint64_t(1));
        QCOMPARE(runner.status(0)->state, CaptureWorker::Status::State::Ended);
    }
};

QTEST_APPLESS_MAIN(TestVisionRunner)
#include "tst_visionrunner.moc"
