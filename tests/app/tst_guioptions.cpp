// `ssl-station gui …`: its options, their errors, and the window applying
// them (offscreen, loopback ports only).
#include "CliRun.h"
#include "../common/LoopbackPort.h"
#include "EngineController.h"
#include "GuiOptions.h"
#include "MainWindow.h"

#include <QAction>
#include <QStandardPaths>
#include <QUdpSocket>
#include <QtTest>

using ssl::app::CommandLine;
using ssl::app::GuiOptions;
using ssl::app::MainWindow;

class TestGuiOptions : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void parses()
    {
        QString why;
        const auto o = GuiOptions::parse({"ssl-station", "gui", "--source", "ssl-vision:127.0.0.1:10006", "--sink",
                                          "radio:/dev/ttyUSB0@115200", "--referee"},
                                         &why);
        QVERIFY2(o, qPrintable(why));
        QCOMPARE(o->source, QStringLiteral("ssl-vision:127.0.0.1:10006"));
        QCOMPARE(o->sink, QStringLiteral("radio:/dev/ttyUSB0@115200"));
        QVERIFY(o->referee);
        QVERIFY(o->refereeEndpoint.isEmpty()); // the league default
        const auto at = GuiOptions::parse({"ssl-station", "gui", "--referee-at", "127.0.0.1:10003"}, &why);
        QVERIFY(at && at->referee);
        QCOMPARE(at->refereeEndpoint, QStringLiteral("127.0.0.1:10003"));
        const auto cam = GuiOptions::parse({"ssl-station", "gui", "--source", "camera:0", "--calib", "cam0.json"}, &why);
        QVERIFY2(cam, qPrintable(why));
        QCOMPARE(cam->calibration, QStringLiteral("cam0.json"));
        QVERIFY(GuiOptions::isGuiCommand({"ssl-station", "gui"}));
        QVERIFY(GuiOptions::isGuiCommand({"ssl-station", "-platform", "offscreen", "gui", "--referee"}));
        QVERIFY(!GuiOptions::isGuiCommand({"ssl-station"}));
        QVERIFY(!GuiOptions::isGuiCommand({"ssl-station", "run", "gui"}));
        // Qt's own window options, before or after the command, are Qt's.
        QVERIFY(GuiOptions::isGuiCommand({"ssl-station", "-style", "Fusion", "gui"}));
        const auto qt = GuiOptions::parse({"ssl-station", "-style", "Fusion", "gui", "-reverse", "--source", "log:x.log"}, &why);
        QVERIFY2(qt, qPrintable(why));
        QCOMPARE(qt->source, QStringLiteral("log:x.log"));
        QVERIFY(!CommandLine().isHeadless({"ssl-station", "-style", "Fusion", "gui", "--source", "sim"}));
        // Layout and contrast: unset means "the last one".
        const auto look = GuiOptions::parse({"ssl-station", "gui", "--layout", "formations", "--high-contrast"}, &why);
        QVERIFY2(look, qPrintable(why));
        QCOMPARE(look->layout, QStringLiteral("formations"));
        QCOMPARE(look->highContrast, std::optional<bool>(true));
        const auto plain = GuiOptions::parse({"ssl-station", "gui", "--normal-contrast"}, &why);
        QVERIFY(plain && plain->highContrast == std::optional<bool>(false) && plain->layout.isEmpty());
        QVERIFY(!GuiOptions::parse({"ssl-station", "gui"}, &why)->highContrast);
        // Docks on top of the layout, repeatable.
        const auto docks = GuiOptions::parse({"ssl-station", "gui", "--dock", "simulator", "--dock", "referee"}, &why);
        QVERIFY2(docks, qPrintable(why));
        QCOMPARE(docks->docks, (QStringList{"simulator", "referee"}));
        QCOMPARE(GuiOptions::dockObjectName(QStringLiteral("simulator")), QStringLiteral("simulatorDock"));
    }

    void refusesClearly_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("no value") << QStringList{"--source"} << "--source";
        QTest::newRow("empty value") << QStringList{"--sink", " "} << "--sink needs a value";
        QTest::newRow("unknown") << QStringList{"--bogus"} << "bogus";
        QTest::newRow("positional") << QStringList{"extra"} << "unexpected argument \"extra\"";
        QTest::newRow("scenario with log") << QStringList{"--scenario", "thesis-testbed", "--source", "log:x.log"}
                                           << "--scenario is for the simulator";
        QTest::newRow("camera without calib") << QStringList{"--source", "camera:0"} << "needs --calib";
        QTest::newRow("unknown layout") << QStringList{"--layout", "cinema"} << "--layout must be one of match, vision";
        QTest::newRow("unknown dock") << QStringList{"--dock", "kitchen"} << "--dock must be one of robots, camera";
        QTest::newRow("both contrasts") << QStringList{"--high-contrast", "--normal-contrast"} << "exclude each other";
        QTest::newRow("calib without camera") << QStringList{"--calib", "c.json"} << "--calib is for a camera";
        QTest::newRow("simulator sink, live source") << QStringList{"--source", "ssl-vision", "--sink", "simulator"}
                                                     << "needs the simulator";
    }
    void refusesClearly()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QString why;
        QVERIFY(!GuiOptions::parse(QStringList{"ssl-station", "gui"} + args, &why));
        QVERIFY2(why.contains(message), qPrintable(why));
        // The headless path says the same with exit code 2.
        const CliRun r = runCommand(QStringLiteral("gui"), args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void helpIsHeadless()
    {
        QVERIFY(!CommandLine().isHeadless({"ssl-station", "gui", "--source", "sim"}));
        QVERIFY(CommandLine().isHeadless({"ssl-station", "gui", "--help"}));
        const CliRun r = runCommand(QStringLiteral("gui"), {"--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains(QStringLiteral("--source")));
        QVERIFY(r.out.contains(QStringLiteral("--referee-at")));
        QVERIFY(runCli({"--help"}).out.contains(QStringLiteral("gui")));
    }

    void windowAppliesThem()
    {
        MainWindow w;
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->simulated, 5000);
        const quint16 vision = freeLoopbackPort(), grsim = freeLoopbackPort(), referee = freeLoopbackPort();
        GuiOptions o;
        o.source = QStringLiteral("ssl-vision:127.0.0.1:%1").arg(vision);
        o.sink = QStringLiteral("grsim:127.0.0.1:%1").arg(grsim);
        o.referee = true;
        o.refereeEndpoint = QStringLiteral("127.0.0.1:%1").arg(referee);
        const QStringList problems = w.apply(o);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
        QCOMPARE(w.engine()->sourceSpec(), o.source);
        QCOMPARE(w.engine()->sinkSpec(), o.sink);
        QVERIFY(w.engine()->refereeAttached());
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && !w.engine()->latest()->simulated, 5000);

        // What cannot be opened is reported and changes nothing.
        GuiOptions bad;
        bad.source = QStringLiteral("log:/nonexistent/match.log");
        bad.sink = QStringLiteral("radio:/dev/nonexistent-tty");
        const QStringList p = w.apply(bad);
        QCOMPARE(p.size(), 2);
        QVERIFY2(p[0].startsWith(QStringLiteral("source:")) && p[0].contains(QStringLiteral("/nonexistent/match.log")),
                 qPrintable(p[0]));
        QVERIFY2(p[1].startsWith(QStringLiteral("sink:")) && p[1].contains(QStringLiteral("nonexistent-tty")),
                 qPrintable(p[1]));
        QCOMPARE(w.engine()->sourceSpec(), o.source);
        QCOMPARE(w.engine()->sinkSpec(), o.sink);

        // Back to a simulator scenario by name; an unknown one is refused.
        GuiOptions sim;
        sim.scenario = QStringLiteral("no-such-scenario");
        QCOMPARE(w.apply(sim).size(), 1);
        sim.scenario = QStringLiteral("thesis-testbed");
        sim.source = QStringLiteral("sim");
        const QStringList ok = w.apply(sim);
        QVERIFY2(ok.isEmpty(), qPrintable(ok.join("; ")));
        QCOMPARE(w.engine()->sourceSpec(), QStringLiteral("sim"));
        QCOMPARE(w.engine()->sinkSpec(), QStringLiteral("simulator"));
    }
};

QTEST_MAIN(TestGuiOptions)
#include "tst_guioptions.moc"
