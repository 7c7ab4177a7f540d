// The window as an operator's cockpit: layouts per task keep the field's
// share, the window's controls are not squeezed at 1366 × 768 or
// 1920 × 1080, the session is remembered across two windows (in a settings
// file of the test's own), a bad remembered file is reported and skipped,
// alerts from a crafted snapshot show and end, every toolbar action has a
// shortcut and none is taken twice, SIGTERM closes the window as Quit does.
#include "AlertMonitor.h"
#include "AlertThresholdsDialog.h"
#include "ShortcutsDialog.h"
#include "EngineController.h"
#include "GuiOptions.h"
#include "MainWindow.h"
#include "QuitOnSignal.h"
#include "WindowLayouts.h"
#include "lti/WheelMotorConfigFile.h"
#include "sim/camera/CameraRig.h"
#include "sim/camera/SimCameraBridge.h"
#include "vision/CalibrationFile.h"
#include "vision/VisionConfigFile.h"
#include "vision/ThresholdsFile.h"
#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/field/FieldView.h"
#include "widgets/formation/FormationPickerPanel.h"
#include "widgets/status/AlertStrip.h"
#include "widgets/status/RobotStatusPanel.h"
#include "widgets/vision/CameraTuningPanel.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QToolBar>
#include <QWidgetAction>
#include <QtTest>

#include <csignal>

using namespace ssl;
using app::MainWindow;
using app::WindowLayouts;
using Task = WindowLayouts::Task;

namespace {
// The window's client area on a screen of that size (menu and frame of a
// desktop take the rest).
QSize clientSize(QSize screen)
{
    return screen - QSize(0, 40);
}

constexpr int kDesktopFont_pt = 9, kSmallFont_pt = 7;

// A widget is not clipped: shown, inside its window, and at least as large
// as its minimum size hint.
QString clipped(const QWidget *w)
{
    if (!w->isVisibleTo(w->window()))
        return QStringLiteral("%1 hidden").arg(w->metaObject()->className());
    const QRect inWindow(w->mapTo(w->window(), QPoint(0, 0)), w->size());
    if (!w->window()->rect().contains(inWindow))
        return QStringLiteral("%1 outside the window").arg(w->metaObject()->className());
    const QSize min = w->minimumSizeHint();
    if (w->width() < min.width() || w->height() < min.height())
        return QStringLiteral("%1 %2x%3 < %4x%5")
            .arg(w->metaObject()->className())
            .arg(w->width())
            .arg(w->height())
            .arg(min.width())
            .arg(min.height());
    return {};
}
} // namespace

class TestMainWindowCockpit : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("ssl-station-cockpit-test"));
        QCoreApplication::setApplicationName(QStringLiteral("ssl-station-cockpit-test"));
        // A settings file of the test's own, in a temporary folder: never the user's.
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.path());
        QVERIFY(QSettings().fileName().startsWith(m_dir.path()));
    }
    void init() { QSettings().clear(); }

    void layoutsKeepTheFieldsShare()
    {
        MainWindow w;
        w.resize(clientSize({1366, 768}));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto share = [&] { return double(w.fieldView()->width()) / w.width(); };
        for (Task t : {Task::Match, Task::VisionTuning, Task::ControllerDesign, Task::Formations, Task::LogReplay,
                       Task::Match, Task::Formations}) {
            w.layouts()->action(t)->trigger();
            QCOMPARE(w.layouts()->current(), t);
            if (t == Task::Match || t == Task::Formations)
                QTRY_VERIFY2_WITH_TIMEOUT(share() >= WindowLayouts::kFieldShare, qPrintable(QString::number(share())), 2000);
            else
                QTRY_VERIFY_WITH_TIMEOUT(w.fieldView()->width() >= w.fieldView()->minimumWidth(), 2000);
        }
        // The task's dock is what shows.
        w.layouts()->apply(Task::VisionTuning);
        QTRY_VERIFY(w.findChild<QDockWidget *>(QStringLiteral("cameraDock"))->isVisible());
        QVERIFY(!w.findChild<QDockWidget *>(QStringLiteral("formationDock"))->isVisible());
        w.layouts()->apply(Task::LogReplay);
        auto *robots = w.findChild<QDockWidget *>(QStringLiteral("robotStatusDock"));
        auto *log = w.findChild<QDockWidget *>(QStringLiteral("logPlayerDock"));
        QVERIFY(w.tabifiedDockWidgets(robots).contains(log)); // they share the space under the field
    }

    void layoutChangesAreKeptUntilReset()
    {
        MainWindow w;
        w.resize(clientSize({1366, 768}));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.layouts()->apply(Task::Match);
        auto *camera = w.findChild<QDockWidget *>(QStringLiteral("cameraDock"));
        QVERIFY(!camera->isVisible());
        camera->show(); // the operator's own change to Match
        w.layouts()->apply(Task::Formations);
        QTRY_VERIFY(!camera->isVisible());
        w.layouts()->apply(Task::Match);
        QTRY_VERIFY(camera->isVisible());
        w.layouts()->resetAction()->trigger();
        QTRY_VERIFY(!camera->isVisible());
    }

    void fitsTheScreen_data()
    {
        QTest::addColumn<QSize>("screen");
        QTest::addColumn<int>("task");
        for (QSize screen : {QSize(1366, 768), QSize(1920, 1080)})
            for (Task t : {Task::Match, Task::VisionTuning, Task::ControllerDesign, Task::Formations, Task::LogReplay})
                QTest::addRow("%dx%d %s", screen.width(), screen.height(), qPrintable(WindowLayouts::key(t)))
                    << screen << int(t);
    }
    void fitsTheScreen()
    {
        QFETCH(QSize, screen);
        QFETCH(int, task);
        const auto t = static_cast<Task>(task);
        MainWindow w;
        w.setFixedSize(clientSize(screen));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.layouts()->apply(t);
        QTest::qWait(200);
        // The field: half the width in Match and Formations, a third otherwise,
        // and never lower than a third of the window.
        const double share = t == Task::Match || t == Task::Formations ? WindowLayouts::kFieldShare : 1.0 / 3.0;
        QTRY_VERIFY2_WITH_TIMEOUT(w.fieldView()->width() >= share * w.width() - 1,
                                  qPrintable(QStringLiteral("field %1 of %2").arg(w.fieldView()->width()).arg(w.width())), 2000);
        QVERIFY(w.fieldView()->height() >= w.height() / 3);
        // Every toolbar control shown whole: no overflow menu, nothing squeezed.
        for (QToolBar *bar : w.toolBars())
            for (QAction *a : bar->actions()) {
                if (a->isSeparator())
                    continue;
                QWidget *widget = bar->widgetForAction(a);
                if (qEnvironmentVariableIsSet("SSL_COCKPIT_DEBUG"))
                    qInfo() << bar->objectName() << a->text() << widget->geometry() << bar->geometry();
                QVERIFY2(widget, qPrintable(a->text()));
                const QString why = clipped(widget);
                QVERIFY2(why.isEmpty(), qPrintable(a->text() + QStringLiteral(": ") + why));
            }
        // The status bar's labels and the robot rows.
        for (QLabel *l : w.statusBar()->findChildren<QLabel *>())
            if (!l->text().isEmpty())
                QVERIFY2(clipped(l).isEmpty(), qPrintable(l->text() + QStringLiteral(": ") + clipped(l)));
        QTableWidget *table = w.robotStatus()->table();
        if (table->isVisible()) {
            QTRY_VERIFY_WITH_TIMEOUT(table->rowCount() == 2, 3000);
            // Both demo robots' rows fit in the table.
            QVERIFY(table->viewport()->height() >= table->rowViewportPosition(1) + table->rowHeight(1));
        }
        // The camera panel: each threshold slider beside, not under, its spin box.
        if (t == Task::VisionTuning) {
            auto *panel = w.cameraTuning();
            for (int ch = 0; ch < 3; ++ch)
                for (bool high : {false, true}) {
                    QSlider *slider = panel->slider(ch, high);
                    QSpinBox *spin = nullptr;
                    for (QSpinBox *b : panel->findChildren<QSpinBox *>())
                        if (b->value() == slider->value() && qAbs(b->geometry().center().y() - slider->geometry().center().y()) < 8)
                            spin = b;
                    QVERIFY(spin);
                    QVERIFY2(clipped(slider).isEmpty(), qPrintable(clipped(slider)));
                    QVERIFY2(clipped(spin).isEmpty(), qPrintable(clipped(spin)));
                    QVERIFY(slider->mapTo(panel, QPoint(slider->width(), 0)).x() <= spin->mapTo(panel, QPoint(0, 0)).x());
                }
        }
        // Open docks: their panels keep their minimum size (they scroll instead).
        for (auto *panel : std::initializer_list<QWidget *>{w.controllerDesign(), w.formationPicker(), w.cameraTuning()})
            if (panel->isVisible()) {
                const QSize min = panel->minimumSizeHint();
                QVERIFY2(panel->width() >= min.width() && panel->height() >= min.height(),
                         qPrintable(QStringLiteral("%1 %2x%3 < %4x%5").arg(panel->metaObject()->className()).arg(panel->width())
                                        .arg(panel->height()).arg(min.width()).arg(min.height())));
            }
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            w.grab().save(QStringLiteral("%1/cockpit-%2-%3x%4.png")
                              .arg(qEnvironmentVariable("SSL_SCREENSHOT_DIR"), WindowLayouts::key(t))
                              .arg(screen.width())
                              .arg(screen.height()));
    }

    // The camera panel fits its dock: opened as `gui --dock camera` does (on
    // the Match layout) and by the Vision tuning layout, at 1366 × 768 and
    // 1920 × 1080, every control of the panel lies inside the part of the
    // dock that shows — nothing to scroll sideways, no button cut at the
    // right edge, none under the side column's edge.
    void cameraPanelFitsItsDock_data()
    {
        QTest::addColumn<QSize>("screen");
        QTest::addColumn<bool>("visionLayout");
        QTest::addColumn<int>("font_pt");
        for (QSize screen : {QSize(1366, 768), QSize(1920, 1080)})
            for (bool vision : {false, true})
                QTest::addRow("%dx%d %s", screen.width(), screen.height(), vision ? "vision layout" : "--dock camera")
                    << screen << vision << kDesktopFont_pt;
        // A small font: 36 font heights (468 px) are narrower than the
        // panel's minimum, so the dock widens to it.
        QTest::addRow("1366x768 --dock camera, 7 pt") << QSize(1366, 768) << false << kSmallFont_pt;
    }
    void cameraPanelFitsItsDock()
    {
        QFETCH(QSize, screen);
        QFETCH(bool, visionLayout);
        QFETCH(int, font_pt);
        // The font an X desktop without a theme gives the station (xcb's
        // default), not the offscreen platform's 12 pt: a dock opened on top
        // of a layout is as wide as its scroll area's size hint, which Qt caps
        // at 36 font heights (612 px with this font).
        const QFont offscreenFont = QApplication::font();
        QApplication::setFont(QFont(QStringLiteral("Sans Serif"), font_pt));
        const auto restoreFont = qScopeGuard([&] { QApplication::setFont(offscreenFont); });
        MainWindow w;
        w.setFixedSize(clientSize(screen));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        if (visionLayout) {
            w.layouts()->apply(Task::VisionTuning);
        } else {
            w.layouts()->apply(Task::Match);
            app::GuiOptions o;
            o.docks = QStringList{QStringLiteral("camera")};
            QVERIFY(w.apply(o).isEmpty());
        }
        auto *dock = w.findChild<QDockWidget *>(QStringLiteral("cameraDock"));
        QTRY_VERIFY(dock->isVisible());
        QTest::qWait(200); // the layout's second sizing pass
        auto *area = qobject_cast<QScrollArea *>(dock->widget());
        QVERIFY(area);
        auto *panel = w.cameraTuning();
        auto *column = panel->findChild<QScrollArea *>(QStringLiteral("cameraControls"));
        QVERIFY(column);
        const QString sizes = QStringLiteral("dock %1 px wide, panel %2 (minimum %3), controls column %4")
                                  .arg(dock->width())
                                  .arg(panel->width())
                                  .arg(panel->minimumSizeHint().width())
                                  .arg(column->width());
        if (qEnvironmentVariableIsSet("SSL_COCKPIT_DEBUG"))
            qInfo() << sizes << panel->font().toString() << panel->fontMetrics().height();
        QVERIFY2(area->horizontalScrollBar()->maximum() == 0, qPrintable(sizes));
        auto rightOf = [&](const QWidget *x) { return x->mapTo(&w, QPoint(x->width() - 1, 0)).x(); };
        auto leftOf = [&](const QWidget *x) { return x->mapTo(&w, QPoint(0, 0)).x(); };
        const int shownLeft = leftOf(area->viewport()), shownRight = rightOf(area->viewport());
        const int columnRight = rightOf(column->viewport());
        int checked = 0;
        for (QWidget *c : panel->findChildren<QWidget *>()) {
            const bool control = qobject_cast<QAbstractButton *>(c) || qobject_cast<QComboBox *>(c)
                                 || qobject_cast<QSlider *>(c) || qobject_cast<QAbstractSpinBox *>(c)
                                 || qobject_cast<QLineEdit *>(c);
            if (!control || !c->isVisibleTo(panel) || qobject_cast<QAbstractSpinBox *>(c->parentWidget()))
                continue;
            const QString what = QStringLiteral("%1 \"%2\" x %3..%4, shown %5..%6, column to %7; %8")
                                     .arg(QString::fromLatin1(c->metaObject()->className()),
                                          qobject_cast<QAbstractButton *>(c) ? qobject_cast<QAbstractButton *>(c)->text()
                                                                              : c->objectName())
                                     .arg(leftOf(c))
                                     .arg(rightOf(c))
                                     .arg(shownLeft)
                                     .arg(shownRight)
                                     .arg(columnRight)
                                     .arg(sizes);
            QVERIFY2(leftOf(c) >= shownLeft && rightOf(c) <= shownRight, qPrintable(what));
            if (column->isAncestorOf(c))
                QVERIFY2(rightOf(c) <= columnRight, qPrintable(what));
            QVERIFY2(c->width() >= c->minimumSizeHint().width(), qPrintable(what)); // not squeezed
            ++checked;
        }
        QVERIFY(checked >= 20); // the panel's buttons, combo boxes, sliders and spin boxes
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            w.grab().save(QStringLiteral("%1/cockpit-camera-%2-%3x%4.png")
                              .arg(qEnvironmentVariable("SSL_SCREENSHOT_DIR"), visionLayout ? QStringLiteral("vision")
                                                                                            : QStringLiteral("dock"))
                              .arg(screen.width())
                              .arg(screen.height()));
    }

    void sessionRestoredInTheNextWindow()
    {
        const QString motor = m_dir.filePath(QStringLiteral("motor.json"));
        const QString thresholds = m_dir.filePath(QStringLiteral("thresholds.json"));
        lti::WheelMotorConfig config;
        config.kp = 3.25; // not the default 2.0
        QVERIFY(lti::WheelMotorConfigFile::save(config, motor).isEmpty());
        vision::ColorThresholds th = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath()).thresholds.value();
        th.classes[0].low[0] = 77; // not the default
        QVERIFY(vision::ThresholdsFile::save(th, thresholds).isEmpty());
        {
            MainWindow w;
            w.resize(780, 540); // inside the offscreen screen (800 × 600): not brought back onto it
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.layouts()->apply(Task::Formations);
            w.setOurTeam(Team::Yellow);
            QVERIFY(w.openFile(MainWindow::FileKind::MotorConfig, motor));
            QVERIFY(w.openFile(MainWindow::FileKind::Thresholds, thresholds));
            QVERIFY(w.selectSink(QStringLiteral("none")));
            w.close(); // as Quit does
        }
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(w.startupProblems().isEmpty(), qPrintable(w.startupProblems().join('\n')));
        QCOMPARE(w.size(), QSize(780, 540));
        QCOMPARE(w.layouts()->current(), Task::Formations);
        QVERIFY(w.findChild<QDockWidget *>(QStringLiteral("formationDock"))->isVisible());
        QCOMPARE(w.engine()->ourTeam(), Team::Yellow);
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("none"));
        QCOMPARE(w.controllerDesign()->config().kp, 3.25);
        QCOMPARE(w.cameraTuning()->thresholdsPath(), thresholds);
        QCOMPARE(int(w.cameraTuning()->thresholds().classes[0].low[0]), 77);
        // Both files are in File → Open recent.
        QStringList recent;
        for (QAction *a : w.recentFilesMenu()->actions())
            recent << a->toolTip();
        QVERIFY(recent.contains(motor) && recent.contains(thresholds));
    }

    // A camera's calibration and the vision config are files in use too:
    // remembered per camera, applied again in the next window.
    void calibrationPerCameraAndVisionConfigRemembered()
    {
        const QString calibration = m_dir.filePath(QStringLiteral("camera1.json"));
        const QString visionConfig = m_dir.filePath(QStringLiteral("vision.json"));
        const sim::CameraRig rig = sim::CameraRig::thesisPair(FieldGeometry::divisionB());
        const vision::CameraCalibration truth = sim::SimCameraBridge::calibrationOf(1, rig.camera(1));
        QVERIFY(vision::CalibrationFile::save(truth, calibration).isEmpty());
        {
            QFile in(vision::VisionConfigFile::defaultPath());
            QVERIFY(in.open(QIODevice::ReadOnly));
            QFile out(visionConfig);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(in.readAll());
        }
        {
            MainWindow w;
            QVERIFY(w.openFile(MainWindow::FileKind::Calibration, calibration, nullptr, 1));
            QVERIFY(w.openFile(MainWindow::FileKind::VisionConfig, visionConfig));
            QString why;
            QVERIFY(!w.openFile(MainWindow::FileKind::VisionConfig, m_dir.filePath(QStringLiteral("none.json")), &why));
            QVERIFY2(why.contains(QLatin1String("none.json")), qPrintable(why));
        }
        QSettings s;
        QCOMPARE(s.value(QStringLiteral("files/calibration/1")).toString(), calibration);
        QCOMPARE(s.value(QStringLiteral("files/visionConfig")).toString(), visionConfig);
        MainWindow w;
        QVERIFY2(w.startupProblems().isEmpty(), qPrintable(w.startupProblems().join('\n')));
        // No camera shown on the detections source: the panel shows the file's calibration.
        QCOMPARE(w.cameraTuning()->calibration().cameraId(), truth.cameraId());
        QCOMPARE(w.cameraTuning()->calibration().tvec()[2], truth.tvec()[2]);
    }

    void commandLineOverridesTheRememberedSession()
    {
        {
            MainWindow w;
            w.show();
            w.layouts()->apply(Task::Formations);
            w.setOurTeam(Team::Yellow);
            w.close();
        }
        QString why;
        const auto options = app::GuiOptions::parse({"ssl-station", "gui", "--team", "blue", "--layout", "vision"}, &why);
        QVERIFY2(options, qPrintable(why));
        MainWindow w(nullptr, &*options);
        QCOMPARE(w.engine()->ourTeam(), Team::Blue);
        QCOMPARE(w.layouts()->current(), Task::VisionTuning);
    }

    void badRememberedFilesAreReportedAndSkipped()
    {
        const QString missing = m_dir.filePath(QStringLiteral("gone/motor.json"));
        const QString broken = m_dir.filePath(QStringLiteral("broken.json"));
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{ not json");
        }
        {
            QSettings s;
            s.setValue(QStringLiteral("files/motorConfig"), missing);
            s.setValue(QStringLiteral("files/thresholds"), broken);
            s.setValue(QStringLiteral("scenario/last"), m_dir.filePath(QStringLiteral("no-scenario.json")));
        }
        MainWindow w;
        w.show();
        // Started anyway, on the demo, with the defaults.
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->robots.size() == 2, 5000);
        QCOMPARE(w.controllerDesign()->config(), lti::WheelMotorConfig{});
        QVERIFY(w.cameraTuning()->thresholdsPath().isEmpty());
        // Each reported, naming its file, in the alert strip and the status bar.
        const QStringList problems = w.startupProblems();
        QCOMPARE(problems.size(), 3);
        for (const QString &path : {missing, broken, m_dir.filePath(QStringLiteral("no-scenario.json"))})
            QVERIFY2(problems.join('\n').contains(path), qPrintable(problems.join('\n')));
        int notices = 0;
        for (const auto &item : w.alertStrip()->items())
            notices += item.severity == widgets::AlertStrip::Severity::Notice;
        QCOMPARE(notices, 3);
        QVERIFY(w.alertStrip()->isVisibleTo(&w));
        // Skipped: not tried again on the next start.
        QVERIFY(!QSettings().contains(QStringLiteral("files/motorConfig")));
        QVERIFY(!QSettings().contains(QStringLiteral("files/thresholds")));
    }

    void alertsFromACraftedSnapshot()
    {
        MainWindow w;
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest(), 5000);
        w.engine()->shutdown(); // only the crafted snapshots from here
        QTest::qWait(100);
        const RobotId robot{Team::Blue, 1};
        auto snapshot = [&](bool failsafe) {
            auto s = std::make_shared<loop::WorldSnapshot>();
            s->time_s = 100.0;
            s->frameRate_hz = 60.0;
            s->tracked.time_s = 100.0;
            tracking::TrackedRobot t;
            t.robot = robot;
            t.lastSeen_s = 100.0;
            t.visible = true;
            s->tracked.robots.push_back(t);
            loop::RobotStatus r;
            r.robot = robot;
            r.tracked = t;
            RobotTelemetry tel;
            tel.robot = robot;
            tel.report.batteryMillivolts = 16000;
            tel.report.status = fw::kStatusKickerReady | (failsafe ? fw::kStatusFailsafe : 0);
            r.telemetry = tel;
            r.telemetryAge_s = 0.0;
            s->robots.push_back(r);
            return loop::WorldSnapshotPtr(s);
        };
        Q_EMIT w.engine()->snapshotUpdated(snapshot(true));
        w.refreshAlerts();
        QCOMPARE(w.alertStrip()->items().size(), size_t(1));
        QVERIFY(w.alertStrip()->items()[0].text.contains(QLatin1String("failsafe")));
        QCOMPARE(w.alertStrip()->items()[0].severity, widgets::AlertStrip::Severity::Critical);
        QCOMPARE(w.fieldView()->flashing(), std::vector<RobotId>{robot});
        // The row flashes: highlighted in one phase, plain in the other.
        bool on = false, off = false;
        QTRY_VERIFY_WITH_TIMEOUT(((w.robotStatus()->refresh(), w.robotStatus()->flashShown(robot)) ? on = true : off = true, on && off),
                                 3000);
        // Cleared by hand: gone while it lasts.
        auto *clear = w.alertStrip()->findChild<QAbstractButton *>();
        QVERIFY(clear);
        clear->click();
        QVERIFY(w.alertStrip()->items().empty());
        Q_EMIT w.engine()->snapshotUpdated(snapshot(true));
        w.refreshAlerts();
        QVERIFY(w.alertStrip()->items().empty());
        // Ends, comes back: shown again; ends: cleared by itself.
        Q_EMIT w.engine()->snapshotUpdated(snapshot(false));
        Q_EMIT w.engine()->snapshotUpdated(snapshot(true));
        w.refreshAlerts();
        QCOMPARE(w.alertStrip()->items().size(), size_t(1));
        Q_EMIT w.engine()->snapshotUpdated(snapshot(false));
        w.refreshAlerts();
        QVERIFY(w.alertStrip()->items().empty());
        QVERIFY(w.fieldView()->flashing().empty());
        QVERIFY(!w.alertStrip()->isVisibleTo(&w));
    }

    void shortcutTableIsComplete()
    {
        MainWindow w;
        const QList<QAction *> listed = w.shortcutActions();
        QVERIFY(!listed.isEmpty());
        QCOMPARE(listed.first()->text(), QStringLiteral("HALT"));
        QCOMPARE(listed.first()->shortcut(), QKeySequence(Qt::Key_Space));
        // Every toolbar action has one and is listed.
        for (QToolBar *bar : w.toolBars())
            for (QAction *a : bar->actions()) {
                if (a->isSeparator() || qobject_cast<QWidgetAction *>(a))
                    continue;
                QVERIFY2(!a->shortcut().isEmpty(), qPrintable(a->text()));
                QVERIFY2(listed.contains(a), qPrintable(a->text()));
            }
        // None taken twice, among everything the window can trigger.
        QMap<QString, QString> taken;
        for (QAction *a : w.findChildren<QAction *>())
            for (const QKeySequence &k : a->shortcuts()) {
                const QString key = k.toString();
                QVERIFY2(!taken.contains(key) || taken[key] == a->text(),
                         qPrintable(QStringLiteral("%1: %2 and %3").arg(key, taken[key], a->text())));
                taken[key] = a->text();
            }
        for (int i = 0; i < WindowLayouts::kTaskCount; ++i)
            QCOMPARE(w.layouts()->action(static_cast<Task>(i))->shortcut(),
                     QKeySequence(QStringLiteral("Ctrl+%1").arg(i + 1)));
        // Help → Keyboard shortcuts shows exactly this list, HALT on Space first.
        app::ShortcutsDialog dialog(listed);
        QCOMPARE(dialog.table()->rowCount(), listed.size());
        QCOMPARE(dialog.table()->item(0, 0)->text(), QStringLiteral("HALT"));
        QCOMPARE(dialog.table()->item(0, 1)->text(), QKeySequence(Qt::Key_Space).toString(QKeySequence::NativeText));
    }

    void alertThresholdsDialogRoundTrip()
    {
        app::AlertThresholds t;
        t.notSeen_s = 0.8;
        t.lowBattery_V = 15.2;
        t.radioLoss = 0.35;
        t.minFrameRate_hz = 45.0;
        const app::AlertThresholds back = app::AlertThresholdsDialog(t).thresholds();
        QCOMPARE(back.notSeen_s, 0.8);
        QCOMPARE(back.lowBattery_V, 15.2);
        QCOMPARE(back.radioLoss, 0.35);
        QCOMPARE(back.minFrameRate_hz, 45.0);
        QCOMPARE(back.kickerCharge_s, app::AlertThresholds{}.kickerCharge_s);
        // Kept in the settings: the next window's monitor uses them.
        {
            QSettings s;
            back.save(s);
        }
        MainWindow w;
        QCOMPARE(w.alerts()->thresholds().lowBattery_V, 15.2);
        QCOMPARE(w.alerts()->thresholds().radioLoss, 0.35);
    }

    void sigtermClosesTheWindowAsQuitDoes()
    {
        app::QuitOnSignal quit;
        QVERIFY(quit.installed());
        MainWindow w;
        QObject::connect(&quit, &app::QuitOnSignal::received, &w, &QWidget::close);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setOurTeam(Team::Yellow);
        w.layouts()->apply(Task::ControllerDesign);
        QSignalSpy received(&quit, &app::QuitOnSignal::received);
        ::raise(SIGTERM);
        QTRY_COMPARE_WITH_TIMEOUT(received.count(), 1, 3000);
        QCOMPARE(received.at(0).at(0).toInt(), SIGTERM);
        QTRY_VERIFY(!w.isVisible());
        QSettings s;
        QCOMPARE(s.value(QStringLiteral("session/team")).toString(), QStringLiteral("yellow"));
        QCOMPARE(s.value(QStringLiteral("layouts/current")).toString(), QStringLiteral("controller"));
        QVERIFY(!s.value(QStringLiteral("window/geometry")).toByteArray().isEmpty());
        ::raise(SIGINT); // SIGINT too, while the handler is installed
        QTRY_COMPARE_WITH_TIMEOUT(received.count(), 2, 3000);
        QCOMPARE(received.at(1).at(0).toInt(), SIGINT);
    }

    void highContrastIsRemembered()
    {
        {
            MainWindow w;
            QVERIFY(!w.highContrast());
            QAction *toggle = nullptr;
            for (QAction *a : w.shortcutActions())
                if (a->text().remove('&') == QLatin1String("High contrast"))
                    toggle = a;
            QVERIFY(toggle);
            toggle->trigger();
            QVERIFY(w.highContrast() && w.fieldView()->highContrast());
            QCOMPARE(w.palette().color(QPalette::Window), QColor(Qt::white));
        }
        MainWindow w;
        QVERIFY(w.highContrast());
    }
};

QTEST_MAIN(TestMainWindowCockpit)
#include "tst_mainwindowcockpit.moc"
