// The whole RobotFirmware on HostRobot, driven through its radio exactly as
// the station would (0x90 frames in, 0x10 frames out): mixing, wheel-speed
// mode, failsafe, halt, rejected frames, gains service, step test, kicker,
// Hall faults. Expectations are computed here from the thesis formulas.
#include "StationSide.h"

#include "firmware/core/MotorUnits.h"
#include "firmware/ports/host/HostRobot.h"
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ssl::fw;
using fwtest::Bytes;

namespace {

const double kHzPerMps = 3.0 * 8.0 / (2.0 * M_PI * 0.025); // gear x pole pairs / (2 pi r)

struct Rig
{
    HostRobot robot;
    fwtest::RobotOutput out;
    uint16_t sequence = 0;

    explicit Rig(const FirmwareConfig& c = {}) : robot(c) {}

    void send(const Bytes& frame) { robot.deliver(frame.data(), frame.size()); }
    template <class T>
    void sendMessage(const T& m) { send(fwtest::frameFor(m)); }
    void run(uint32_t ms)
    {
        for (uint32_t t = 0; t < ms; t += 2) {
            robot.step();
            uint8_t buf[512];
            size_t n;
            while ((n = robot.take(buf, sizeof buf)) > 0) {
                out.feed(buf, n);
            }
        }
    }
    // A command every 10 ms for ms milliseconds.
    void drive(RadioCommand c, uint32_t ms)
    {
        for (uint32_t t = 0; t < ms; t += 10) {
            c.sequence = sequence++;
            sendMessage(c);
            run(10);
        }
    }
    const Telemetry& last() const { return out.telemetry.back(); }
};

RadioCommand wheelCommand(int16_t rpm0, int16_t rpm1, int16_t rpm2, int16_t rpm3)
{
    RadioCommand c;
    c.mode = DriveMode::WheelSpeeds;
    c.wheelRpm[0] = rpm0;
    c.wheelRpm[1] = rpm1;
    c.wheelRpm[2] = rpm2;
    c.wheelRpm[3] = rpm3;
    return c;
}

} // namespace

class TestRobotFirmware : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void bootsIntoFailsafeAndReports()
    {
        Rig rig;
        rig.run(100);
        // one telemetry every 10 ms
        QVERIFY(rig.out.telemetry.size() >= 9 && rig.out.telemetry.size() <= 10);
        const Telemetry& t = rig.last();
        QVERIFY(t.status & kStatusFailsafe);
        QCOMPARE(t.uptimeMs, 100u);
        for (int w = 0; w < 4; ++w) {
            QCOMPARE(t.dutySteps[w], int16_t(0));
        }
        QCOMPARE(t.batteryMillivolts, uint16_t(16200));
        QCOMPARE(rig.out.badFrames, 0);
        QCOMPARE(rig.out.badMessages, 0);
    }

    void velocityCommandIsMixedWithKappa()
    {
        Rig rig;
        RadioCommand c;
        // chosen so every wheel turns faster than the Hall estimator's floor
        // (one transition per 30 ms stall timeout = 5.6 Hz)
        c.vxMmPerS = 500;
        c.vyMmPerS = 300;
        c.omegaMradPerS = 2000;
        rig.drive(c, 500);
        const Telemetry& t = rig.last();
        QVERIFY(!(t.status & kStatusFailsafe));
        const double psi[4] = {157, 225, 315, 23};
        for (int w = 0; w < 4; ++w) {
            const double p = psi[w] * M_PI / 180.0;
            const double rim = std::cos(p) * 0.5 + std::sin(p) * 0.3 + 0.08 * 2.0; // eq. 5.29
            QVERIFY(std::abs(rim * kHzPerMps) > 20.0);
            const double hz = rim * kHzPerMps;
            QVERIFY2(std::abs(t.wheelSetpointDeciHz[w] / 10.0 - hz) <= 0.051, qPrintable(QString::number(w)));
            // settled after 500 ms (2 % settling ~0.1 s)
            QVERIFY2(std::abs(t.wheelSpeedDeciHz[w] / 10.0 - hz) <= std::max(1.0, 0.02 * std::abs(hz)),
                     qPrintable(QString("wheel %1: %2 vs %3").arg(w).arg(t.wheelSpeedDeciHz[w] / 10.0).arg(hz)));
        }
        QCOMPARE(t.lastSequence, uint16_t(rig.sequence - 1));
    }

    void wheelSpeedMode()
    {
        Rig rig;
        // 1500 rpm = 200 Hz (eq. 3.4), 750 rpm = 100 Hz; 6000 rpm = 800 Hz is clamped to 540 Hz
        rig.drive(wheelCommand(1500, -1500, 750, 6000), 600);
        const Telemetry& t = rig.last();
        QCOMPARE(t.wheelSetpointDeciHz[0], int16_t(2000));
        QCOMPARE(t.wheelSetpointDeciHz[1], int16_t(-2000));
        QCOMPARE(t.wheelSetpointDeciHz[2], int16_t(1000));
        QCOMPARE(t.wheelSetpointDeciHz[3], int16_t(5400));
        QVERIFY(std::abs(t.wheelSpeedDeciHz[0] - 2000) <= 20);
        QVERIFY(std::abs(t.wheelSpeedDeciHz[1] + 2000) <= 20);
        QVERIFY(std::abs(t.wheelSpeedDeciHz[2] - 1000) <= 20);
        // true motor speed agrees with the reported estimate
        QVERIFY(std::abs(rig.robot.drive().wheel(0).hallHz() - 200.0f) < 2.0f);
    }

    void failsafeWithin100msPlusOnePeriod()
    {
        Rig rig;
        rig.drive(wheelCommand(1500, 1500, 1500, 1500), 300);
        QVERIFY(rig.robot.drive().commandedDuty(0) > 100);
        rig.run(150); // silence
        const Telemetry& t = rig.last();
        QVERIFY(t.status & kStatusFailsafe);
        QVERIFY(t.failsafeTripMs - t.lastCommandRxMs >= 100);
        QVERIFY(t.failsafeTripMs - t.lastCommandRxMs <= 102);
        for (int w = 0; w < 4; ++w) {
            QCOMPARE(t.dutySteps[w], int16_t(0));
        }
        // the first telemetry stamped at/after the trip already shows zero duty
        for (const Telemetry& r : rig.out.telemetry) {
            if (r.uptimeMs >= t.failsafeTripMs) {
                QCOMPARE(r.dutySteps[0], int16_t(0));
            }
        }
        // and a new command recovers
        rig.drive(wheelCommand(750, 750, 750, 750), 50);
        QVERIFY(!(rig.last().status & kStatusFailsafe));
        QVERIFY(rig.robot.drive().commandedDuty(0) > 0);
    }

    void haltStopsAtOnce()
    {
        Rig rig;
        rig.drive(wheelCommand(1500, 1500, 1500, 1500), 200);
        RadioCommand halt;
        halt.flags = kCommandFlagHalt;
        halt.sequence = rig.sequence++;
        rig.sendMessage(halt);
        rig.run(2);
        for (size_t w = 0; w < 4; ++w) {
            QCOMPARE(rig.robot.drive().commandedDuty(w), int16_t(0));
        }
        rig.run(20);
        QVERIFY(rig.last().status & kStatusHalted);
        QVERIFY(!(rig.last().status & kStatusFailsafe)); // the link is fine
    }

    void rejectsCorruptedFramesAndKeepsTheLink()
    {
        Rig rig;
        RadioCommand c = wheelCommand(1500, 1500, 1500, 1500);
        int garbage = 0;
        int frameErrors = 0;
        int messageErrors = 0;
        for (int i = 0; i < 50; ++i) {
            c.sequence = rig.sequence++;
            Bytes f = fwtest::frameFor(c);
            switch (i % 5) {
            case 0: { // garbage without delimiters before the frame
                const Bytes g = {0x00, 0x11, 0x22, 0x33, 0xFF};
                rig.send(g);
                garbage += 5;
                rig.send(f);
                break;
            }
            case 1: { // XBee checksum broken; then a good frame
                Bytes bad = f;
                fwtest::corruptChecksum(bad);
                // (a 0x7E inside the data would open a second, false candidate
                // on the rescan: a different but also correct count; keep it simple)
                if (std::count(bad.begin() + 1, bad.end(), uint8_t(0x7E)) == 0) {
                    rig.send(bad);
                    ++frameErrors;
                    garbage += int(bad.size()) - 1; // rescanned bytes after the failed 0x7E
                }
                rig.send(f);
                break;
            }
            case 2: { // CRC-16 broken inside a frame with a valid XBee checksum
                Bytes rf = fwtest::payloadFor(c);
                rf[6] ^= 0x01;
                rig.send(fwtest::receiveFrame(rf.data(), rf.size()));
                ++messageErrors;
                rig.send(f);
                break;
            }
            case 3: { // unknown message type, correctly sealed
                Bytes rf = fwtest::payloadFor(c);
                rf[1] = 0x7F;
                const uint16_t crc = crc16CcittFalse(rf.data(), rf.size() - 2);
                rf[rf.size() - 2] = uint8_t(crc & 0xFF);
                rf[rf.size() - 1] = uint8_t(crc >> 8);
                rig.send(fwtest::receiveFrame(rf.data(), rf.size()));
                ++messageErrors;
                rig.send(f);
                break;
            }
            default:
                rig.send(f);
            }
            rig.run(10);
        }
        rig.run(10);
        const Telemetry& t = rig.last();
        QVERIFY(!(t.status & kStatusFailsafe));
        QCOMPARE(int(t.rxGarbageBytes), garbage);
        QCOMPARE(int(t.rxFrameErrors), frameErrors);
        QCOMPARE(int(t.rxMessageErrors), messageErrors);
        QCOMPARE(int(t.rxFramesOk), 50 + 10 + 10); // 50 good + the CRC/type rejects had good XBee checksums
        QCOMPARE(t.lastSequence, uint16_t(rig.sequence - 1));
        QVERIFY(std::abs(t.wheelSpeedDeciHz[0] - 2000) <= 20);
    }

    void ignoresOtherRobots()
    {
        Rig rig;
        RadioCommand c = wheelCommand(1500, 1500, 1500, 1500);
        c.address = {TeamColor::Blue, 7};
        for (int i = 0; i < 10; ++i) {
            rig.sendMessage(c);
            rig.run(10);
        }
        QVERIFY(rig.last().status & kStatusFailsafe);
        QCOMPARE(rig.robot.firmware().messagesForOtherRobots(), 10u);
        QCOMPARE(int(rig.last().rxMessageErrors), 0);
    }

    void setGainsOverRadio()
    {
        Rig rig;
        SetGains g;
        g.sequence = 77;
        g.kpDisMicro = 100000;
        g.kdDisMicro = 2000;
        rig.sendMessage(g);
        rig.run(20);
        QCOMPARE(rig.last().gainsSequence, uint16_t(77));
        QCOMPARE(rig.robot.firmware().gains().kpDis, 0.1f);
        QCOMPARE(rig.robot.firmware().gains().kdDis, 0.002f);
        QVERIFY(!(rig.last().status & kStatusGainsRejected));

        // Kd_dis = 0.2 is outside the Jury region (< 0.10889 - 0.001 Kp): refused
        g.sequence = 78;
        g.kdDisMicro = 200000;
        rig.sendMessage(g);
        rig.run(20);
        QCOMPARE(rig.last().gainsSequence, uint16_t(77));
        QVERIFY(rig.last().status & kStatusGainsRejected);
        QCOMPARE(rig.robot.firmware().gains().kdDis, 0.002f);

        // the new gains are in use: first step from rest with e = 200 Hz:
        // 0.1 x 200 + 0.002 x 200 / 0.002 = 220 duty steps
        RadioCommand c = wheelCommand(1500, 0, 0, 0);
        rig.sendMessage(c);
        rig.run(2);
        QCOMPARE(rig.robot.drive().commandedDuty(0), int16_t(220));
    }

    void stepTestStreamsFig36()
    {
        Rig rig;
        StepTestRequest r;
        r.sequence = 5;
        r.wheel = 2;
        r.dutySteps = 600;
        r.sampleCount = 300;
        rig.sendMessage(r);
        rig.run(2);
        QCOMPARE(rig.robot.drive().commandedDuty(2), int16_t(600));
        QCOMPARE(rig.robot.drive().commandedDuty(0), int16_t(0));
        rig.run(400);
        // ceil(300 / 32) = 10 chunks, in order, no gaps
        QCOMPARE(rig.out.chunks.size(), size_t(10));
        std::vector<double> samples;
        for (size_t i = 0; i < rig.out.chunks.size(); ++i) {
            const StepTestChunk& c = rig.out.chunks[i];
            QCOMPARE(c.sequence, uint16_t(5));
            QCOMPARE(c.wheel, uint8_t(2));
            QCOMPARE(c.totalSamples, uint16_t(300));
            QCOMPARE(c.firstSample, uint16_t(i * 32));
            QCOMPARE(c.count, uint8_t(i < 9 ? 32 : 300 - 9 * 32));
            for (uint8_t k = 0; k < c.count; ++k) {
                samples.push_back(c.hallDeciHz[k] / 10.0);
            }
        }
        QCOMPARE(samples.size(), size_t(300));
        // Independent model of what the estimator must report: the plant's
        // electrical revolutions R(t) = integral of f for a 600-step of
        // G_act G_mot (analytic), transitions at R = k/6, and the estimate at
        // time t = n / (6 x span of the last n <= 6 transition gaps) as of the
        // last transition before t (thesis eqs. 3.1-3.4 over one period).
        const double tm = 0.0465, ta = 0.00025;
        auto R = [&](double t) {
            return t <= 0 ? 0.0
                          : 540.0 * (t - (tm * tm * (1 - std::exp(-t / tm)) - ta * ta * (1 - std::exp(-t / ta))) / (tm - ta));
        };
        auto tOfR = [&](double revs) {
            double lo = 0, hi = 1;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                (R(mid) < revs ? lo : hi) = mid;
            }
            return 0.5 * (lo + hi);
        };
        auto expected = [&](double t) {
            const int k = int(std::floor(6.0 * R(t) + 1e-9)); // transitions so far
            const int n = std::min(k - 1, 6);
            if (n <= 0) {
                return 0.0;
            }
            return n / (6.0 * (tOfR(k / 6.0) - tOfR((k - n) / 6.0)));
        };
        // Captures are whole microseconds, so a transition within a few us of
        // a sample instant may fall on either side of it.
        for (size_t i = 10; i < samples.size(); ++i) {
            const double t = double(i) * 1e-3;
            bool match = false;
            for (double dt : {0.0, -5e-6, 5e-6}) {
                const double e = expected(t + dt);
                match = match || std::abs(samples[i] - e) <= 0.005 * e + 0.3;
            }
            QVERIFY2(match, qPrintable(QString("sample %1: %2 vs %3").arg(i).arg(samples[i]).arg(expected(t))));
        }
        QVERIFY(std::abs(samples.back() - 539.0) < 1.5); // 540 (1 - e^{-0.299/0.0465})
        // ends by itself: duty back to 0, flag cleared
        QCOMPARE(rig.robot.drive().commandedDuty(2), int16_t(0));
        QVERIFY(!(rig.last().status & kStatusStepTest));
    }

    // A lost chunk is asked for again; the very request again resends all.
    void stepTestResendsLostChunks()
    {
        Rig rig;
        StepTestRequest r;
        r.sequence = 11;
        r.wheel = 1;
        r.dutySteps = 300;
        r.sampleCount = 100;
        rig.sendMessage(r);
        rig.run(120);
        QCOMPARE(rig.out.chunks.size(), size_t(4)); // ceil(100 / 32)
        std::vector<int16_t> first(rig.out.chunks[1].hallDeciHz, rig.out.chunks[1].hallDeciHz + 32);
        rig.out.chunks.clear();
        StepTestResend again;
        again.sequence = 11;
        again.firstSample = 32;
        again.count = 32;
        rig.sendMessage(again);
        rig.run(20);
        QCOMPARE(rig.out.chunks.size(), size_t(1));
        QCOMPARE(rig.out.chunks[0].firstSample, uint16_t(32));
        QCOMPARE(rig.out.chunks[0].count, uint8_t(32));
        QVERIFY(std::equal(first.begin(), first.end(), rig.out.chunks[0].hallDeciHz));
        // another sequence: ignored; the test is not run again
        again.sequence = 12;
        rig.out.chunks.clear();
        rig.sendMessage(again);
        rig.run(20);
        QVERIFY(rig.out.chunks.empty());
        // the same request again: not re-run (duty stays 0), all 100 samples resent
        rig.sendMessage(r);
        rig.run(4);
        QCOMPARE(rig.robot.drive().commandedDuty(1), int16_t(0));
        rig.run(60);
        QCOMPARE(rig.out.chunks.size(), size_t(4));
        QCOMPARE(rig.out.chunks.back().firstSample, uint16_t(96));
        QCOMPARE(rig.out.chunks.back().count, uint8_t(4));
        // at most one resent chunk per 10 ms: 4 chunks took >= 30 ms
        QCOMPARE(rig.robot.firmware().stepTest().chunksResent(), uint32_t(5));
    }

    // Closed loop: the tested wheel runs its speed controller towards the
    // setpoint, the others stay at rest; first duty from rest with e = 200 Hz:
    // Kp_dis e + Kd_dis e / Ts = 0.21 x 200 + 0.004 x 200 / 0.002 = 442.
    void closedLoopStepTest()
    {
        Rig rig;
        StepTestRequest r;
        r.sequence = 21;
        r.wheel = 3;
        r.sampleCount = 300;
        r.mode = StepTestMode::ClosedLoop;
        r.setpointDeciHz = 2000;
        rig.sendMessage(r);
        rig.run(2);
        QCOMPARE(rig.robot.drive().commandedDuty(3), int16_t(442));
        QCOMPARE(rig.robot.drive().commandedDuty(0), int16_t(0));
        rig.run(400);
        QCOMPARE(rig.out.chunks.size(), size_t(10));
        const StepTestChunk& last = rig.out.chunks.back();
        // the PI has an integrator: no steady-state error
        QVERIFY2(std::abs(last.hallDeciHz[last.count - 1] / 10.0 - 200.0) < 2.0,
                 qPrintable(QString::number(last.hallDeciHz[last.count - 1] / 10.0)));
        QCOMPARE(rig.robot.drive().commandedDuty(3), int16_t(0)); // at rest after the test
    }

    void haltAbortsStepTest()
    {
        Rig rig;
        StepTestRequest r;
        r.wheel = 0;
        r.dutySteps = -300;
        r.sampleCount = 1000;
        rig.sendMessage(r);
        rig.run(120); // telemetry comes every 100 ms during a step test
        QCOMPARE(rig.robot.drive().commandedDuty(0), int16_t(-300));
        QVERIFY(rig.last().status & kStatusStepTest);
        RadioCommand halt;
        halt.flags = kCommandFlagHalt;
        rig.sendMessage(halt);
        rig.run(2);
        QCOMPARE(rig.robot.drive().commandedDuty(0), int16_t(0));
        QVERIFY(!rig.robot.firmware().stepTest().active());
    }

    void kicksOnceWhenCharged()
    {
        Rig rig;
        RadioCommand c;
        c.kickSpeedMmPerS = 3000;
        c.flags = kCommandFlagChipKick;
        // capacitor 220 (1 - e^{-t/0.8}) reaches the 180 V threshold after
        // 0.8 ln(220/40) = 1.364 s
        rig.drive(c, 1300);
        QCOMPARE(rig.robot.power().kicks(), 0u);
        rig.drive(c, 200);
        QCOMPARE(rig.robot.power().kicks(), 1u);
        QCOMPARE(rig.robot.power().lastPulseUs(), uint16_t(3000));
        QVERIFY(rig.robot.power().lastChip());
        rig.drive(c, 2000); // charged again, but not re-armed
        QCOMPARE(rig.robot.power().kicks(), 1u);
        c.kickSpeedMmPerS = 0;
        rig.drive(c, 20);
        c.kickSpeedMmPerS = 1000;
        rig.drive(c, 20);
        QCOMPARE(rig.robot.power().kicks(), 2u);
    }

    void hallFaultIsReported()
    {
        Rig rig;
        rig.drive(wheelCommand(0, 1500, 0, 0), 200);
        rig.robot.drive().forceHallState(1, 7); // a broken sensor line
        rig.drive(wheelCommand(0, 1500, 0, 0), 50);
        bool flagged = false;
        for (const Telemetry& t : rig.out.telemetry) {
            flagged = flagged || ((t.status & kStatusHallFault) && (t.hallFaultMask & 0x02));
        }
        QVERIFY(flagged);
        QVERIFY(rig.last().hallInvalidCount[1] > 0);
        QCOMPARE(rig.last().hallInvalidCount[0], uint8_t(0));
    }
};

QTEST_APPLESS_MAIN(TestRobotFirmware)
#include "tst_robot_firmware.moc"
