// The station window as an operator meets it: it opens on the simulator with
// the thesis's two robots moving, HALT stops them, the camera source feeds
// the tuning panel, and the formation picker sees the robots.
#include "EngineController.h"
#include "MainWindow.h"
#include "widgets/field/FieldView.h"
#include "widgets/status/RobotStatusPanel.h"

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
