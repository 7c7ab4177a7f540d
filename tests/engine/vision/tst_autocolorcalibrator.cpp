// Automatic colour calibration (issue 17), judged on settings it was not
// developed on: the calibrator's constants were tuned on carpet variants 1
// and 2 with camera seeds 1–5 only; these tests use variants 0, 3 and 4 and
// camera seeds 101, 202, 303 (white balance, colour cast, carpet texture and
// marker paint all follow from the seed). Per camera it sees 30 frames of one
// scene; vision then runs with the thresholds it made on other frames (other
// placements, other noise) and is measured against the ground truth.
// Targets (issue 17): SSL ids ≥ 99.9 %, thesis ids ≥ 99 %, position median
// ≤ 1 mm, SSL orientation p99 ≤ 3°. `--long` evaluates 2,000 frames per setting.
#include "../../common/HardThesisCamera.h"

#include "sim/camera/AutoCalibrationTrial.h"
#include "vision/VisionPipeline.h"
#include "vision/AutoColorCalibrator.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <algorithm>
#include <cstring>

using namespace ssl;
using namespace ssl::vision;

namespace {
int g_evalFrames = 100;

void report(const char *what, const sim::AutoCalibrationTrial::Outcome &o)
{
    const auto &s = o.accuracy;
    qInfo("%s: %lld robot-frames; id %.3f %%; position median %.2f mm p99 %.2f mm; orientation median %.2f° p99 "
          "%.2f°; balls %lld/%lld; phantoms %lld; %.1f blobs/frame, %.2f dropped/frame",
          what, (long long)s.robotFrames, 100.0 * s.idAccuracy, s.robotPositionMedian_mm, s.robotPositionP99_mm,
          s.orientationMedian_deg, s.orientationP99_deg, (long long)s.ballsFound, (long long)s.ballFrames,
          (long long)s.phantoms, o.blobsPerFrame, o.droppedPerFrame);
    for (const auto &c : o.cameras)
        qInfo("camera %d:\n%s", c.cameraId, qPrintable(c.report.summaryText()));
}

// YCrCb of a BGR colour, the way OpenCV converts it.
std::array<std::uint8_t, 3> ycrcb(Bgr c)
{
    cv::Mat m(1, 1, CV_8UC3, cv::Scalar(c.b, c.g, c.r)), o;
    cv::cvtColor(m, o, cv::COLOR_BGR2YCrCb);
    const cv::Vec3b v = o.at<cv::Vec3b>(0, 0);
    return {{v[0], v[1], v[2]}};
}

bool contains(const ColorClass &c, const std::array<std::uint8_t, 3> &v) { return c.contains(v[0], v[1], v[2]); }

} // namespace

class TstAutoColorCalibrator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void sslPatternsOnHeldOutCameras_data()
    {
        // minIds: the 99.9 %, reached on every held-out setting since
        // the BrightnessModel (README "Automatic colour calibration": 100 %
        // on all three; before it 97.2 %, 99.84 %, 98.8 %).
        QTest::addColumn<int>("variant");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("minIds");
        QTest::newRow("carpet 3, camera seed 101") << 3 << 101 << 0.999;
        QTest::newRow("carpet 4, camera seed 202") << 4 << 202 << 0.999;
        QTest::newRow("carpet 0, camera seed 303") << 0 << 303 << 0.999;
    }
    void sslPatternsOnHeldOutCameras()
    {
        QFETCH(int, variant);
        QFETCH(int, seed);
        QFETCH(double, minIds);
        sim::AutoCalibrationTrial::Options o;
        o.realism = sim::CameraRealism::hard(std::uint64_t(seed), variant);
        o.calibrationSceneSeed = std::uint64_t(seed) + 1;
        o.evaluationSceneSeed = std::uint64_t(seed) + 2;
        o.evaluationFrames = g_evalFrames;
        const auto out = sim::AutoCalibrationTrial::run(o);
        report(QTest::currentDataTag(), out);
        QVERIFY(out.calibrated);
        // The hard camera's corners get under half the centre's light
        // (CameraRealism::kHardVignetting): the fitted gain must span that.
        for (const auto &c : out.cameras)
            QVERIFY2(c.report.brightnessLow < 0.75 && c.report.brightnessHigh > 1.0,
                     qPrintable(QStringLiteral("gain %1–%2").arg(c.report.brightnessLow).arg(c.report.brightnessHigh)));
        const auto &s = out.accuracy;
        QVERIFY(s.robotFrames > 500);
        if (s.idAccuracy < 0.999)
            qInfo("below the issue's 99.9 %% ids: %.3f %%", 100.0 * s.idAccuracy);
        QVERIFY2(s.idAccuracy >= minIds, qPrintable(QString::number(100.0 * s.idAccuracy, 'f', 3)));
        QVERIFY(s.robotPositionMedian_mm <= 1.0);
        QVERIFY(s.orientationP99_deg <= 3.0);
    }

    void thesisPatternOnHeldOutCameras_data()
    {
        // minIds: the 99 % (100 % measured on both; before the BrightnessModel 98.3 % and 99.35 %).
        QTest::addColumn<int>("variant");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("minIds");
        QTest::newRow("carpet 3, camera seed 101") << 3 << 101 << 0.99;
        QTest::newRow("carpet 4, camera seed 202") << 4 << 202 << 0.99;
    }
    void thesisPatternOnHeldOutCameras()
    {
        QFETCH(int, variant);
        QFETCH(int, seed);
        QFETCH(double, minIds);
        sim::AutoCalibrationTrial::Options o;
        o.scheme = PatternScheme::Thesis;
        o.realism = sim::CameraRealism::hard(std::uint64_t(seed), variant);
        o.calibrationFrames = 60; // two robots a frame: more frames for as many patterns
        o.calibrationSceneSeed = std::uint64_t(seed) + 1;
        o.evaluationSceneSeed = std::uint64_t(seed) + 2;
        o.evaluationFrames = 3 * g_evalFrames;
        const auto out = sim::AutoCalibrationTrial::run(o);
        report(QTest::currentDataTag(), out);
        QVERIFY(out.calibrated);
        const auto &s = out.accuracy;
        QVERIFY(s.robotFrames > 300);
        if (s.idAccuracy < 0.99)
            qInfo("below the issue's 99 %% ids: %.3f %%", 100.0 * s.idAccuracy);
        QVERIFY2(s.idAccuracy >= minIds, qPrintable(QString::number(100.0 * s.idAccuracy, 'f', 3)));
        QVERIFY(s.robotPositionMedian_mm <= 1.0);
    }

    void ballClassFromTheBallNotTheLines()
    {
        // A development setting (not held out) where the ball was lost on half
        // the frames: camera 0 sees the ball in 11 of its 30 calibration frames,
        // and in the other 19 the most orange blob off the robots was a tinted
        // line mark (Cr − Cb ≈ 30 against the ball's ≈ 100), the median of the
        // ball's candidates. Every ball in view and not occluded is found now.
        sim::AutoCalibrationTrial::Options o;
        o.realism = sim::CameraRealism::hard(13, 0);
        o.calibrationSceneSeed = 14;
        o.evaluationSceneSeed = 15;
        o.evaluationFrames = 30;
        const auto out = sim::AutoCalibrationTrial::run(o);
        report("carpet 0, camera seed 13", out);
        QVERIFY(out.calibrated);
        QVERIFY(out.accuracy.ballFrames >= 25);
        QCOMPARE(out.accuracy.ballsFound, out.accuracy.ballFrames);
        for (const auto &c : out.cameras) {
            const auto it = std::find_if(c.report.classes.begin(), c.report.classes.end(),
                                         [](const auto &k) { return k.name == classnames::ball(); });
            QVERIFY(it != c.report.classes.end());
            QVERIFY2(it->mean[1] - it->mean[2] > 60.0, qPrintable(QString::number(it->mean[1] - it->mean[2])));
        }
    }

    void ballSeedFindsABallThatAlwaysLiesAtARobot()
    {
        // Calibration frames in which a robot dribbles the ball (it touches the
        // robot's front in every frame): the automatic pass takes no blob within
        // 0.15 m of a robot for the ball, so without help the ball class is
        // missing or made of something else. One click on the ball of the last
        // frame seeds it.
        testing::HardThesisCamera cam(41, 2, 42);
        AutoColorCalibrator plain(cam.calibration(), {}), seeded(cam.calibration(), {});
        sim::CameraFrame last;
        for (int f = 0; f < 20; ++f) {
            last = cam.nextDribbling(std::uint64_t(f));
            QVERIFY(plain.addFrame(last.image));
            QVERIFY(seeded.addFrame(last.image));
        }
        Eigen::Vector2d ballPx(-1, -1);
        for (const sim::ObjectTruth &t : last.truth)
            if (t.kind == sim::ObjectTruth::Kind::Ball && !t.occluded)
                ballPx = t.pixel;
        QVERIFY(ballPx.x() >= 0.0);
        QString error;
        QVERIFY(!seeded.addSeed(AutoColorCalibrator::SeedRole::Ball, Eigen::Vector2d(-3, 10), &error));
        QVERIFY2(error.contains(QLatin1String("outside")), qPrintable(error));
        QVERIFY2(seeded.addSeed(AutoColorCalibrator::SeedRole::Ball, ballPx + Eigen::Vector2d(1.0, -1.0), &error),
                 qPrintable(error));
        const AutoCalibrationReport a = plain.calibrate(), b = seeded.calibrate();
        QVERIFY(a.thresholds && b.thresholds);
        QCOMPARE(b.seeds, 1);
        QVERIFY(b.thresholds->find(classnames::ball()));
        // Vision with each on ordinary frames (the ball anywhere): a ball in
        // view, not occluded, is found when a detection is within 30 mm of it.
        const VisionConfig config = sim::AutoCalibrationTrial::visionConfig(PatternScheme::SslStandard);
        VisionPipeline pa(0, *a.thresholds, cam.calibration(), config), pb(0, *b.thresholds, cam.calibration(), config);
        int ballFrames = 0, foundA = 0, foundB = 0;
        for (int f = 0; f < 40; ++f) {
            const sim::CameraFrame frame = cam.next(std::uint64_t(1000 + f));
            const sim::ObjectTruth *ball = nullptr;
            for (const sim::ObjectTruth &t : frame.truth)
                if (t.kind == sim::ObjectTruth::Kind::Ball && !t.occluded && t.pixel.x() > 10 && t.pixel.y() > 10
                    && t.pixel.x() < frame.image.cols - 10 && t.pixel.y() < frame.image.rows - 10)
                    ball = &t;
            if (!ball)
                continue;
            ++ballFrames;
            auto found = [&](VisionPipeline &p) {
                for (const auto &d : sim::SimCameraBridge::process(p, frame).detections.balls)
                    if ((d.position_m - ball->position_m).norm() < 0.03)
                        return 1;
                return 0;
            };
            foundA += found(pa);
            foundB += found(pb);
        }
        qInfo("balls found: %d/%d without the seed, %d/%d with it", foundA, ballFrames, foundB, ballFrames);
        QVERIFY(ballFrames >= 10);
        QVERIFY2(2 * foundA < ballFrames, qPrintable(QString::number(foundA)));
        QVERIFY2(foundB >= 0.95 * ballFrames, qPrintable(QString::number(foundB)));
    }

    void robotSeedRecoversATeamWhosePatternsAreNeverConfirmed()
    {
        // Calibration frames in which every yellow robot has lost its
        // front-left marker dot (painted over with its top's colour in the
        // image, as a worn-off or taped-over dot looks): three dots on its
        // ring, so no yellow pattern is confirmed and the automatic pass has
        // no yellow class. One click on a yellow robot's centre in the last
        // frame seeds it: its centre dot, its ring dots and the unconfirmed
        // dots of its colour on robot tops in every frame. Vision then runs
        // on ordinary frames (every dot there).
        testing::HardThesisCamera cam(61, 2, 62);
        const CameraCalibration calibration = cam.calibration();
        const VisionConfig config = sim::AutoCalibrationTrial::visionConfig(PatternScheme::SslStandard);
        AutoColorCalibrator plain(calibration, {}), seeded(calibration, {});
        Eigen::Vector2d click(-1, -1);
        int yellowPlaced = 0;
        auto pixelOf = [&](const sim::RobotTruth &r, double x_m, double y_m) {
            const Eigen::Vector2d at = r.position_m + Eigen::Rotation2Dd(r.orientation_rad) * Eigen::Vector2d(x_m, y_m);
            return calibration.fieldToPixel(Eigen::Vector3d(at.x(), at.y(), config.robotHeight_m));
        };
        for (int f = 0; f < 20; ++f) {
            const sim::WorldTruth w = cam.scene.next();
            sim::CameraFrame frame = cam.camera.render(w, std::uint64_t(f));
            for (const sim::RobotTruth &r : w.robots) {
                if (r.robot.team != Team::Yellow)
                    continue;
                const auto dot = pixelOf(r, RobotPattern::kSslFrontDotX_m, RobotPattern::kSslFrontDotY_m);
                const auto top = pixelOf(r, 0.045, 0.0); // in the front gap: bare top
                const auto centre = pixelOf(r, 0.0, 0.0);
                if (!dot || !top || !centre || top->x() < 0 || top->y() < 0 || top->x() >= frame.image.cols
                    || top->y() >= frame.image.rows)
                    continue;
                const double radius_px = RobotPattern::kSslMarkerDotRadius_m / std::sqrt(calibration.pixelFootprint_m2(*centre, config.robotHeight_m));
                const cv::Vec3b topColour = frame.image.at<cv::Vec3b>(int(top->y()), int(top->x()));
                cv::circle(frame.image, cv::Point(int(std::lround(dot->x())), int(std::lround(dot->y()))),
                           int(std::ceil(radius_px + 1.5)), cv::Scalar(topColour[0], topColour[1], topColour[2]), cv::FILLED);
                ++yellowPlaced;
            }
            QVERIFY(plain.addFrame(frame.image));
            QVERIFY(seeded.addFrame(frame.image));
            for (const sim::ObjectTruth &t : frame.truth)
                if (t.kind == sim::ObjectTruth::Kind::Robot && t.robot.team == Team::Yellow && !t.occluded && t.pixel.x() > 30
                    && t.pixel.y() > 30 && t.pixel.x() < frame.image.cols - 30 && t.pixel.y() < frame.image.rows - 30)
                    click = t.pixel;
        }
        QVERIFY(yellowPlaced >= 20); // yellow robots with a dot painted over, over all frames
        QVERIFY(click.x() >= 0.0);
        QString error;
        QVERIFY2(seeded.addSeed(AutoColorCalibrator::SeedRole::Robot, click + Eigen::Vector2d(0.5, -0.5), &error),
                 qPrintable(error));
        const AutoCalibrationReport a = plain.calibrate(), b = seeded.calibrate();
        QVERIFY2(a.thresholds, qPrintable(a.error));
        QVERIFY2(b.thresholds, qPrintable(b.error));
        QVERIFY(a.thresholds->find(classnames::blue()));
        QVERIFY2(!a.thresholds->find(classnames::yellow()), "the automatic pass found yellow: the scene does not test the seed");
        QCOMPARE(b.seeds, 1);
        QVERIFY(b.thresholds->find(classnames::yellow()));
        // Vision with each on ordinary frames (robots anywhere): a robot in
        // view (its whole top 30 px inside), not occluded, is identified when
        // a detection of its team and id is within 30 mm of it.
        VisionPipeline pa(0, *a.thresholds, calibration, config), pb(0, *b.thresholds, calibration, config);
        std::array<int, 2> seen{{0, 0}}, foundA{{0, 0}}, foundB{{0, 0}};
        int phantomsB = 0;
        for (int f = 0; f < 40; ++f) {
            const sim::CameraFrame frame = cam.next(std::uint64_t(1000 + f));
            const auto ra = sim::SimCameraBridge::process(pa, frame), rb = sim::SimCameraBridge::process(pb, frame);
            for (const sim::ObjectTruth &t : frame.truth) {
                if (t.kind != sim::ObjectTruth::Kind::Robot || t.occluded || t.pixel.x() < 30 || t.pixel.y() < 30
                    || t.pixel.x() > frame.image.cols - 30 || t.pixel.y() > frame.image.rows - 30)
                    continue;
                const std::size_t team = t.robot.team == Team::Yellow ? 1 : 0;
                ++seen[team];
                auto found = [&](const VisionResult &r) {
                    for (const auto &d : r.detections.robots)
                        if (d.robot == t.robot && (d.position_m - t.position_m).norm() < 0.03)
                            return 1;
                    return 0;
                };
                foundA[team] += found(ra);
                foundB[team] += found(rb);
            }
            for (const auto &d : rb.detections.robots) {
                bool near = false;
                for (const sim::ObjectTruth &t : frame.truth)
                    near = near || (t.kind == sim::ObjectTruth::Kind::Robot && (t.position_m - d.position_m).norm() < 0.15);
                phantomsB += !near;
            }
        }
        qInfo("yellow identified: %d/%d without the seed, %d/%d with it; blue %d/%d and %d/%d; phantoms with it %d",
              foundA[1], seen[1], foundB[1], seen[1], foundA[0], seen[0], foundB[0], seen[0], phantomsB);
        QVERIFY(seen[1] >= 50 && seen[0] >= 50);
        QCOMPARE(foundA[1], 0);
        QVERIFY2(foundB[1] >= 0.99 * seen[1], qPrintable(QString::number(foundB[1])));
        QVERIFY2(foundB[0] >= 0.99 * seen[0], qPrintable(QString::number(foundB[0])));
        QCOMPARE(phantomsB, 0);
    }

    void boxesHoldTheMarkerColoursAndNotTheCarpet()
    {
        // Neutral light, no noise: each class's box must hold the colour it is
        // named after (as OpenCV converts the nominal paint) and not the carpet's.
        sim::AutoCalibrationTrial::Options o;
        o.realism = sim::CameraRealism{};
        o.realism.seed = 404;
        o.evaluationFrames = 0;
        const auto out = sim::AutoCalibrationTrial::run(o);
        QVERIFY(out.calibrated);
        const ColorThresholds &t = *out.cameras.front().report.thresholds;
        const std::pair<QString, RobotPatternColor> expected[] = {{classnames::ball(), RobotPatternColor::BallOrange},
                                                                   {classnames::blue(), RobotPatternColor::Blue},
                                                                   {classnames::yellow(), RobotPatternColor::Yellow},
                                                                   {classnames::pink(), RobotPatternColor::Pink},
                                                                   {classnames::green(), RobotPatternColor::Green}};
        const auto carpet = ycrcb(nominalBgr(RobotPatternColor::Carpet));
        const auto top = ycrcb(nominalBgr(RobotPatternColor::RobotTop));
        const auto line = ycrcb(nominalBgr(RobotPatternColor::FieldLine));
        for (const auto &[name, color] : expected) {
            const ColorClass *c = t.find(name);
            QVERIFY2(c, qPrintable(name));
            QVERIFY2(contains(*c, ycrcb(nominalBgr(color))), qPrintable(name));
            QVERIFY2(!contains(*c, carpet), qPrintable(name));
            QVERIFY2(!contains(*c, top), qPrintable(name));
            QVERIFY2(!contains(*c, line), qPrintable(name));
        }
        QVERIFY(!t.find(classnames::purple())); // no thesis robots: no purple class
        // The report names every class with its samples and separations.
        const auto &rep = out.cameras.front().report;
        QCOMPARE(int(rep.classes.size()), 5);
        for (const auto &c : rep.classes) {
            QVERIFY(c.pixels > 0);
            QVERIFY(c.carpetSeparation > 2.0);
            QVERIFY(!c.nearestClass.isEmpty());
            QVERIFY(c.carpetInside < 0.001);
        }
    }

    void noRobotsNoThresholds()
    {
        // The bare field: nothing to confirm, so no thresholds and a message saying why.
        testing::HardThesisCamera hard(5, 2, 0);
        AutoColorCalibrator cal(hard.calibration(), {});
        for (int f = 0; f < 3; ++f)
            QVERIFY(cal.addFrame(hard.empty(std::uint64_t(f)).image));
        const AutoCalibrationReport r = cal.calibrate();
        QVERIFY(!r.thresholds);
        QVERIFY(r.error.contains(QLatin1String("pattern")));
        // A frame of the wrong size is refused with the sizes named.
        QString error;
        QVERIFY(!cal.addFrame(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), &error));
        QVERIFY(error.contains(QLatin1String("780x580")));
    }
};

int main(int argc, char **argv)
{
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--long") == 0)
            g_evalFrames = 2000;
        else
            args.push_back(argv[i]);
    }
    TstAutoColorCalibrator t;
    return QTest::qExec(&t, int(args.size()), args.data());
}

#include "tst_autocolorcalibrator.moc"
