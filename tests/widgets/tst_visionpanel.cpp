// The camera tuning panel offscreen: moving a slider changes the mask,
// clicking a pixel widens the class (shift-click shrinks it), undo, file
// load errors keep the last good thresholds, calibration from clicked field
// points, the lens from chessboard images (the button), every control shown
// whole at the panel's minimum width, and the driver on the synthetic camera.
// With SSL_SCREENSHOT_DIR set it saves vision-panel.png there.
#include "../common/HardThesisCamera.h"
#include "sim/camera/CameraRig.h"
#include "widgets/vision/CameraImageView.h"
#include "widgets/vision/CameraTuningPanel.h"
#include "sim/camera/SimCameraBridge.h"
#include "sim/camera/SyntheticFrameSource.h"
#include "sim/SyntheticScene.h"
#include "vision/ThresholdsFile.h"
#include "widgets/vision/VisionPanelDriver.h"

#include "../common/SyntheticChessboard.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>

using namespace ssl;
using namespace ssl::vision;
using namespace ssl::widgets;

namespace {

// A green carpet with an orange disc (the ball's nominal colour) and a bluish square.
VisionSnapshot handMade()
{
    VisionSnapshot s;
    s.image = cv::Mat(120, 160, CV_8UC3, cv::Scalar(45, 115, 35));
    cv::circle(s.image, {50, 60}, 10, cv::Scalar(15, 110, 250), cv::FILLED);
    cv::rectangle(s.image, cv::Rect(100, 40, 20, 20), cv::Scalar(150, 120, 90), cv::FILLED);
    return s;
}

cv::Vec3b ycrcbAt(const cv::Mat &bgr, int x, int y)
{
    cv::Mat one = bgr(cv::Rect(x, y, 1, 1)), out;
    cv::cvtColor(one, out, cv::COLOR_BGR2YCrCb);
    return out.at<cv::Vec3b>(0, 0);
}

} // namespace

class TstVisionPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void sliderChangesTheMask()
    {
        CameraTuningPanel panel;
        panel.resize(1100, 640);
        panel.show();
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        panel.setThresholds(t);
        panel.showSnapshot(handMade());
        panel.selectClass(t.indexOf(classnames::ball()));
        panel.setMaskView(true);
        // The disc of radius 10 px: cv::circle fills 317 pixels (counted independently below).
        cv::Mat disc = cv::Mat::zeros(120, 160, CV_8U);
        cv::circle(disc, {50, 60}, 10, cv::Scalar(255), cv::FILLED);
        QCOMPARE(cv::countNonZero(panel.mask()), cv::countNonZero(disc));
        QSignalSpy spy(&panel, &CameraTuningPanel::thresholdsChanged);
        // Orange's Y is 141 (0.299·250 + 0.587·110 + 0.114·15): a Y floor above it empties the mask.
        panel.slider(ColorClass::Y, false)->setValue(150);
        QCOMPARE(cv::countNonZero(panel.mask()), 0);
        QCOMPARE(spy.count(), 1);
        const ColorThresholds sent = spy.last().at(0).value<ColorThresholds>();
        QCOMPARE(int(sent.find(classnames::ball())->low[ColorClass::Y]), 150);
        QVERIFY(panel.undo());
        QCOMPARE(cv::countNonZero(panel.mask()), cv::countNonZero(disc));
    }

    // At its own minimum width (what a narrow dock gives it) every control
    // of the panel lies inside the panel and inside the controls column's
    // visible part, none squeezed under its own minimum, and no two of them
    // overlap. (app_tst_mainwindowcockpit cameraPanelFitsItsDock checks the
    // station's dock at 1366 × 768 and 1920 × 1080.)
    void controlsFitAtTheMinimumWidth()
    {
        CameraTuningPanel panel;
        panel.resize(panel.minimumSizeHint().width(), 640);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        auto *column = panel.findChild<QScrollArea *>(QStringLiteral("cameraControls"));
        QVERIFY(column);
        const int columnRight = column->viewport()->mapTo(&panel, QPoint(column->viewport()->width(), 0)).x();
        QVERIFY(columnRight <= panel.width());
        std::vector<std::pair<QWidget *, QRect>> controls;
        for (QWidget *c : panel.findChildren<QWidget *>()) {
            const bool control = qobject_cast<QAbstractButton *>(c) || qobject_cast<QComboBox *>(c)
                                 || qobject_cast<QSlider *>(c) || qobject_cast<QAbstractSpinBox *>(c)
                                 || qobject_cast<QLineEdit *>(c);
            if (!control || !c->isVisibleTo(&panel) || qobject_cast<QAbstractSpinBox *>(c->parentWidget()))
                continue;
            const QRect r(c->mapTo(&panel, QPoint(0, 0)), c->size());
            const QString what = QStringLiteral("%1 \"%2\" at x %3..%4 (column to %5)")
                                     .arg(QString::fromLatin1(c->metaObject()->className()),
                                          qobject_cast<QAbstractButton *>(c) ? qobject_cast<QAbstractButton *>(c)->text()
                                                                              : c->objectName())
                                     .arg(r.left())
                                     .arg(r.right() + 1)
                                     .arg(columnRight);
            QVERIFY2(r.left() >= 0 && r.right() < columnRight, qPrintable(what));
            QVERIFY2(c->width() >= c->minimumSizeHint().width(), qPrintable(what));
            for (const auto &[other, o] : controls)
                QVERIFY2(!o.intersects(r), qPrintable(what + QStringLiteral(" overlaps ") + other->metaObject()->className()));
            controls.emplace_back(c, r);
        }
        QVERIFY(controls.size() >= 20);
    }

    void clickingWidensAndShiftClickExcludes()
    {
        CameraTuningPanel panel;
        panel.resize(1100, 640);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        panel.setThresholds(t);
        const VisionSnapshot s = handMade();
        panel.showSnapshot(s);
        const int blue = t.indexOf(classnames::blue());
        panel.selectClass(blue);
        // The bluish square (BGR 150, 120, 90: Y 114, Cb 128 + 0.564·(150 − 114) = 148) is below blue's Cb 158.
        const cv::Vec3b c = ycrcbAt(s.image, 110, 50);
        QVERIFY(!panel.thresholds().classes[std::size_t(blue)].contains(c[0], c[1], c[2]));
        // Click it on the widget.
        const QPoint at = panel.view()->toWidget({110, 50}).toPoint();
        QTest::mouseClick(panel.view(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(panel.thresholds().classes[std::size_t(blue)].contains(c[0], c[1], c[2]));
        panel.setMaskView(true);
        QCOMPARE(cv::countNonZero(panel.mask()(cv::Rect(100, 40, 20, 20))), 400);
        // Shift-click excludes it again.
        QTest::mouseClick(panel.view(), Qt::LeftButton, Qt::ShiftModifier, at);
        QVERIFY(!panel.thresholds().classes[std::size_t(blue)].contains(c[0], c[1], c[2]));
        // A dragged box over the disc widens orange by all of its colours (one here).
        panel.selectClass(t.indexOf(classnames::ball()));
        panel.sample(QRect(45, 55, 10, 10), false);
        const cv::Vec3b o = ycrcbAt(s.image, 50, 60);
        QVERIFY(panel.thresholds().find(classnames::ball())->contains(o[0], o[1], o[2]));
        panel.revert();
        QVERIFY(panel.thresholds() == t);
    }

    void filesAndBadInput()
    {
        CameraTuningPanel panel;
        const ColorThresholds before = panel.thresholds();
        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"format\": 3}");
        bad.close();
        QVERIFY(!panel.loadThresholds(bad.fileName()));
        QVERIFY(panel.statusText().contains("bad.json"));
        QVERIFY(panel.thresholds() == before);
        panel.selectClass(0);
        panel.slider(ColorClass::Cr, true)->setValue(200);
        const QString path = dir.filePath("t.json");
        QVERIFY(panel.saveThresholds(path));
        CameraTuningPanel other;
        QVERIFY(other.loadThresholds(path));
        QVERIFY(other.thresholds() == panel.thresholds());
    }

    void calibrationFromClickedPoints()
    {
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        const CameraCalibration truth = sim::SimCameraBridge::calibrationOf(0, rig.camera(0));
        CameraTuningPanel panel;
        panel.setCalibration(CameraCalibration(0, truth.intrinsics()));
        QSignalSpy spy(&panel, &CameraTuningPanel::calibrationChanged);
        for (const Eigen::Vector3d &p : {Eigen::Vector3d(-4.5, -3, 0), Eigen::Vector3d(-4.5, 3, 0), Eigen::Vector3d(0, -3, 0),
                                         Eigen::Vector3d(0, 3, 0), Eigen::Vector3d(-3.5, -1, 0)}) {
            const auto px = rig.camera(0).project(p);
            panel.addCalibrationPoint(p, QPointF(px->x(), px->y()));
        }
        QVERIFY(panel.fitCalibration());
        QCOMPARE(spy.count(), 1);
        QVERIFY(panel.reprojectionError_px() < 0.01); // exact clicks
        QVERIFY((panel.calibration().cameraPosition() - truth.cameraPosition()).norm() < 1e-3);
    }

    void lensFromChessboardImages()
    {
        // Five photos of a 7 × 5 (inner corners) board of 25 mm squares by a
        // known 480 × 360 camera (tests/common/SyntheticChessboard.h).
        const cv::Size image(480, 360), board(7, 5);
        const cv::Matx33d K(450.0, 0.0, 243.0, 0.0, 450.0, 178.0, 0.0, 0.0, 1.0);
        const cv::Vec<double, 5> D(-0.1, 0.0, 0.0, 0.0, 0.0);
        const ssl::testing::SyntheticChessboard camera(image, K, D, board, 0.025);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const double tilts[][3] = {{0, 0, 0}, {25, 0, 5}, {0, 25, -5}, {-20, -20, 10}, {20, -20, -10}};
        int i = 0;
        for (const auto &t : tilts) {
            cv::Vec3d r, tv;
            const cv::Vec3d centre(0.04 * (i % 2 ? 1 : -1), 0.03 * (i % 3 ? 1 : -1), 0.4);
            ssl::testing::SyntheticChessboard::pose(t[0], t[1], t[2], centre, board, 0.025, r, tv);
            QVERIFY(cv::imwrite(QDir(dir.path()).filePath(QStringLiteral("b%1.png").arg(i++)).toStdString(),
                                camera.render(r, tv)));
        }
        CameraTuningPanel panel;
        panel.resize(1100, 640);
        panel.show();
        panel.setCalibration(CameraCalibration(2, CameraCalibration::Intrinsics{}));
        QSignalSpy spy(&panel, &CameraTuningPanel::calibrationChanged);
        auto *button = panel.findChild<QPushButton *>(QStringLiteral("lensFromChessboard"));
        QVERIFY(button);
        // Wrong board size first: found nowhere, nothing changes.
        panel.setChessboard(QStringLiteral("9x6"), 25.0);
        panel.setFolderPicker([&] { return dir.path(); });
        button->click();
        QCOMPARE(spy.count(), 0);
        QVERIFY(!panel.calibration().hasIntrinsics());
        QVERIFY2(panel.lensText().contains("found in 0 of 5"), qPrintable(panel.lensText()));
        // The right one.
        panel.setChessboard(QStringLiteral("7x5"), 25.0);
        button->click();
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.last().at(0).toInt(), 2);
        const CameraCalibration c = panel.calibration();
        QVERIFY(c.hasIntrinsics() && !c.hasExtrinsics());
        QCOMPARE(c.intrinsics().width_px, 480);
        // Loose bounds (five views of a small board): 1 % on f, 6 px on the principal point.
        QVERIFY2(std::abs(c.intrinsics().fx - 450.0) < 4.5, qPrintable(panel.lensText()));
        QVERIFY(std::abs(c.intrinsics().cx - 243.0) < 6.0 && std::abs(c.intrinsics().cy - 178.0) < 6.0);
        QVERIFY(panel.lensRms_px() > 0.0 && panel.lensRms_px() < 0.2);
        QVERIFY(panel.lensText().contains("RMS reprojection error"));
        QVERIFY(panel.lensText().contains("no pose yet"));
        // A cancelled dialog does nothing.
        panel.setFolderPicker([] { return QString(); });
        button->click();
        QCOMPARE(spy.count(), 1);
    }

    void onlineUpdateBoxReachesThePipeline()
    {
        // The "follow daylight" box switches VisionConfig::onlineColorUpdate of the
        // running pipeline, and the camera's status then says so.
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        auto scene = std::make_shared<sim::SyntheticScene>(field, sim::SyntheticScene::twelveRobots(), true, 6);
        const sim::WorldTruth world = scene->next();
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        CameraTuningPanel panel;
        VisionPipeline pipeline(0, t, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)));
        VisionPanelDriver driver(&panel,
                                 std::make_unique<sim::SyntheticFrameSource>(sim::SyntheticCamera(0, rig.camera(0), so),
                                                                        [world](std::uint64_t) { return world; }, 0, 30.0),
                                 std::move(pipeline));
        bool shown = false;
        QTRY_VERIFY_WITH_TIMEOUT(shown = shown || driver.tick(), 5000);
        QVERIFY(!driver.pipeline().config().onlineColorUpdate);
        QVERIFY(!panel.cameraText().contains(QLatin1String("following daylight")));
        QSignalSpy spy(&panel, &CameraTuningPanel::onlineColorUpdateChanged);
        panel.onlineUpdateBox()->click();
        QCOMPARE(spy.count(), 1);
        QVERIFY(driver.pipeline().config().onlineColorUpdate);
        // Frames already on their way were processed before the switch: the next ones say so.
        QTRY_VERIFY_WITH_TIMEOUT((driver.tick(), panel.cameraText().contains(QStringLiteral("following daylight: gain ×1.000"))),
                                 5000);
        panel.onlineUpdateBox()->click();
        QVERIFY(!driver.pipeline().config().onlineColorUpdate);
    }

    void autoExposureBoxSteersTheCamera()
    {
        // The "auto exposure" box switches VisionConfig::autoExposure of the
        // running pipeline; the exposure it asks for reaches the synthetic
        // camera on its capture thread (the frames come back with it), and
        // when the hall gets 30 % brighter the exposure comes down toward
        // 1 / 1.3 (the carpet's light also carries the daylight's cast: the
        // exposure must at least fall below 1 / 1.15).
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.realism.sensorNoise = sim::RealismKnob::on();
        so.realism.daylight = sim::RealismKnob::on();
        so.realism.seed = 4;
        double bright_s = 0.0;
        for (double t = 0.0; t < 600.0 && bright_s == 0.0; t += 0.5)
            if (sim::SyntheticCamera::daylightLevel(so.realism, t) > 1.3)
                bright_s = t;
        QVERIFY(bright_s > 0.0);
        auto scene = std::make_shared<sim::SyntheticScene>(field, sim::SyntheticScene::twelveRobots(), true, 6);
        const sim::WorldTruth world = scene->next();
        auto bright = std::make_shared<std::atomic<bool>>(false);
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        CameraTuningPanel panel;
        VisionConfig config;
        config.onlineUpdateEvery_frames = 2; // a measure every other frame
        VisionPipeline pipeline(0, t, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)), config);
        VisionPanelDriver driver(&panel,
                                 std::make_unique<sim::SyntheticFrameSource>(
                                     sim::SyntheticCamera(0, rig.camera(0), so),
                                     [world, bright, bright_s](std::uint64_t) {
                                         sim::WorldTruth w = world;
                                         w.time_s = *bright ? bright_s : 0.0;
                                         return w;
                                     },
                                     0, 30.0),
                                 std::move(pipeline));
        bool shown = false;
        QTRY_VERIFY_WITH_TIMEOUT(shown = shown || driver.tick(), 5000);
        QVERIFY(!driver.pipeline().config().autoExposure);
        QVERIFY(!panel.cameraText().contains(QLatin1String("auto exposure")));
        QSignalSpy spy(&panel, &CameraTuningPanel::autoExposureChanged);
        panel.autoExposureBox()->click();
        QCOMPARE(spy.count(), 1);
        QVERIFY(driver.pipeline().config().autoExposure);
        // The first measure is the reference (light 1): nothing moves.
        QTRY_VERIFY_WITH_TIMEOUT((driver.tick(), driver.pipeline().exposureStatus().referenceCarpetY > 0.0), 5000);
        QCOMPARE(driver.pipeline().exposureStatus().exposure, 1.0);
        QTRY_VERIFY_WITH_TIMEOUT((driver.tick(), panel.cameraText().contains(QStringLiteral("auto exposure: ×1.000"))), 5000);
        *bright = true;
        QTRY_VERIFY_WITH_TIMEOUT((driver.tick(), driver.pipeline().exposureStatus().frameExposure < 1.0 / 1.15), 10000);
        QVERIFY(driver.pipeline().exposureStatus().exposure >= 1.0 / 1.3 / 1.1); // never far past the light
        panel.autoExposureBox()->click();
        QVERIFY(!driver.pipeline().config().autoExposure);
        QCOMPARE(driver.pipeline().exposureStatus().exposure, 1.0); // off: the camera back to its own
    }

    void driverOnTheSyntheticCamera()
    {
        const FieldGeometry field = FieldGeometry::divisionB();
        const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field);
        sim::SyntheticCamera::Options so;
        so.field = field;
        so.realism.lightingGradient = so.realism.sensorNoise = sim::RealismKnob::on();
        auto scene = std::make_shared<sim::SyntheticScene>(field, sim::SyntheticScene::twelveRobots(), true, 5);
        const sim::WorldTruth world = scene->next();
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        CameraTuningPanel panel;
        panel.resize(1180, 760);
        panel.setField(field);
        VisionPipeline pipeline(0, t, sim::SimCameraBridge::calibrationOf(0, rig.camera(0)));
        pipeline.warmUp(ImageFormat::Bgr);
        VisionPanelDriver driver(&panel,
                                 std::make_unique<sim::SyntheticFrameSource>(sim::SyntheticCamera(0, rig.camera(0), so),
                                                                        [world](std::uint64_t) { return world; }, 0, 30.0),
                                 std::move(pipeline));
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        // (tick() has a side effect: QTRY_* evaluates its condition once more at the end.)
        bool shown = false;
        QTRY_VERIFY_WITH_TIMEOUT(shown = shown || driver.tick(), 5000);
        panel.selectClass(t.indexOf(classnames::blue()));
        // A change in the panel reaches the driver's pipeline.
        panel.slider(ColorClass::Cb, false)->setValue(170);
        QCOMPARE(int(driver.pipeline().thresholds().find(classnames::blue())->low[ColorClass::Cb]), 170);
        panel.undo();
        shown = false;
        QTRY_VERIFY_WITH_TIMEOUT(shown = shown || driver.tick(), 5000);
        QCOMPARE(driver.framesShown(), 2);
        const QByteArray dirEnv = qgetenv("SSL_SCREENSHOT_DIR");
        if (!dirEnv.isEmpty()) {
            // One more frame, so the status shows steady timings (not the table rebuild after the edit).
            shown = false;
            QTRY_VERIFY_WITH_TIMEOUT(shown = shown || driver.tick(), 5000);
            panel.selectClass(t.indexOf(classnames::pink()));
            QVERIFY(panel.grab().save(QDir(QString::fromLocal8Bit(dirEnv)).filePath("vision-panel.png")));
        }
    }
};

QTEST_MAIN(TstVisionPanel)
#include "tst_visionpanel.moc"
