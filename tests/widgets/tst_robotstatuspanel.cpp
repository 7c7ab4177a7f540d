// The robot status panel: one row per robot, stale values greyed, faults red.
#include "widgets/status/RobotStatusPanel.h"

#include <QTableWidget>
#include <QtTest>

using namespace ssl;
using Panel = widgets::RobotStatusPanel;

namespace {
loop::RobotStatus robot(int id, bool visible, std::optional<std::uint8_t> status, double telemetryAge, double loss)
{
    loop::RobotStatus r;
    r.robot = {Team::Blue, id};
    tracking::TrackedRobot t;
    t.robot = r.robot;
    t.position_m = {0.5 * id, -0.25};
    t.velocity_mps = {0.3, 0.4};
    t.visible = visible;
    t.lastSeen_s = visible ? 10.0 : 9.0;
    r.tracked = t;
    r.task = loop::TaskKind::GoTo;
    if (status) {
        RobotTelemetry tm;
        tm.robot = r.robot;
        tm.report.status = *status;
        tm.report.batteryMillivolts = 16100;
        tm.report.kickerVolts = 200;
        r.telemetry = tm;
        r.telemetryAge_s = telemetryAge;
        r.commandsSent = 100;
    }
    r.packetLoss = loss;
    return r;
}
} // namespace

class TestRobotStatusPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void showsEveryRobotWithStaleAndFaultMarking()
    {
        auto s = std::make_shared<loop::WorldSnapshot>();
        s->tracked.time_s = 10.0;
        s->robots.push_back(robot(0, true, std::uint8_t(0), 0.01, 0.02));
        s->robots.push_back(robot(1, false, std::uint8_t(fw::kStatusFailsafe | fw::kStatusHallFault), 0.02, 0.6));
        s->robots.push_back(robot(2, true, std::nullopt, 0.0, std::numeric_limits<double>::quiet_NaN()));
        s->robots.push_back(robot(3, true, std::uint8_t(0), 2.0, 0.0));
        Panel panel;
        panel.setSnapshot(s);
        panel.refresh();
        QTableWidget *t = panel.table();
        QCOMPARE(t->rowCount(), 4);
        QCOMPARE(t->item(0, Panel::Robot)->text(), QStringLiteral("blue 0"));
        QCOMPARE(t->item(0, Panel::Position)->text(), QStringLiteral("0.000, -0.250  0.0°"));
        QCOMPARE(t->item(0, Panel::Velocity)->text(), QStringLiteral("0.50"));
        QCOMPARE(t->item(0, Panel::Battery)->text(), QStringLiteral("16.1 V"));
        QCOMPARE(t->item(0, Panel::Link)->text(), QStringLiteral("2 %"));
        QCOMPARE(t->item(0, Panel::Failsafe)->text(), QStringLiteral("ok"));
        // Robot 1: unseen for 1 s, failsafe and Hall fault, heavy loss.
        QCOMPARE(t->item(1, Panel::Seen)->text(), QStringLiteral("1.0 s ago"));
        QVERIFY(t->item(1, Panel::Position)->foreground().color() != t->item(0, Panel::Position)->foreground().color());
        QCOMPARE(t->item(1, Panel::Failsafe)->text(), QStringLiteral("ENGAGED"));
        QCOMPARE(t->item(1, Panel::Failsafe)->background().color().red(), 255);
        QVERIFY(t->item(1, Panel::Hall)->text().startsWith("FAULT"));
        QCOMPARE(t->item(1, Panel::Link)->text(), QStringLiteral("60 %"));
        QCOMPARE(t->item(1, Panel::Link)->background().color().red(), 255);
        // Robot 2: never reported.
        QCOMPARE(t->item(2, Panel::Battery)->text(), QStringLiteral("—"));
        // Robot 3: its last report is 2 s old: the link column says so.
        QVERIFY(t->item(3, Panel::Link)->text().startsWith("no reply"));
        QVERIFY(t->item(3, Panel::Battery)->foreground().color() != t->item(0, Panel::Battery)->foreground().color());
    }
};

QTEST_MAIN(TestRobotStatusPanel)
#include "tst_robotstatuspanel.moc"
