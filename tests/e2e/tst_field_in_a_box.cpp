// The real-field ports end to end on one machine: a FieldEmulator publishes
// SSL-Vision packets to 127.0.0.1 and plays the robots' XBee radio behind a
// pseudo-terminal; the station (EngineController::startLive with
// ssl-vision:127.0.0.1:PORT and radio:<link to the pty>) drives two robots to
// their goals. Station → API frames over the serial line → the robots' real
// firmware → telemetry → WorldSnapshot → RobotStatusPanel. Then the XBee is
// unplugged (the link shows "no reply", the robots' firmware fails safe, the
// station keeps running) and plugged back in (XBeeSerialLink reconnects and
// the robots drive again). Waits are event-driven with generous bounds: the
// machine may be loaded; nothing asserts on speed.
#include "EngineController.h"
#include "../common/LoopbackPort.h"
#include "widgets/status/RobotStatusPanel.h"

#include "sim/FieldEmulator.h"
#include "sim/ScenarioFile.h"
#include "sim/SimRobot.h"

#include <QApplication>
#include <QFileInfo>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include <cmath>
#include <map>

using namespace ssl;
using ssl::app::EngineController;
using ssl::widgets::RobotStatusPanel;

namespace {

constexpr int kReach_ms = 60000;  // generous: 2 cores shared with other builds
constexpr int kLinkLost_ms = 10000;
constexpr int kReconnect_ms = 20000; // the link's back-off is at most 5 s
constexpr double kGoalTolerance_m = 0.03;

const sim::RobotTruth *truthOf(const sim::WorldTruth &w, RobotId id)
{
    for (const auto &r : w.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}

bool atGoal(const sim::FieldEmulator &emu, RobotId id, const Eigen::Vector2d &goal)
{
    const sim::WorldTruth w = emu.truth();
    const auto *r = truthOf(w, id);
    if (r && qEnvironmentVariableIsSet("SSL_TEST_VERBOSE"))
        qInfo("%d at (%.3f, %.3f) m, %.3f m/s", id.id, r->position_m.x(), r->position_m.y(), r->velocity_mps.norm());
    return r && (r->position_m - goal).norm() < kGoalTolerance_m && r->velocity_mps.norm() < 0.05;
}

bool freshTelemetry(const loop::WorldSnapshot &s, RobotId id)
{
    const loop::RobotStatus *r = s.robot(id);
    return r && r->telemetry && r->telemetryAge_s < RobotStatusPanel::kStale_s && std::isfinite(r->packetLoss);
}

int rowOf(const RobotStatusPanel &panel, const QString &name)
{
    for (int row = 0; row < panel.table()->rowCount(); ++row)
        if (panel.table()->item(row, RobotStatusPanel::Robot) &&
            panel.table()->item(row, RobotStatusPanel::Robot)->text() == name)
            return row;
    return -1;
}

QString cell(const RobotStatusPanel &panel, const QString &robot, int column)
{
    const int row = rowOf(panel, robot);
    if (row < 0 || !panel.table()->item(row, column))
        return {};
    return panel.table()->item(row, column)->text();
}

} // namespace

class TestFieldInABox : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void stationDrivesEmulatedRobotsOverUdpAndSerial()
    {
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
        QVERIFY2(load.scenario, qPrintable(load.error));
        QCOMPARE(load.scenario->robots.size(), size_t(2)); // blue 0 at (−1, −0.5), blue 1 at (−1, 0.5)

        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("xbee"));
        sim::FieldEmulator::Options o;
        o.vision = {QHostAddress(QHostAddress::LocalHost), freeLoopbackPort(), {}};
        o.radioLinkPath = link;
        sim::FieldEmulator emu(*load.scenario, o);
        QString error;
        QVERIFY2(emu.start(&error), qPrintable(error));
        QVERIFY(emu.radioPort().startsWith(QStringLiteral("/dev/")));
        QVERIFY(QFileInfo(link).isSymLink());
        QCOMPARE(QFileInfo(link).symLinkTarget(), emu.radioPort());
        QCOMPARE(emu.stationPort(), link);

        const RobotId blue0{Team::Blue, 0}, blue1{Team::Blue, 1};
        // A battery value the firmware reports but nothing on the station side
        // sets: seeing it in the panel proves the telemetry crossed the line.
        emu.world().robot(blue1)->firmware().power().setBatteryMillivolts(15300);

        EngineController station;
        const QString source = QStringLiteral("ssl-vision:127.0.0.1:%1").arg(o.vision.port);
        QVERIFY2(station.startLive(source, QStringLiteral("radio:") + link, {}, {}, &error), qPrintable(error));
        RobotStatusPanel panel;
        std::map<RobotId, double> maxWheel_hz;
        connect(&station, &EngineController::snapshotUpdated, &panel, [&](loop::WorldSnapshotPtr s) {
            for (const auto &r : s->robots)
                if (r.telemetry)
                    maxWheel_hz[r.robot] = std::max(maxWheel_hz[r.robot], r.measuredWheel_hz.cwiseAbs().maxCoeff());
            panel.setSnapshot(std::move(s));
        });

        // 0.6 m forward each, blue 1 also sideways: away from the ball at the centre.
        const Eigen::Vector2d goal0(-0.4, -0.5), goal1(-0.5, 0.8);
        station.setIntent(loop::GoToIntent{blue0, {goal0, std::nullopt}});
        station.setIntent(loop::GoToIntent{blue1, {goal1, std::nullopt}});
        QTRY_VERIFY_WITH_TIMEOUT(atGoal(emu, blue0, goal0) && atGoal(emu, blue1, goal1), kReach_ms);
        QVERIFY(emu.stats().framesPublished > 0);
        QVERIFY(emu.stats().bytesFromStation > 0);
        QVERIFY(emu.stats().bytesToStation > 0);

        // The snapshot: tracked from the UDP vision, telemetry from the serial line.
        // (Waited for, not sampled: a loaded machine may delay one report.)
        loop::WorldSnapshotPtr snap;
        QTRY_VERIFY_WITH_TIMEOUT((snap = station.latest()) && freshTelemetry(*snap, blue0) && freshTelemetry(*snap, blue1),
                                 kLinkLost_ms);
        QVERIFY(!snap->simulated);
        for (RobotId id : {blue0, blue1}) {
            const loop::RobotStatus *r = snap->robot(id);
            QVERIFY(r->tracked);
            const Eigen::Vector2d goal = id == blue0 ? goal0 : goal1;
            QVERIFY2((r->tracked->position_m - goal).norm() < 0.05, qPrintable(QString::number((r->tracked->position_m - goal).norm())));
            QVERIFY2(r->telemetryAge_s < RobotStatusPanel::kStale_s, qPrintable(QString::number(r->telemetryAge_s)));
            QVERIFY(!r->telemetry->failsafe());
            QVERIFY(r->telemetryReceived > 50);
            // Lossless radio in this scenario: almost every command counted by the firmware.
            QVERIFY2(std::isfinite(r->packetLoss) && r->packetLoss < 0.1, qPrintable(QString::number(r->packetLoss)));
            // The wheels turned on the way (Hall Hz reported by the firmware).
            QVERIFY2(maxWheel_hz[id] > 1.0, qPrintable(QString::number(maxWheel_hz[id])));
        }
        QCOMPARE(snap->robot(blue0)->telemetry->report.batteryMillivolts, std::uint16_t(16200)); // the host port's default
        QCOMPARE(snap->robot(blue1)->telemetry->report.batteryMillivolts, std::uint16_t(15300));

        // The status panel fed that snapshot (no events in between: it shows exactly this one).
        panel.setSnapshot(snap);
        panel.refresh();
        QCOMPARE(panel.table()->rowCount(), 2);
        const QString b0 = QStringLiteral("blue 0"), b1 = QStringLiteral("blue 1");
        QVERIFY(rowOf(panel, b0) >= 0 && rowOf(panel, b1) >= 0);
        QCOMPARE(cell(panel, b0, RobotStatusPanel::Battery), QStringLiteral("16.2 V"));
        QCOMPARE(cell(panel, b1, RobotStatusPanel::Battery), QStringLiteral("15.3 V"));
        QCOMPARE(cell(panel, b0, RobotStatusPanel::Failsafe), QStringLiteral("ok"));
        for (const QString &b : {b0, b1}) {
            const QString linkText = cell(panel, b, RobotStatusPanel::Link);
            QVERIFY2(linkText.endsWith(QLatin1Char('%')), qPrintable(b + ": " + linkText));
        }

        // Unplug the XBee: the station's port errors, no more telemetry.
        emu.unplugRadio();
        QVERIFY(!QFileInfo(link).isSymLink() && !QFileInfo::exists(link));
        QTRY_VERIFY_WITH_TIMEOUT((panel.refresh(), cell(panel, b0, RobotStatusPanel::Link).startsWith(QStringLiteral("no reply")) &&
                                                       cell(panel, b1, RobotStatusPanel::Link).startsWith(QStringLiteral("no reply"))),
                                 kLinkLost_ms);
        // Without commands the robots' own firmware engages its failsafe (100 ms).
        QTRY_VERIFY_WITH_TIMEOUT(emu.world().robot(blue0)->firmware().firmware().failsafeEngaged() &&
                                     emu.world().robot(blue1)->firmware().firmware().failsafeEngaged(),
                                 kLinkLost_ms);
        QVERIFY(station.running());
        const auto cycle = station.latest()->cycle;
        QTRY_VERIFY_WITH_TIMEOUT(station.latest()->cycle > cycle + 10, kLinkLost_ms); // vision still drives the loop

        // Plug it back in (a new pty behind the same name): the link reconnects,
        // fresh telemetry, the failsafe releases, and the robots drive again.
        QVERIFY2(emu.plugRadio(&error), qPrintable(error));
        QCOMPARE(QFileInfo(link).symLinkTarget(), emu.radioPort());
        const Eigen::Vector2d back0(-0.9, -0.4);
        station.setIntent(loop::GoToIntent{blue0, {back0, std::nullopt}});
        QTRY_VERIFY_WITH_TIMEOUT(atGoal(emu, blue0, back0), kReach_ms + kReconnect_ms);
        QTRY_VERIFY_WITH_TIMEOUT((snap = station.latest()) && freshTelemetry(*snap, blue1) &&
                                     !snap->robot(blue1)->telemetry->failsafe(),
                                 kReconnect_ms);
        QTRY_VERIFY_WITH_TIMEOUT((panel.refresh(), cell(panel, b1, RobotStatusPanel::Link).endsWith(QLatin1Char('%'))),
                                 kReconnect_ms);
        QVERIFY(!emu.world().robot(blue0)->firmware().firmware().failsafeEngaged());
        // Held its place meanwhile (it may settle again after the failsafe released).
        QTRY_VERIFY_WITH_TIMEOUT(atGoal(emu, blue1, goal1), kReach_ms);
        QCOMPARE(emu.stats().unplugs, std::uint64_t(1));

        station.shutdown();
        emu.stop();
        QVERIFY(!QFileInfo(link).isSymLink());
    }
};

QTEST_MAIN(TestFieldInABox)
#include "tst_field_in_a_box.moc"
