// The window against a simulator served over the league's simulation
// protocol on 127.0.0.1 (sim::SimProtocolServer on the wall clock, as `sim
// --serve` runs it): source ssl-vision, sink sim-protocol; the Sink combo
// names it, the simulator controls (place ball, place robot, speed, pause)
// reach the server as SimulatorCommands, the station's goal drives the
// served robot, and the Robots dock shows the simulator's ball contact.
// Waits are event-driven with generous bounds.
#include "EngineController.h"
#include "MainWindow.h"
#include "../common/LoopbackPort.h"

#include "sim/ScenarioFile.h"
#include "sim/SimProtocolServer.h"
#include "widgets/status/RobotStatusPanel.h"

#include <QComboBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>

using ssl::app::MainWindow;
using namespace ssl;

namespace {
constexpr int kWait_ms = 30000; // 2 shared cores
}

class TestMainWindowSimProtocol : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void windowDrivesAServedSimulator()
    {
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
        QVERIFY2(load.scenario, qPrintable(load.error));
        sim::SimProtocolServer::Options o;
        o.vision = {QHostAddress(QHostAddress::LocalHost), freeLoopbackPort(), {}};
        o.controlPort = o.bluePort = o.yellowPort = 0;
        sim::SimProtocolServer server(*load.scenario, o);
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));

        MainWindow w;
        w.resize(1366, 768);
        QVERIFY2(w.startLiveSource(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(o.vision.port), {}, &error), qPrintable(error));
        const QString spec = QStringLiteral("sim-protocol:127.0.0.1@%1,%2").arg(server.bluePort()).arg(server.controlPort());
        QVERIFY2(w.selectSink(spec, &error), qPrintable(error));
        QCOMPARE(w.engine()->sinkSpec(), spec);
        QComboBox *sinkBox = nullptr;
        for (QComboBox *b : w.findChildren<QComboBox *>())
            if (b->findData(static_cast<int>(MainWindow::SinkKind::SimProtocol)) >= 0)
                sinkBox = b;
        QVERIFY(sinkBox);
        QCOMPARE(sinkBox->currentData().toInt(), static_cast<int>(MainWindow::SinkKind::SimProtocol));

        // Simulator controls → SimulatorCommand.
        w.engine()->placeBall(0.4, -0.3);
        QTRY_VERIFY_WITH_TIMEOUT(server.truth().ball &&
                                     (server.truth().ball->position_m.head<2>() - Eigen::Vector2d(0.4, -0.3)).norm() < 1e-3,
                                 kWait_ms);
        w.engine()->setSimSpeed(2.0);
        QTRY_COMPARE_WITH_TIMEOUT(server.speed(), 2.0, kWait_ms);
        w.engine()->setSimSpeed(1.0);
        QTRY_COMPARE_WITH_TIMEOUT(server.speed(), 1.0, kWait_ms);

        // A goal for blue 0, driven over the protocol.
        const RobotId blue0{Team::Blue, 0};
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest() && w.engine()->latest()->robot(blue0) &&
                                     w.engine()->latest()->robot(blue0)->tracked,
                                 kWait_ms);
        w.engine()->setIntent(loop::GoToIntent{blue0, {Eigen::Vector2d(-0.5, -0.8), std::nullopt}});
        auto at = [&] {
            for (const auto &r : server.truth().robots)
                if (r.robot == blue0)
                    return (r.position_m - Eigen::Vector2d(-0.5, -0.8)).norm() < 0.03;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(at(), kWait_ms);
        // The Robots dock: ball contact from the simulator's replies ("no": blue 0 is not at the ball).
        QTRY_VERIFY_WITH_TIMEOUT(w.engine()->latest()->robot(blue0)->ballContact.has_value(), kWait_ms);
        w.robotStatus()->refresh();
        QTableWidget *t = w.robotStatus()->table();
        bool shown = false;
        for (int row = 0; row < t->rowCount(); ++row)
            if (t->item(row, widgets::RobotStatusPanel::Robot)->text() == QStringLiteral("blue 0"))
                shown = t->item(row, widgets::RobotStatusPanel::Ball)->text() == QStringLiteral("no") &&
                        t->item(row, widgets::RobotStatusPanel::Link)->text() == QStringLiteral("simulator");
        QVERIFY(shown);
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT"))
            w.grab().save(qEnvironmentVariable("SSL_SCREENSHOT"));
        // Pause: the served world stops.
        w.engine()->setSimPaused(true);
        QTRY_VERIFY_WITH_TIMEOUT(server.paused(), kWait_ms);
        w.engine()->shutdown();
        QCOMPARE(server.stats().errorsSent, std::uint64_t{0});
        server.stop();
    }
};

QTEST_MAIN(TestMainWindowSimProtocol)
#include "tst_mainwindowsimprotocol.moc"
