// CommandFailsafe timing (100 ms, checked every 2 ms control tick, modulo
// 2^32 time) and LoopWatchdog refresh rules, on their own and inside HostRobot.
#include "StationSide.h"

#include "firmware/core/CommandFailsafe.h"
#include "firmware/core/LoopWatchdog.h"
#include "firmware/ports/host/HostRobot.h"
#include "firmware/protocol/RadioCommand.h"

#include <QtTest>

using namespace ssl::fw;

namespace {
struct FakeWatchdog final : hal::Watchdog
{
    int starts = 0;
    int refreshes = 0;
    uint32_t timeout = 0;
    void start(uint32_t t) override
    {
        ++starts;
        timeout = t;
    }
    void refresh() override { ++refreshes; }
    bool causedLastReset() const override { return false; }
};
} // namespace

class TestFailsafe : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void engagedFromBoot()
    {
        CommandFailsafe f;
        QVERIFY(f.engaged());
        QVERIFY(f.update(0));
        QVERIFY(f.update(5000)); // never commanded
    }

    void timeoutExactly100ms()
    {
        CommandFailsafe f;
        f.commandReceived(10);
        QVERIFY(!f.engaged());
        QVERIFY(!f.update(12));
        QVERIFY(!f.update(108)); // 98 ms
        QVERIFY(f.update(110));  // 100 ms
        QCOMPARE(f.tripMs(), 110u);
        QCOMPARE(f.lastCommandMs(), 10u);
        QVERIFY(f.update(200)); // stays engaged
        QCOMPARE(f.tripMs(), 110u);
        f.commandReceived(300);
        QVERIFY(!f.engaged());
        QCOMPARE(f.trips(), 1u); // the timeout (engaged-at-boot is not a trip)
    }

    void onTickGrid()
    {
        // Ticks every 2 ms: the first tick at or after last + 100 ms trips,
        // so the trip is never later than 100 ms + one control period.
        for (uint32_t offset = 0; offset < 2; ++offset) {
            CommandFailsafe f;
            const uint32_t last = 1000 + offset;
            f.commandReceived(last);
            uint32_t t = last + (last % 2); // the first tick at or after the command
            while (!f.update(t)) {
                t += 2;
            }
            QVERIFY(t - last >= 100);
            QVERIFY(t - last <= 102);
        }
    }

    void timeWrapsAround()
    {
        CommandFailsafe f;
        f.commandReceived(0xFFFFFFF0u);
        QVERIFY(!f.update(0x00000050u)); // 0x60 = 96 ms later
        QVERIFY(f.update(0x00000054u));  // 100 ms
    }

    void loopWatchdogNeedsBothLoops()
    {
        FakeWatchdog hw;
        LoopWatchdog wd(hw);
        wd.start(50);
        QCOMPARE(hw.starts, 1);
        QCOMPARE(hw.timeout, 50u);
        QVERIFY(!wd.mainLoopService()); // no tick yet: no refresh
        wd.controlTickAlive();
        QVERIFY(wd.mainLoopService());
        QVERIFY(!wd.mainLoopService()); // main loop spinning, tick dead
        QVERIFY(!wd.mainLoopService());
        wd.controlTickAlive();
        wd.controlTickAlive();
        QVERIFY(wd.mainLoopService());
        QCOMPARE(hw.refreshes, 2);
    }

    void hostRobotWatchdogResets()
    {
        HostRobot robot;
        robot.run(1000);
        QCOMPARE(robot.watchdog().expiries(), 0u);
        QVERIFY(robot.watchdog().refreshes() >= 499u);
        QVERIFY((robot.firmware().makeTelemetry().status & kStatusWatchdogReset) == 0);

        // Main loop hangs: the watchdog (50 ms) resets the MCU.
        robot.hangMainLoop(true);
        int ms = 0;
        while (robot.resets() == 0 && ms < 200) {
            robot.step();
            ms += 2;
        }
        QCOMPARE(robot.resets(), 1u);
        QVERIFY2(ms > 50 && ms <= 54, qPrintable(QString::number(ms))); // 50 ms timeout + one period
        QVERIFY(robot.firmware().makeTelemetry().status & kStatusWatchdogReset);
        QCOMPARE(robot.firmware().uptimeMs(), 0u); // rebooted

        // Control tick dies (main loop alive): also reset.
        robot.run(100);
        robot.hangControlTick(true);
        robot.run(60);
        QCOMPARE(robot.resets(), 2u);
    }

    void hostRobotFailsafeZeroesDuty()
    {
        HostRobot robot;
        RadioCommand c;
        c.mode = DriveMode::WheelSpeeds;
        for (int16_t& rpm : c.wheelRpm) {
            rpm = 1500;
        }
        for (int i = 0; i < 25; ++i) {
            c.sequence = static_cast<uint16_t>(i);
            const fwtest::Bytes f = fwtest::frameFor(c);
            robot.deliver(f.data(), f.size());
            robot.run(10);
        }
        QVERIFY(!robot.firmware().failsafeEngaged());
        QVERIFY(robot.drive().commandedDuty(0) > 0);
        const uint32_t last = robot.firmware().failsafe().lastCommandMs();
        while (!robot.firmware().failsafeEngaged()) {
            robot.step();
            QVERIFY(robot.firmware().uptimeMs() - last <= 102);
        }
        QVERIFY(robot.firmware().uptimeMs() - last >= 100);
        for (size_t w = 0; w < 4; ++w) {
            QCOMPARE(robot.drive().commandedDuty(w), int16_t(0));
        }
    }
};

QTEST_APPLESS_MAIN(TestFailsafe)
#include "tst_failsafe.moc"
