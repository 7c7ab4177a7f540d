// The simulator dock in the window: registered like the other docks (View
// menu, closed by every default layout), its changes reach the built-in
// simulator on the engine thread (measured: a miss rate of 1 empties the
// detections the loop uses, 0 brings them back), refusals keep the knobs in
// use, and an external simulator disables the knobs. Waits are event-driven
// with generous bounds (2 shared cores).
#include "EngineController.h"
#include "GuiOptions.h"
#include "MainWindow.h"
#include "WindowLayouts.h"
#include "../common/LoopbackPort.h"

#include "widgets/sim/SimulatorPanel.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QStandardPaths>
#include <QtTest>

using ssl::app::MainWindow;
using namespace ssl;
using Knob = widgets::SimulatorPanel::Knob;

namespace {
constexpr int kWait_ms = 30000;

// Counts the loop's cycles whose detections hold frames and whether any saw an object.
struct Cycles
{
    int withFrames = 0, withObjects = 0;
    void reset() { withFrames = withObjects = 0; }
};
} // namespace

class TestMainWindowSimulatorDock : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void dockChangesReachTheBuiltInSimulator()
    {
        MainWindow w;
        w.resize(1366, 768);
        QVERIFY(w.simulatorDock());
        // In the View menu, closed by the default layouts.
        bool listed = false;
        for (QAction *menu : w.menuBar()->actions())
            if (menu->menu())
                for (QAction *a : menu->menu()->actions())
                    listed = listed || a == w.simulatorDock()->toggleViewAction();
        QVERIFY(listed);
        w.layouts()->reset();
        QVERIFY(w.simulatorDock()->isHidden());
        w.show();
        app::GuiOptions open; // `ssl-station gui --dock simulator`
        open.docks = QStringList{QStringLiteral("simulator")};
        QCOMPARE(w.apply(open), QStringList{});
        QVERIFY(w.simulatorDock()->isVisible());
        widgets::SimulatorPanel *panel = w.simulatorPanel();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && panel->target() == widgets::SimulatorPanel::Target::BuiltIn, kWait_ms);
        QVERIFY(panel->spinBox(Knob::MissRate)->isEnabled());

        Cycles cycles;
        connect(w.engine(), &app::EngineController::snapshotUpdated, this, [&cycles](const loop::WorldSnapshotPtr &s) {
            if (s->detections.empty())
                return;
            ++cycles.withFrames;
            bool any = false;
            for (const DetectionFrame &f : s->detections)
                any = any || !f.robots.empty() || !f.balls.empty();
            cycles.withObjects += any ? 1 : 0;
        });
        // Everything missed: after the change, cycles keep getting frames, with nothing in them.
        panel->spinBox(Knob::MissRate)->setValue(1.0);
        QCOMPARE(w.engine()->simRealism().vision.missProbability, 1.0);
        QTRY_VERIFY_WITH_TIMEOUT(cycles.withFrames > 0, kWait_ms); // the change is queued ahead of these
        QTest::qWait(200);
        cycles.reset();
        QTRY_VERIFY_WITH_TIMEOUT(cycles.withFrames >= 30, kWait_ms);
        QCOMPARE(cycles.withObjects, 0);
        // Back to 0: every frame has the robots again.
        panel->spinBox(Knob::MissRate)->setValue(0.0);
        QTest::qWait(200);
        cycles.reset();
        QTRY_VERIFY_WITH_TIMEOUT(cycles.withFrames >= 30, kWait_ms);
        QCOMPARE(cycles.withObjects, cycles.withFrames);

        // Refused by the engine's check: the message, the knobs in use stay.
        panel->cameraNoiseEdit()->setText(QStringLiteral("2, -1"));
        Q_EMIT panel->cameraNoiseEdit()->editingFinished();
        QVERIFY(panel->messageLabel()->text().contains(QStringLiteral("camera noise")));
        QVERIFY(w.engine()->simRealism().visionRealism.cameraNoise_m.empty());
        QCOMPARE(panel->cameraNoiseEdit()->text(), QString());
    }

    void externalSimulatorDisablesTheKnobs()
    {
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        w.simulatorDock()->show();
        QString error;
        const quint16 vision = freeLoopbackPort();
        QVERIFY2(w.startLiveSource(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(vision), {}, &error), qPrintable(error));
        const QString sink = QStringLiteral("grsim:127.0.0.1:%1").arg(freeLoopbackPort());
        QVERIFY2(w.selectSink(sink, &error), qPrintable(error));
        widgets::SimulatorPanel *panel = w.simulatorPanel();
        QTRY_VERIFY_WITH_TIMEOUT(panel->target() == widgets::SimulatorPanel::Target::External, kWait_ms);
        QVERIFY(!panel->spinBox(Knob::BallSliding)->isEnabled());
        QVERIFY(panel->spinBox(Knob::BallSliding)->toolTip().contains(QStringLiteral("Only the built-in simulator")));
        QVERIFY(panel->spinBox(Knob::BallSliding)->toolTip().contains(sink));
        // Asked anyway (not through the disabled editors): refused, nothing changes.
        QVERIFY(!w.engine()->setSimRealism(w.engine()->simRealism(), &error));
        QVERIFY(error.contains(QStringLiteral("not running")));
    }
};

QTEST_MAIN(TestMainWindowSimulatorDock)
#include "tst_mainwindowsimulatordock.moc"
