// The station against vision whose clock is not ours, end to end on one
// machine: a FieldEmulator stamps its SSL-Vision packets (to 127.0.0.1) on
// Unix time (SSL-Vision), seconds since its start (grSim), or a clock seconds
// off and running fast (a camera machine); the station (EngineController,
// ssl-vision:127.0.0.1:PORT and radio:<pty link>) drives blue 0 to a goal
// with each. Expected from the construction: the robot arrives, the
// capture → command latency is the emulator's vision latency plus our
// processing (tens of ms, far below a second; before the sender's clock was
// estimated it was the clock offset itself, e.g. 1.8e9 s), and the estimated
// offset is the emulator's (sender − ours) within the one-way delay.
// Waits are event-driven with generous bounds; nothing asserts on speed.
#include "EngineController.h"
#include "../common/LoopbackPort.h"

#include "net/SimulationTime.h"
#include "sim/FieldEmulator.h"
#include "sim/ScenarioFile.h"

#include <QApplication>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace ssl;
using ssl::app::EngineController;

namespace {

constexpr int kReach_ms = 60000; // generous: 2 cores shared with other builds
constexpr double kGoalTolerance_m = 0.03;
// Latency bound: the scenario's vision latency is a few tens of ms; under
// load the loop may add some — but a wrong clock adds seconds to years.
constexpr double kMaxLatency_s = 0.5;
// The offset estimate includes the one-way delay floor (loopback: well under
// a millisecond, a loaded machine: more), and it follows the emulator's
// skipped stalls (its world time falls behind) only after its 2 s window.
constexpr double kOffsetTolerance_s = 0.2;

bool atGoal(const sim::FieldEmulator &emu, RobotId id, const Eigen::Vector2d &goal)
{
    for (const auto &r : emu.truth().robots)
        if (r.robot == id)
            return (r.position_m - goal).norm() < kGoalTolerance_m && r.velocity_mps.norm() < 0.05;
    return false;
}

} // namespace

class TestFieldClocks : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void drivesWhateverTheVisionClock_data()
    {
        QTest::addColumn<QString>("clock");
        QTest::newRow("unix (SSL-Vision)") << QStringLiteral("unix");
        QTest::newRow("since-start (grSim)") << QStringLiteral("since-start");
        // grSim as it runs: 1/60 s of simulation per 17 ms timer tick, 2 % slow
        // (measured against the real grSim; slower still on a loaded machine).
        QTest::newRow("since-start, 2 % slow (grSim's ticks)") << QStringLiteral("since-start,drift:-19608");
        QTest::newRow("offset -3.5 s, +300 ppm") << QStringLiteral("offset:-3.5,drift:300");
        QTest::newRow("offset 2 h ahead") << QStringLiteral("offset:7200");
    }
    void drivesWhateverTheVisionClock()
    {
        QFETCH(QString, clock);
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
        QVERIFY2(load.scenario, qPrintable(load.error));
        QTemporaryDir dir;
        sim::FieldEmulator::Options o;
        o.vision = {QHostAddress(QHostAddress::LocalHost), freeLoopbackPort(), {}};
        o.radioLinkPath = dir.filePath(QStringLiteral("xbee"));
        QString error;
        QVERIFY2(sim::FieldEmulator::VisionClock::parse(clock, o.visionClock, &error), qPrintable(error));
        sim::FieldEmulator emu(*load.scenario, o);
        QVERIFY2(emu.start(&error), qPrintable(error));

        EngineController station;
        QVERIFY2(station.startLive(QStringLiteral("ssl-vision:127.0.0.1:%1").arg(o.vision.port),
                                   QStringLiteral("radio:") + o.radioLinkPath, {}, {}, &error),
                 qPrintable(error));
        const RobotId blue0{Team::Blue, 0}; // starts at (−1, −0.5)
        const Eigen::Vector2d goal(-0.4, -0.5);
        station.setIntent(loop::GoToIntent{blue0, {goal, std::nullopt}});
        QTRY_VERIFY_WITH_TIMEOUT(atGoal(emu, blue0, goal), kReach_ms);

        // A clock 2 % off is no quartz: a simulation's time, taken at receive
        // once 1.5 s of it has been seen (the robot may have arrived before).
        const bool expectSimulated = std::abs(o.visionClock.drift_ppm) > 5000.0;
        loop::WorldSnapshotPtr snap;
        QTRY_VERIFY_WITH_TIMEOUT((snap = station.latest()) && snap->visionClocks.count(0) && snap->latency.samples > 30 &&
                                     (!expectSimulated || net::SimulationTime::isSimulated(snap->visionClocks.at(0))),
                                 kReach_ms);
        const SenderClock::Status &c = snap->visionClocks.at(0);
        // What the emulator's clock is, sender − ours, at its current world
        // time (which lags Unix time by the stalls it skipped).
        const double t = emu.time();
        const double expectedOffset = emu.visionStamp(t) - (emu.unixEpoch_s() + t + emu.stats().skipped_s);
        QVERIFY2(c.locked, qPrintable(clock));
        QVERIFY2(std::abs(c.offset_s - expectedOffset) < kOffsetTolerance_s,
                 qPrintable(QStringLiteral("%1: offset %2 s, expected %3 s").arg(clock).arg(c.offset_s, 0, 'f', 4).arg(expectedOffset, 0, 'f', 4)));
        QCOMPARE(c.absurd, std::abs(expectedOffset) > 6 * 3600.0);
        QCOMPARE(net::SimulationTime::isSimulated(c), expectSimulated);
        QVERIFY2(snap->latency.p50_s > 0.0 && snap->latency.p50_s < kMaxLatency_s,
                 qPrintable(QStringLiteral("%1: latency p50 %2 s").arg(clock).arg(snap->latency.p50_s)));
        // The tracker kept the robot (a wrong clock expires every track every cycle).
        const loop::RobotStatus *r = snap->robot(blue0);
        QVERIFY(r && r->tracked);
        QVERIFY2((r->tracked->position_m - goal).norm() < 0.05, qPrintable(QString::number((r->tracked->position_m - goal).norm())));
        station.shutdown();
        emu.stop();
    }
};

QTEST_MAIN(TestFieldClocks)
#include "tst_field_clocks.moc"
