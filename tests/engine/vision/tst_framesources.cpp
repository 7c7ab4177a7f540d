// Frame sources: a video file written with cv::VideoWriter, an image folder,
// a missing source (reported, retried with back-off, never blocking), the
// synthetic camera through the capture thread into VisionDetectionSource, and
// merging two cameras' detections.
#include "../../common/HardThesisCamera.h"
#include "sim/camera/CameraRig.h"
#include "vision/CameraMerger.h"
#include "vision/CaptureWorker.h"
#include "vision/FrameSourceFactory.h"
#include "vision/ImageFolderSource.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticFrameSource.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"
#include "vision/VideoCaptureSource.h"
#include "vision/VisionDetectionSource.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;
using namespace ssl::vision;

namespace {

// Frame k: grey level 20 + 10·k with a white square at x = 10 + 5·k.
cv::Mat testImage(int k)
{
    cv::Mat img(120, 160, CV_8UC3, cv::Scalar::all(20 + 10 * k));
    cv::rectangle(img, cv::Rect(10 + 5 * k, 40, 20, 20), cv::Scalar::all(255), cv::FILLED);
    return img;
}

} // namespace

class TstFrameSources : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void videoFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("clip.avi"));
        {
            cv::VideoWriter writer(path.toStdString(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                   30.0, cv::Size(160, 120));
            QVERIFY(writer.isOpened());
            for (int k = 0; k < 8; ++k)
                writer.write(testImage(k));
        }
        VideoCaptureSource source(path, 2);
        QVERIFY(!source.isLive());
        QString error;
        QVERIFY2(source.open(error), qPrintable(error));
        Frame f;
        for (int k = 0; k < 8; ++k) {
            QCOMPARE(source.grab(f, error), FrameSource::Grab::Frame);
            QCOMPARE(f.image.size(), cv::Size(160, 120));
            QCOMPARE(f.cameraId, 2);
            QCOMPARE(f.frameNumber, std::uint64_t(k));
            // MJPEG is lossy: the background level and the square's place survive.
            QVERIFY(std::abs(cv::mean(f.image(cv::Rect(100, 100, 40, 15)))[0] - (20 + 10 * k)) < 4.0);
            QVERIFY(cv::mean(f.image(cv::Rect(14 + 5 * k, 44, 12, 12)))[0] > 240.0);
        }
        QCOMPARE(source.grab(f, error), FrameSource::Grab::End);
        // Auto exposure on a file: refused with the reason, and frames keep factor 1.
        QVERIFY(!source.setExposure(0.8, error));
        QVERIFY2(error.contains(path) && error.contains(QStringLiteral("no exposure")), qPrintable(error));
        QVERIFY(!source.setWhiteBalance(1.1, 0.9, error));
        QVERIFY2(error.contains(QStringLiteral("no white balance")), qPrintable(error));
        QCOMPARE(f.exposure, 1.0);

        // Through the capture thread: a file waits for its reader, so nothing is dropped.
        CaptureWorker worker(FrameSourceFactory::create(path));
        worker.start();
        int frames = 0;
        std::uint64_t last = 0;
        while (auto frame = worker.waitLatest(5.0)) {
            QVERIFY(frames == 0 || frame->frameNumber == last + 1);
            last = frame->frameNumber;
            ++frames;
        }
        QCOMPARE(frames, 8);
        QCOMPARE(worker.status().dropped, std::uint64_t(0));
        QVERIFY(worker.status().state == CaptureWorker::Status::State::Ended);
    }

    void imageFolder()
    {
        QTemporaryDir dir;
        for (int k = 0; k < 3; ++k)
            QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("f%1.png").arg(k)).toStdString(), testImage(k)));
        QFile bad(dir.filePath(QStringLiteral("f9.png")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("not a png");
        bad.close();
        auto source = FrameSourceFactory::create(dir.path());
        QString error;
        QVERIFY(source->open(error));
        Frame f;
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(source->grab(f, error), FrameSource::Grab::Frame);
            QCOMPARE(cv::norm(f.image, testImage(k), cv::NORM_INF), 0.0); // PNG is lossless
        }
        QCOMPARE(source->grab(f, error), FrameSource::Grab::Error);
        QVERIFY(error.contains(QStringLiteral("f9.png")));
        QCOMPARE(source->grab(f, error), FrameSource::Grab::End);
        // An image folder cannot set an exposure: FrameSource's default says so by name.
        QVERIFY(!source->setExposure(1.2, error));
        QVERIFY2(error.contains(source->name()) && error.contains(QStringLiteral("exposure")), qPrintable(error));
        ImageFolderSource missing(dir.filePath(QStringLiteral("nothing")));
        QVERIFY(!missing.open(error));
        QVERIFY(error.contains(QStringLiteral("no such folder")));
    }

    void missingCameraIsRetriedWithoutBlocking()
    {
        CaptureWorker::Options o;
        o.initialRetry_s = 0.01;
        o.maxRetry_s = 0.04;
        CaptureWorker worker(std::make_unique<VideoCaptureSource>(QStringLiteral("/dev/video-nonexistent-77")), o);
        worker.start();
        QElapsedTimer t;
        t.start();
        QVERIFY(!worker.takeLatest()); // returns at once
        QTRY_VERIFY_WITH_TIMEOUT(worker.status().errors >= 3, 5000);
        const auto s = worker.status();
        QVERIFY(s.state == CaptureWorker::Status::State::Retrying);
        QVERIFY(s.lastError.contains(QStringLiteral("/dev/video-nonexistent-77")));
        QCOMPARE(s.nextRetry_s, 0.04); // doubled up to the cap
        worker.stop();
        QVERIFY(worker.status().state == CaptureWorker::Status::State::Stopped);
    }

    void exposureRefusedIsSaidOnce()
    {
        // Auto exposure on a camera that cannot set it (the synthetic camera
        // behind FrameSource's default): once the loop has a reference and the
        // light changes it asks, the runner reports ExposureRefused once (both
        // refusals: exposure and white balance), and the pipeline stops asking.
        struct Fixed : FrameSource
        {
            explicit Fixed(sim::SyntheticFrameSource s) : inner(std::move(s)) {}
            sim::SyntheticFrameSource inner;
            QString name() const override { return QStringLiteral("fixed camera"); }
            bool isLive() const override { return true; }
            bool open(QString &e) override { return inner.open(e); }
            void close() override {}
            Grab grab(Frame &out, QString &e) override { return inner.grab(out, e); }
        };
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.realism.daylight = sim::RealismKnob::on();
        so.realism.seed = 4;
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        VisionConfig config;
        config.autoExposure = true;
        config.onlineUpdateEvery_frames = 1;
        VisionRunner runner(*th.thresholds, config);
        const auto &cam = rig.cameras().front();
        // 20 s of daylight between frames: the light moves at once.
        auto source = std::make_unique<Fixed>(sim::SyntheticFrameSource(sim::SyntheticCamera(cam.id, cam.model, so),
                                                                                  [](std::uint64_t n) {
                                                                                      sim::WorldTruth w;
                                                                                      w.time_s = 20.0 * double(n);
                                                                                      return w;
                                                                                  }));
        QVERIFY(runner.addCamera(cam.id, std::move(source), sim::SimCameraBridge::calibrationOf(cam.id, cam.model),
                                 VisionRunner::Capture::Inline));
        int refused = 0;
        QString message;
        for (int k = 0; k < 10; ++k)
            for (const auto &e : runner.step().events)
                if (e.kind == VisionRunner::Event::Kind::ExposureRefused)
                    ++refused, message = e.message;
        QVERIFY(refused >= 1 && refused <= 2);
        QVERIFY2(message.contains(QStringLiteral("fixed camera")), qPrintable(message));
        const ExposureStatus &st = runner.pipeline(cam.id)->exposureStatus();
        QVERIFY(!st.supported || !st.balanceSupported);
        QVERIFY(st.updates >= 9);
    }

    void syntheticCameraThroughTheDetectionSource()
    {
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        sim::WorldTruth world;
        sim::RobotTruth a;
        a.robot = {Team::Blue, 5};
        a.position_m = {-0.1, 0.5}; // in the overlap of both cameras
        a.orientation_rad = 1.0;
        world.robots.push_back(a);
        sim::BallTruth ball;
        ball.position_m = {-2.0, -1.0, ball.radius_m};
        world.ball = ball;
        VisionDetectionSource source;
        for (const auto &cam : rig.cameras()) {
            VisionPipeline p(cam.id, *th.thresholds, sim::SimCameraBridge::calibrationOf(cam.id, cam.model));
            p.warmUp(ImageFormat::Bgr);
            source.addCamera(std::make_unique<sim::SyntheticFrameSource>(sim::SyntheticCamera(cam.id, cam.model, so),
                                                                    [world](std::uint64_t) { return world; }, 0, 100.0),
                             std::move(p));
        }
        QCOMPARE(source.cameraCount(), 2);
        std::vector<DetectionFrame> frames;
        auto bothCameras = [&] {
            for (const DetectionFrame &f : source.takeDetections())
                frames.push_back(f);
            bool c0 = false, c1 = false;
            for (const DetectionFrame &f : frames)
                c0 = c0 || f.cameraId == 0, c1 = c1 || f.cameraId == 1;
            return c0 && c1;
        };
        QTRY_VERIFY_WITH_TIMEOUT(bothCameras(), 10000);
        QVERIFY(source.lastResult(0) && source.lastResult(1));
        QVERIFY(source.status(0)->frames > 0);
        QVERIFY(!source.status(7));
        const auto snap = source.snapshot(0, 0.5);
        QVERIFY(snap);
        QCOMPARE(snap->image.cols, 390);
        QCOMPARE(snap->image.rows, 290);
        QCOMPARE(snap->scale, 0.5);
        QVERIFY(!source.snapshot(7));
        // Both cameras see robot 5; camera 0 sees the ball. Merged: one of each.
        std::vector<DetectionFrame> latest{source.lastResult(0)->detections, source.lastResult(1)->detections};
        QCOMPARE(int(latest[0].robots.size()), 1);
        QCOMPARE(int(latest[1].robots.size()), 1);
        const DetectionFrame merged = CameraMerger::merge(latest);
        QCOMPARE(merged.cameraId, CameraMerger::kMergedCameraId);
        QCOMPARE(int(merged.robots.size()), 1);
        QCOMPARE(int(merged.balls.size()), 1);
        QVERIFY((merged.robots[0].position_m - a.position_m).norm() < 0.005);
        QVERIFY(std::abs(merged.robots[0].orientation_rad - 1.0) < 0.02);
        QVERIFY((merged.balls[0].position_m - ball.position_m.head<2>()).norm() < 0.005);
    }

    void thresholdsSwapInWithoutStalling()
    {
        const ThresholdsLoad th = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY(th.thresholds);
        VisionPipeline p(0, *th.thresholds, CameraCalibration{});
        cv::Mat img(60, 80, CV_8UC3, cv::Scalar(45, 115, 35));
        cv::circle(img, {40, 30}, 6, cv::Scalar(15, 110, 250), cv::FILLED); // orange
        QCOMPARE(int(p.process(img, ImageFormat::Bgr, 0, 0.0).blobs.size()), 1);
        ColorThresholds none = *th.thresholds;
        none.find(classnames::ball())->low[ColorClass::Y] = 250; // orange (Y 141) no longer matches
        p.setThresholdsInBackground(none);
        QVERIFY(p.thresholdsPending());
        // Frames keep flowing with the old thresholds until the new table is ready.
        QTRY_VERIFY_WITH_TIMEOUT(p.process(img, ImageFormat::Bgr, 1, 0.0).blobs.empty(), 10000);
        QVERIFY(p.thresholds() == none);
    }

    void mergerAveragesByConfidence()
    {
        DetectionFrame f0, f1;
        f0.cameraId = 0, f1.cameraId = 1;
        f0.frameNumber = 4, f1.frameNumber = 5;
        RobotDetection r;
        r.robot = {Team::Yellow, 2};
        r.position_m = {0.0, 0.0};
        r.orientation_rad = M_PI - 0.1;
        r.confidence = 1.0;
        f0.robots.push_back(r);
        r.position_m = {0.03, 0.0};
        r.orientation_rad = -M_PI + 0.1; // across the ±π seam
        r.confidence = 0.5;
        f1.robots.push_back(r);
        BallDetection b;
        b.position_m = {1.0, 1.0};
        f0.balls.push_back(b);
        b.position_m = {2.0, 1.0}; // a second ball far away stays separate
        f1.balls.push_back(b);
        const DetectionFrame m = CameraMerger::merge({f0, f1});
        QCOMPARE(m.frameNumber, 5u);
        QCOMPARE(int(m.robots.size()), 1);
        QVERIFY(std::abs(m.robots[0].position_m.x() - 0.01) < 1e-12); // (1·0 + 0.5·0.03)/1.5
        QVERIFY(std::abs(std::abs(m.robots[0].orientation_rad) - M_PI) < 0.04);
        QCOMPARE(int(m.balls.size()), 2);
    }
};

QTEST_GUILESS_MAIN(TstFrameSources)
#include "tst_framesources.moc"
