// The camera panel's automatic colour calibration (issue 17), offscreen:
// without a calibration it refuses with a reason; with one it collects
// frames from the synthetic camera (hard realism, a carpet and camera seed
// it was not developed on), shows a preview in which the robots' centre dots
// are their team's class — checked against the renderer's ground truth
// pixels — and changes nothing until Apply, which is one undo step.
#include "../common/HardThesisCamera.h"

#include "vision/ThresholdsFile.h"
#include "widgets/vision/CameraImageView.h"
#include "widgets/vision/CameraTuningPanel.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::vision;
using namespace ssl::widgets;

namespace {
// What each preview test starts from: the panel shown with the shipped
// thresholds and the hard camera's exact calibration; feed() shows it the
// camera's next kAutoCalibrationFrames frames.
struct PanelOnHardCamera
{
    PanelOnHardCamera(std::uint64_t cameraSeed, int carpet, std::uint64_t sceneSeed)
        : hard(cameraSeed, carpet, sceneSeed), shipped(*ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds)
    {
        panel.resize(1100, 640);
        panel.show();
        panel.setThresholds(shipped);
        panel.setCalibration(hard.calibration());
    }
    // The frames (with a robot dribbling the ball in each: HardThesisCamera::nextDribbling); the last one back.
    sim::CameraFrame feed(bool dribbling = false)
    {
        sim::CameraFrame last;
        for (int f = 0; f < CameraTuningPanel::kAutoCalibrationFrames; ++f) {
            last = dribbling ? hard.nextDribbling(std::uint64_t(f)) : hard.next(std::uint64_t(f));
            VisionSnapshot s;
            s.cameraId = 0;
            s.image = last.image;
            panel.showSnapshot(s);
        }
        return last;
    }

    testing::HardThesisCamera hard;
    const ColorThresholds shipped;
    CameraTuningPanel panel;
};
} // namespace

class TstVisionPanelAutoCalibration : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void needsACalibration()
    {
        CameraTuningPanel panel;
        QVERIFY(!panel.startAutoCalibration());
        QVERIFY(panel.statusText().contains(QLatin1String("calibration")));
        QVERIFY(!panel.autoCalibrating());
    }

    void previewThenApply()
    {
        PanelOnHardCamera rig(515, 4, 516);
        CameraTuningPanel &panel = rig.panel;
        const ColorThresholds &shipped = rig.shipped;
        QSignalSpy spy(&panel, &CameraTuningPanel::thresholdsChanged);
        auto *button = panel.findChild<QPushButton *>(QStringLiteral("autoCalibrate"));
        QVERIFY(button);
        button->click(); // SSL patterns, kAutoCalibrationFrames frames
        QVERIFY(panel.autoCalibrating());
        const sim::CameraFrame last = rig.feed();
        QVERIFY(!panel.autoCalibrating());
        QVERIFY(panel.autoCalibrationReport().has_value());
        QVERIFY2(panel.autoCalibrationReport()->thresholds, qPrintable(panel.autoCalibrationReport()->error));
        QCOMPARE(spy.count(), 0); // a preview only
        QCOMPARE(panel.thresholds(), shipped);

        // In the preview, each visible robot's centre (the truth's pixel) is its team's class.
        const ColorThresholds proposed = *panel.autoCalibrationReport()->thresholds; // a copy: Apply drops the report
        const cv::Mat &labels = panel.previewLabels();
        QCOMPARE(labels.size(), last.image.size());
        int checked = 0, right = 0;
        for (const sim::ObjectTruth &t : last.truth) {
            if (t.kind != sim::ObjectTruth::Kind::Robot || t.occluded)
                continue;
            const int x = int(std::lround(t.pixel.x())), y = int(std::lround(t.pixel.y()));
            if (x < 10 || y < 10 || x >= labels.cols - 10 || y >= labels.rows - 10)
                continue;
            const int expected = proposed.indexOf(t.robot.team == Team::Blue ? classnames::blue() : classnames::yellow());
            ++checked;
            right += labels.at<std::uint8_t>(y, x) == expected + 1;
        }
        QVERIFY(checked >= 3);
        QCOMPARE(right, checked);

        QVERIFY(panel.applyAutoCalibration());
        QCOMPARE(spy.count(), 1);
        QCOMPARE(panel.thresholds(), proposed);
        QVERIFY(panel.previewLabels().empty());
        QVERIFY(panel.undo());
        QCOMPARE(panel.thresholds(), shipped);
    }

    void seedClickedInThePreview()
    {
        // A robot dribbles the ball in every frame: the automatic pass takes no
        // blob at a robot for the ball. In the preview, "click seeds: ball" and
        // a click on the ball redo the calibration with it; nothing is applied
        // until Apply.
        PanelOnHardCamera rig(41, 2, 42);
        CameraTuningPanel &panel = rig.panel;
        QSignalSpy spy(&panel, &CameraTuningPanel::thresholdsChanged);
        QVERIFY(!panel.seedAutoCalibration(CameraTuningPanel::Seed::Ball, QPointF(100, 100))); // no preview yet
        QVERIFY(panel.startAutoCalibration());
        const sim::CameraFrame last = rig.feed(true);
        QVERIFY(panel.autoCalibrationReport().has_value());
        QCOMPARE(panel.autoCalibrationReport()->seeds, 0);
        Eigen::Vector2d ball(-1, -1);
        for (const sim::ObjectTruth &t : last.truth)
            if (t.kind == sim::ObjectTruth::Kind::Ball && !t.occluded)
                ball = t.pixel;
        QVERIFY(ball.x() >= 0.0);
        // A click outside the image is refused with the reason.
        QVERIFY(!panel.seedAutoCalibration(CameraTuningPanel::Seed::Ball, QPointF(-20, 5)));
        QVERIFY2(panel.autoCalibrationText().contains(QLatin1String("outside")), qPrintable(panel.autoCalibrationText()));
        // The view's click, in the seed mode.
        panel.setSeedMode(CameraTuningPanel::Seed::Ball);
        const QPoint at(int(std::lround(ball.x())), int(std::lround(ball.y())));
        Q_EMIT panel.view()->sampled(QRect(at, QSize(1, 1)), Qt::NoModifier);
        QCOMPARE(panel.autoCalibrationReport()->seeds, 1);
        const auto &proposed = panel.autoCalibrationReport()->thresholds;
        QVERIFY(proposed && proposed->find(classnames::ball()));
        // In the preview the ball's pixel is the ball's class now.
        const cv::Mat &labels = panel.previewLabels();
        QCOMPARE(int(labels.at<std::uint8_t>(at.y(), at.x())), proposed->indexOf(classnames::ball()) + 1);
        QCOMPARE(spy.count(), 0);
        QVERIFY(panel.applyAutoCalibration());
        QCOMPARE(spy.count(), 1);
        QVERIFY(panel.thresholds().find(classnames::ball()));
    }
};

QTEST_MAIN(TstVisionPanelAutoCalibration)
#include "tst_visionpanelautocalibration.moc"
