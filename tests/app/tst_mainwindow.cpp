// The station window as an operator meets it: it opens on the simulator with
// the thesis's two robots moving, HALT stops them, the camera source feeds
// the tuning panel, and the formation picker sees the robots.
#include "EngineController.h"
#include "MainWindow.h"
#include "widgets/field/FieldView.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"
#include "widgets/status/RobotStatusPanel.h"
#include "widgets/vision/CameraTuningPanel.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>

using namespace ssl;

class TestMainWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true); // settings of its own, none of the user's
        QCoreApplication::setOrganizationName(QStringLiteral("ssl-station-test"));
    }

    void opensOnTheSimulatorWithTheTestbedRunning()
    {
        app::MainWindow w;
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->robots.size() == 2, 5000);
        // The demo robots patrol: someone moves within two seconds.
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->robots[0].tracked->velocity_mps.norm() > 0.2 ||
                                     w.engine()->latest()->robots[1].tracked->velocity_mps.norm() > 0.2,
                                 5000);
        w.robotStatus()->refresh();
        QTRY_COMPARE_WITH_TIMEOUT(w.robotStatus()->table()->rowCount(), 2, 2000);
        QVERIFY(w.fieldView()->snapshot());

        // HALT from the toolbar action (Space).
        QAction *halt = nullptr;
        for (QAction *a : w.findChildren<QAction *>())
            if (a->text() == QLatin1String("HALT"))
                halt = a;
        QVERIFY(halt);
        QCOMPARE(halt->shortcut(), QKeySequence(Qt::Key_Space));
        halt->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->mode == loop::GameMode::Halted, 2000);
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->robots[0].tracked->velocity_mps.norm() < 0.05 &&
                                     w.engine()->latest()->robots[1].tracked->velocity_mps.norm() < 0.05,
                                 3000);
    }

    // The camera panel's calibration (its calibrationChanged, as after a
    // fit) reaches the pipeline of the camera the dock shows: that camera's
    // detections of the halted robots move by what the calibration moved.
    void panelCalibrationReachesTheEngine()
    {
        app::MainWindow w;
        w.show();
        w.selectSource(ssl::app::MainWindow::SourceKind::SimCameras);
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->source(), app::EngineController::Source::SimCameras, 3000);
        w.engine()->halt();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->mode == loop::GameMode::Halted, 3000);
        auto *dock = w.findChild<QDockWidget *>(QStringLiteral("cameraDock"));
        auto *panel = w.findChild<widgets::CameraTuningPanel *>();
        QComboBox *box = nullptr;
        for (QComboBox *b : w.findChildren<QComboBox *>())
            if (b->toolTip().startsWith(QLatin1String("The camera shown")))
                box = b;
        QVERIFY(dock && panel && box);
        dock->show();
        QTRY_VERIFY_WITH_TIMEOUT(box->count() == 2, 3000);
        const int camera = box->currentData().toInt();
        auto seen = [&]() -> std::optional<std::pair<RobotId, Eigen::Vector2d>> {
            const auto s = w.engine()->visionSnapshot(camera, 0.5);
            if (!s || s->result.detections.robots.empty())
                return std::nullopt;
            const RobotDetection &d = s->result.detections.robots.front();
            return std::make_pair(d.robot, d.position_m);
        };
        auto at = [&](RobotId id) -> std::optional<Eigen::Vector2d> {
            const auto s = w.engine()->visionSnapshot(camera, 0.5);
            if (s)
                for (const RobotDetection &d : s->result.detections.robots)
                    if (d.robot == id)
                        return d.position_m;
            return std::nullopt;
        };
        // Halted robots coast to a stop within a second or two.
        QTRY_VERIFY_WITH_TIMEOUT(seen() && w.engine()->latest()->robots[0].tracked->velocity_mps.norm() < 0.01 &&
                                     w.engine()->latest()->robots[1].tracked->velocity_mps.norm() < 0.01,
                                 8000);
        QTest::qWait(300);
        const auto before = seen();
        QVERIFY(before);

        sim::CameraRig::Options ro;
        ro.width_px = 780;
        ro.height_px = 580;
        const sim::CameraRig rig = sim::CameraRig::thesisPair(w.engine()->scenario().field, ro);
        const vision::CameraCalibration truth = sim::SimCameraBridge::calibrationOf(camera, rig.camera(camera));
        // The camera 0.2 m further along −y: every pixel maps 0.2 m further along −y (t' = t − R·Δ).
        const Eigen::Vector3d shift(0.0, -0.2, 0.0);
        Eigen::Matrix3d R = vision::LensModel::rotationOf(truth.rvec());
        const Eigen::Vector3d t = Eigen::Vector3d(truth.tvec()[0], truth.tvec()[1], truth.tvec()[2]) - R * shift;
        // The panel's own camera id is not the camera shown: the dock's camera wins.
        const vision::CameraCalibration moved(camera == 0 ? 1 : 0, truth.intrinsics(), truth.rvec(), {t.x(), t.y(), t.z()});
        Q_EMIT panel->calibrationChanged(moved.cameraId(), moved);
        QTRY_VERIFY_WITH_TIMEOUT(at(before->first) && (*at(before->first) - (before->second + shift.head<2>())).norm() < 0.015,
                                 5000);
    }

    void cameraSourceFeedsTheTuningPanel()
    {
        app::MainWindow w;
        w.resize(1600, 1000);
        w.show();
        w.selectSource(ssl::app::MainWindow::SourceKind::SimCameras);
        QTRY_COMPARE_WITH_TIMEOUT(w.engine()->source(), app::EngineController::Source::SimCameras, 3000);
        QCOMPARE(w.engine()->cameraIds().size(), size_t(2));
        auto *camera = w.findChild<QDockWidget *>(QStringLiteral("cameraDock"));
        auto *formation = w.findChild<QDockWidget *>(QStringLiteral("formationDock"));
        QVERIFY(camera && formation);
        camera->show();
        formation->show();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->visionSnapshot(0, 0.5) && !w.engine()->visionSnapshot(0, 0.5)->image.empty(), 5000);
        // Vision, not the simulator's detections, is what the tracker sees.
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->sourceName.contains("vision"), 3000);
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->robots.size() == 2 && w.engine()->latest()->robots[0].tracked, 5000);
        // Draw mode: points clicked on the field become the picker's custom shape.
        QAction *draw = nullptr;
        for (QAction *a : w.findChildren<QAction *>())
            if (a->text().startsWith(QLatin1String("Draw formation shape")))
                draw = a;
        QVERIFY(draw);
        draw->trigger();
        QVERIFY(w.fieldView()->drawMode());
        for (const auto &p : {Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(0.0, -1.0)})
            QTest::mouseClick(w.fieldView(), Qt::LeftButton, {}, w.fieldView()->toWidget(p).toPoint());
        QCOMPARE(w.fieldView()->drawnPoints().size(), size_t(2));
        draw->trigger();
        QVERIFY(!w.fieldView()->drawMode());
        QTest::qWait(500);
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            w.grab().save(qEnvironmentVariable("SSL_SCREENSHOT_DIR") + "/station.png");
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
