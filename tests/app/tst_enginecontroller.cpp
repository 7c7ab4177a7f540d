// The engine on its own thread behind EngineController: snapshots arrive on
// the GUI thread, intents reach the engine, shutdown is clean.
#include "EngineController.h"
#include "sim/ScenarioFile.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"

#include <QSignalSpy>
#include <QtTest>

using namespace ssl;

class TestEngineController : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void runsOnItsThreadAndTakesIntents()
    {
        const auto load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-testbed"));
        QVERIFY(load.scenario);
        app::EngineController controller;
        QSignalSpy spy(&controller, &app::EngineController::snapshotUpdated);
        controller.startSimulation(*load.scenario);
        QVERIFY(controller.running());
        QTRY_VERIFY_WITH_TIMEOUT(spy.count() > 5, 5000);
        QVERIFY(controller.latest());
        QVERIFY(controller.latest()->simulated);
        QCOMPARE(controller.latest()->robots.size(), size_t(2));

        // Speed the simulator up and send a robot somewhere.
        controller.setSimSpeed(4.0);
        controller.setIntent(loop::GoToIntent{{Team::Blue, 0}, {{0.0, -0.5}, std::nullopt}});
        QTRY_VERIFY_WITH_TIMEOUT(controller.latest()->robot({Team::Blue, 0})->arrived, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(controller.latest()->simSpeed == 4.0, 2000);

        controller.halt();
        QTRY_VERIFY_WITH_TIMEOUT(controller.latest()->mode == loop::GameMode::Halted, 2000);
        controller.setSimPaused(true);
        QTRY_VERIFY_WITH_TIMEOUT(controller.latest()->simPaused, 2000);
        const double t = controller.latest()->time_s;
        QTest::qWait(200);
        QCOMPARE(controller.latest()->time_s, t); // paused: time stands still

        controller.shutdown();
        QVERIFY(!controller.running());
        // Restarting works too.
        controller.startSimulation(*load.scenario);
        QTRY_VERIFY_WITH_TIMEOUT(controller.latest() && controller.latest()->time_s < 1.0, 5000);
    }

    // A calibration made for a camera (as the camera panel makes it: the
    // pose fitted to clicked field points) reaches that camera's pipeline in
    // the running engine: its detections move with it.
    void calibrationReachesTheRunningPipeline()
    {
        const auto load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-testbed"));
        QVERIFY(load.scenario);
        const Eigen::Vector2d robot0(-1.0, -0.5); // blue 0 in the scenario file, standing still (no intent)
        app::EngineController controller;
        controller.startSimulation(*load.scenario, app::EngineController::Source::SimCameras);
        QCOMPARE(controller.cameraIds().size(), std::size_t(2));
        auto blue0 = [&](int cameraId) -> std::optional<Eigen::Vector2d> {
            const auto s = controller.visionSnapshot(cameraId, 0.5);
            if (!s)
                return std::nullopt;
            for (const RobotDetection &d : s->result.detections.robots)
                if (d.robot == RobotId{Team::Blue, 0})
                    return d.position_m;
            return std::nullopt;
        };
        // The camera that sees blue 0, with the exact calibration of the simulated camera.
        int camera = -1;
        QTRY_VERIFY_WITH_TIMEOUT((camera = blue0(0) ? 0 : (blue0(1) ? 1 : -1)) >= 0, 10000);
        QVERIFY((*blue0(camera) - robot0).norm() < 0.02);

        sim::CameraRig::Options ro;
        ro.width_px = 780; // what EngineController's simulation renders
        ro.height_px = 580;
        const sim::CameraRig rig = sim::CameraRig::thesisPair(load.scenario->field, ro);
        const vision::CameraCalibration truth = sim::SimCameraBridge::calibrationOf(camera, rig.camera(camera));
        // Calibrate: field points clicked where they appear, but entered
        // 0.3 m further along x (a field origin measured wrong): the fitted
        // pose maps every pixel 0.3 m further along x.
        const Eigen::Vector3d shift(0.3, 0.0, 0.0);
        std::vector<Eigen::Vector3d> field;
        std::vector<Eigen::Vector2d> pixels;
        for (double x : {-2.5, -1.5, -0.5})
            for (double y : {-1.5, 0.0, 1.5}) {
                const Eigen::Vector3d p(x, y, 0.0);
                const auto px = truth.fieldToPixel(p);
                QVERIFY(px);
                field.push_back(p + shift);
                pixels.push_back(*px);
            }
        vision::CameraCalibration fitted(camera, truth.intrinsics());
        QString error;
        const auto rms = fitted.fitExtrinsics(field, pixels, &error);
        QVERIFY2(rms && *rms < 1e-3, qPrintable(error));

        controller.setCalibration(camera, fitted);
        QTRY_VERIFY_WITH_TIMEOUT(blue0(camera) && (*blue0(camera) - (robot0 + shift.head<2>())).norm() < 0.02, 5000);

        // An unknown camera is reported, nothing changes.
        QSignalSpy messages(&controller, &app::EngineController::message);
        controller.setCalibration(7, fitted);
        QTRY_VERIFY_WITH_TIMEOUT(messages.count() == 1, 5000);
        QVERIFY(messages.front().front().toString().contains(QLatin1String("camera 7")));
        controller.shutdown();
    }
};

QTEST_GUILESS_MAIN(TestEngineController)
#include "tst_enginecontroller.moc"
