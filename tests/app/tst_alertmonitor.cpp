// The alert conditions over crafted snapshots: each one is raised when its
// field crosses the threshold (values chosen by hand on either side), ends
// when the field comes back, and a cleared alert stays cleared until its
// condition ends and returns.
#include "AlertMonitor.h"

#include <QtTest>

using namespace ssl;
using app::AlertMonitor;
using Kind = AlertMonitor::Kind;

namespace {
const RobotId kRobot{Team::Blue, 3};

// One robot of ours, seen this frame, healthy telemetry; 60 frames/s.
loop::WorldSnapshot healthy(double t_s)
{
    loop::WorldSnapshot s;
    s.time_s = t_s;
    s.ourTeam = Team::Blue;
    s.frameRate_hz = 60.0;
    s.tracked.time_s = t_s;
    loop::RobotStatus r;
    r.robot = kRobot;
    tracking::TrackedRobot tr;
    tr.robot = kRobot;
    tr.lastSeen_s = t_s;
    tr.visible = true;
    r.tracked = tr;
    RobotTelemetry tel;
    tel.robot = kRobot;
    tel.receivedAt_s = t_s;
    tel.report.batteryMillivolts = 16200;
    tel.report.kickerVolts = 200;
    tel.report.status = fw::kStatusKickerReady;
    r.telemetry = tel;
    r.telemetryAge_s = 0.01;
    r.commandsSent = 100;
    r.telemetryReceived = 100;
    r.packetLoss = 0.0;
    s.robots.push_back(r);
    return s;
}
} // namespace

class TestAlertMonitor : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void healthySnapshotsRaiseNothing()
    {
        AlertMonitor m;
        for (int i = 0; i < 300; ++i)
            m.update(healthy(0.01 * i));
        QVERIFY(m.alerts().empty());
        QVERIFY(m.flashingRobots().empty());
    }

    void eachRobotConditionRaisedAndCleared_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("not seen") << int(Kind::NotSeen);
        QTest::newRow("failsafe") << int(Kind::Failsafe);
        QTest::newRow("hall") << int(Kind::HallFault);
        QTest::newRow("battery") << int(Kind::LowBattery);
        QTest::newRow("radio loss") << int(Kind::RadioLoss);
    }
    void eachRobotConditionRaisedAndCleared()
    {
        QFETCH(int, kind);
        const auto k = static_cast<Kind>(kind);
        AlertMonitor m;
        m.update(healthy(10.0));
        auto bad = [k](double t) {
            loop::WorldSnapshot s = healthy(t);
            loop::RobotStatus &r = s.robots[0];
            switch (k) {
            case Kind::NotSeen: r.tracked->lastSeen_s = t - 0.6; break;           // > 0.5 s
            case Kind::Failsafe: r.telemetry->report.status |= fw::kStatusFailsafe; break;
            case Kind::HallFault:
                r.telemetry->report.status |= fw::kStatusHallFault;
                r.telemetry->report.hallFaultMask = 0b0100;
                break;
            case Kind::LowBattery: r.telemetry->report.batteryMillivolts = 13900; break; // < 14.0 V
            case Kind::RadioLoss: r.packetLoss = 0.25; break;                          // > 20 %
            default: break;
            }
            return s;
        };
        m.update(bad(10.1));
        QVERIFY(m.active(k, kRobot));
        QCOMPARE(m.alerts().size(), size_t(1));
        QVERIFY(m.alerts()[0].text.contains(QLatin1String("blue 3")));
        QCOMPARE(m.flashingRobots(), std::vector<RobotId>{kRobot});
        m.update(healthy(10.2));
        QVERIFY(!m.active(k, kRobot));
        QVERIFY(m.alerts().empty());
    }

    void justInsideTheThresholdsIsQuiet()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(5.0);
        s.robots[0].tracked->lastSeen_s = 5.0 - 0.45;
        s.robots[0].telemetry->report.batteryMillivolts = 14100;
        s.robots[0].packetLoss = 0.15;
        m.update(s);
        QVERIFY(m.alerts().empty());
    }

    void robotNeverTrackedIsNotSeen()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(1.0);
        s.robots[0].tracked.reset();
        m.update(s);
        QVERIFY(m.active(Kind::NotSeen, kRobot));
    }

    void noTelemetryIsARadioAlert()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(1.0);
        s.robots[0].telemetryAge_s = 1.5; // commands sent, nothing back for > 1 s
        m.update(s);
        QVERIFY(m.active(Kind::RadioLoss, kRobot));
        QCOMPARE(m.alerts()[0].severity, AlertMonitor::Severity::Critical);
    }

    void simulatorSinksHaveNoTelemetryToMiss_data()
    {
        QTest::addColumn<QString>("sink");
        QTest::addColumn<bool>("alert");
        // The sinks' own names (GrSimSink / SimProtocolSink::sinkName); a radio does report back.
        QTest::newRow("grSim") << QStringLiteral("grSim 127.0.0.1:20011, blue only, local velocities") << false;
        QTest::newRow("sim-protocol") << QStringLiteral("sim-protocol 127.0.0.1:10301, blue only, local velocities") << false;
        QTest::newRow("radio") << QStringLiteral("radio /dev/ttyUSB0 @ 115200") << true;
    }
    void simulatorSinksHaveNoTelemetryToMiss()
    {
        QFETCH(QString, sink);
        QFETCH(bool, alert);
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(1.0);
        s.sinkName = sink;
        s.robots[0].telemetry.reset();
        s.robots[0].telemetryAge_s = std::numeric_limits<double>::infinity(); // never any
        m.update(s);
        QCOMPARE(m.active(Kind::RadioLoss, kRobot), alert);
    }

    void kickerNotChargingAfterItsTime()
    {
        AlertMonitor m;
        // Not ready from t = 0: quiet at 2.9 s, alert at 3.1 s (threshold 3 s), gone when ready.
        for (double t : {0.0, 1.0, 2.9}) {
            loop::WorldSnapshot s = healthy(t);
            s.robots[0].telemetry->report.status = 0;
            s.robots[0].telemetry->report.kickerVolts = 20;
            m.update(s);
            QVERIFY(!m.active(Kind::KickerNotCharging, kRobot));
        }
        loop::WorldSnapshot s = healthy(3.1);
        s.robots[0].telemetry->report.status = 0;
        m.update(s);
        QVERIFY(m.active(Kind::KickerNotCharging, kRobot));
        m.update(healthy(3.2));
        QVERIFY(!m.active(Kind::KickerNotCharging, kRobot));
    }

    void visionRateAfterTheGraceAndOnlyWhileTheClockRuns()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(0.0);
        s.frameRate_hz = 12.0;
        m.update(s);
        QVERIFY(!m.active(Kind::VisionRate)); // start-up grace
        s = healthy(AlertMonitor::kStartGrace_s + 0.5);
        s.frameRate_hz = 12.0;
        m.update(s);
        QVERIFY(m.active(Kind::VisionRate));
        s.frameRate_hz = 0.0; // a paused clock: the state is kept, not re-judged
        m.update(s);
        QVERIFY(m.active(Kind::VisionRate));
        m.update(healthy(AlertMonitor::kStartGrace_s + 1.0));
        QVERIFY(!m.active(Kind::VisionRate));
    }

    void refereeSilentAndBack()
    {
        AlertMonitor m;
        auto with = [](double t, std::uint64_t accepted) {
            loop::WorldSnapshot s = healthy(t);
            s.refereeInput = net::InputStats{};
            s.refereeInput->accepted = accepted;
            return s;
        };
        m.update(with(0.0, 5));
        m.update(with(0.9, 5));
        QVERIFY(!m.active(Kind::RefereeLost));
        m.update(with(1.2, 5)); // 1.2 s without a new message (> 1 s)
        QVERIFY(m.active(Kind::RefereeLost));
        m.update(with(1.3, 6));
        QVERIFY(!m.active(Kind::RefereeLost));
        // Detached: no referee, no alert.
        m.update(healthy(5.0));
        QVERIFY(!m.active(Kind::RefereeLost));
    }

    void newestFirstAndClearedUntilItReturns()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(1.0);
        s.robots[0].telemetry->report.batteryMillivolts = 13000;
        m.update(s);
        s.time_s = 1.1;
        s.robots[0].telemetry->report.status |= fw::kStatusFailsafe;
        m.update(s);
        QCOMPARE(m.alerts().size(), size_t(2));
        QCOMPARE(m.alerts()[0].kind, Kind::Failsafe);   // raised last
        QCOMPARE(m.alerts()[1].kind, Kind::LowBattery);
        m.dismiss(Kind::Failsafe, kRobot);
        m.update(s); // still failing: stays cleared
        QCOMPARE(m.alerts().size(), size_t(1));
        QCOMPARE(m.alerts()[0].kind, Kind::LowBattery);
        s.robots[0].telemetry->report.status &= static_cast<std::uint8_t>(~fw::kStatusFailsafe);
        m.update(s); // ends …
        s.robots[0].telemetry->report.status |= fw::kStatusFailsafe;
        m.update(s); // … and comes back: shown again
        QVERIFY(m.active(Kind::Failsafe, kRobot));
    }

    void otherTeamIsNotOurs()
    {
        AlertMonitor m;
        loop::WorldSnapshot s = healthy(1.0);
        s.ourTeam = Team::Yellow;
        s.robots[0].telemetry->report.status |= fw::kStatusFailsafe;
        m.update(s);
        QVERIFY(m.alerts().empty());
    }

    void keysRoundTrip()
    {
        const auto k = AlertMonitor::parseKey(AlertMonitor::key(Kind::HallFault, RobotId{Team::Yellow, 7}));
        QVERIFY(k);
        QCOMPARE(k->first, Kind::HallFault);
        QVERIFY(k->second && *k->second == (RobotId{Team::Yellow, 7}));
        const auto v = AlertMonitor::parseKey(AlertMonitor::key(Kind::VisionRate, std::nullopt));
        QVERIFY(v && v->first == Kind::VisionRate && !v->second);
        QVERIFY(!AlertMonitor::parseKey(QStringLiteral("x:y")));
    }
};

QTEST_GUILESS_MAIN(TestAlertMonitor)
#include "tst_alertmonitor.moc"
