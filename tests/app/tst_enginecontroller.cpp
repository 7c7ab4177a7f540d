// The engine on its own thread behind EngineController: snapshots arrive on
// the GUI thread, intents reach the engine, shutdown is clean.
#include "EngineController.h"
#include "sim/ScenarioFile.h"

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
};

QTEST_GUILESS_MAIN(TestEngineController)
#include "tst_enginecontroller.moc"
