// End to end on the emulated MCU: boots a cross-compiled image in
// qemu-system-arm with the radio UART on a TCP socket at 127.0.0.1, plays the
// robot's XBee module (0x90 frames in, 0x10 frames out), and checks
// closed-loop speeds, the failsafe and rejection of corrupted input.
// Built once per image (tests/firmware/CMakeLists.txt):
//   SSL_FW_QEMU_MACHINE  mps2-an386 | netduinoplus2
//   SSL_FW_QEMU_ELF      the image
//   SSL_FW_QEMU_CONSOLE  1 if the image prints a console on a second UART
//                        (stm32f405: clock report, measured costs)
//
// Timing: QEMU does not run in lockstep with the host clock (it can run
// faster or stall under load), so every timing assertion uses the firmware's
// own tick-stamped telemetry (uptime_ms, last_command_rx_ms,
// failsafe_trip_ms), never the host's wall clock. Wall-clock time only
// paces the commands (every 10 ms, well inside the 100 ms failsafe) and
// bounds every wait so the test cannot hang.
#include "StationSide.h"

#include "firmware/core/MotorUnits.h"
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestRequest.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ssl::fw;
using fwtest::Bytes;

namespace {

constexpr uint8_t kRobotId = SSL_FW_QEMU_ROBOT_ID;
constexpr int kCommandPeriodMs = 10;
constexpr int kBootTimeoutMs = 10000;

// Thesis eq. 3.46 (Kp_dis 0.21, Kd_dis 0.004): time after which a step stays
// inside +-band of its final value: the predicted settling time (0.100 s for
// 5 %, 0.114 s for 2 %).
double predictedSettling(double band)
{
    const double Ts = 0.002, kp = 0.21, kd = 0.004;
    const double b1 = 18 * (Ts * kp + kd), b0 = -18 * kd;
    const double a1 = -1.96 + 18 * (Ts * kp + kd), a0 = 0.96 - 18 * kd;
    double y1 = 0, y2 = 0, last = 0;
    for (int k = 0; k < 1000; ++k) {
        const double y = -a1 * y1 - a0 * y2 + b1 * (k >= 1 ? 1.0 : 0.0) + b0 * (k >= 2 ? 1.0 : 0.0);
        y2 = y1;
        y1 = y;
        if (std::abs(y - 1.0) > band) {
            last = (k + 1) * Ts;
        }
    }
    return last;
}

} // namespace

class TestQemuE2e : public QObject
{
    Q_OBJECT

private:
    QProcess m_qemu;
    QTcpSocket m_socket;
    fwtest::RobotOutput m_out;
    uint16_t m_sequence = 100;
    QTemporaryDir m_tmp;

    QString consolePath() const { return m_tmp.filePath("console.txt"); }
    QString console() const
    {
        QFile f(consolePath());
        return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()) : QString();
    }

    void pump(int ms)
    {
        QElapsedTimer timer;
        timer.start();
        do {
            const int left = int(ms - timer.elapsed());
            m_socket.waitForReadyRead(qBound(1, left, 10));
            const QByteArray data = m_socket.readAll();
            if (!data.isEmpty()) {
                m_out.feed(reinterpret_cast<const uint8_t*>(data.constData()), size_t(data.size()));
            }
        } while (timer.elapsed() < ms);
    }

    void send(const Bytes& bytes)
    {
        m_socket.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size()));
        m_socket.waitForBytesWritten(100);
    }

    RadioCommand command()
    {
        RadioCommand c;
        c.address = {TeamColor::Blue, kRobotId};
        c.sequence = m_sequence++;
        return c;
    }

    bool startQemu()
    {
        QTcpServer probe; // a free port on loopback, released just before QEMU binds it
        if (!probe.listen(QHostAddress::LocalHost, 0)) {
            return false;
        }
        const quint16 port = probe.serverPort();
        probe.close();
        QStringList args = {"-M", SSL_FW_QEMU_MACHINE, "-nographic", "-monitor", "none",
                            "-serial", QString("tcp:127.0.0.1:%1,server=on,wait=off").arg(port)};
        if (SSL_FW_QEMU_CONSOLE) {
            args << "-serial" << QString("file:%1").arg(consolePath());
        }
        // Optional: SSL_FW_QEMU_ICOUNT=0 runs the guest at one instruction per
        // virtual ns (-icount shift=0), so the stm32 image's cost report counts
        // instructions (firmware/README.md, "Measured").
        const QByteArray icount = qgetenv("SSL_FW_QEMU_ICOUNT");
        if (!icount.isEmpty()) {
            args << "-icount" << QString("shift=%1").arg(QString::fromLatin1(icount));
        }
        args << "-kernel" << SSL_FW_QEMU_ELF;
        m_qemu.setProcessChannelMode(QProcess::MergedChannels);
        m_qemu.start(SSL_QEMU_SYSTEM_ARM, args);
        if (!m_qemu.waitForStarted(5000)) {
            return false;
        }
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < 5000 && m_qemu.state() == QProcess::Running) {
            m_socket.connectToHost(QHostAddress::LocalHost, port);
            if (m_socket.waitForConnected(200)) {
                return true;
            }
            m_socket.abort();
            QTest::qWait(50);
        }
        qWarning("QEMU did not accept on port %u: %s", port, m_qemu.readAll().constData());
        m_qemu.kill();
        m_qemu.waitForFinished(3000);
        return false;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY2(QFileInfo::exists(SSL_FW_QEMU_ELF), SSL_FW_QEMU_ELF);
        QVERIFY(m_tmp.isValid());
        bool started = false;
        for (int attempt = 0; attempt < 3 && !started; ++attempt) {
            started = startQemu(); // retry: another process may take the probed port
        }
        QVERIFY2(started, "could not start qemu-system-arm with a TCP serial port");
        QElapsedTimer timer;
        timer.start();
        while (m_out.telemetry.empty() && timer.elapsed() < kBootTimeoutMs) {
            pump(20);
        }
        QVERIFY2(!m_out.telemetry.empty(), "no telemetry from the emulated robot");
    }

    void cleanupTestCase()
    {
        m_socket.abort();
        if (m_qemu.state() != QProcess::NotRunning) {
            m_qemu.kill();
            m_qemu.waitForFinished(3000);
        }
    }

    void bootTelemetry()
    {
        pump(100);
        QVERIFY(m_out.telemetry.size() >= 2);
        const Telemetry& t = m_out.telemetry.back();
        QCOMPARE(t.address.robotId, kRobotId);
        QVERIFY(t.status & kStatusFailsafe); // no command yet
        QVERIFY(!(t.status & kStatusWatchdogReset));
        for (int w = 0; w < 4; ++w) {
            QCOMPARE(t.dutySteps[w], int16_t(0));
        }
        // firmware time advances in 2 ms ticks and telemetry comes every 10 ms of it
        const Telemetry& prev = m_out.telemetry[m_out.telemetry.size() - 2];
        QVERIFY(t.uptimeMs > prev.uptimeMs);
        QCOMPARE(t.uptimeMs % 2, 0u);
        QCOMPARE(m_out.badFrames, 0);
        QCOMPARE(m_out.badMessages, 0);
    }

private:
    // Coasts the robot to rest (failsafe, no commands), bounded.
    void waitForRest()
    {
        QElapsedTimer wall;
        wall.start();
        while (wall.elapsed() < 3000) {
            pump(20);
            const Telemetry& t = m_out.telemetry.back();
            bool still = (t.status & kStatusFailsafe) != 0;
            for (int w = 0; w < 4; ++w) {
                still = still && t.wheelSpeedDeciHz[w] == 0;
            }
            if (still) {
                return;
            }
        }
    }

    // One attempt: drive from rest for 600 ms of firmware time with garbage,
    // corrupted frames and CRC errors interleaved; returns "" if every check
    // held, else what failed. A starved host (the failsafe trips because this
    // process did not get to send for 100 ms) is reported as such.
    QString driveWithGarbage()
    {
        waitForRest();
        // 1500 / -1500 / 750 / -750 rpm = 200 / -200 / 100 / -100 Hz (eq. 3.4)
        const int16_t rpm[4] = {1500, -1500, 750, -750};
        double setpointHz[4];
        for (int w = 0; w < 4; ++w) {
            setpointHz[w] = motorRpmToHallHz(rpm[w]);
        }
        const size_t before = m_out.telemetry.size();
        const Telemetry base = m_out.telemetry.back();
        const uint32_t t0Low = base.uptimeMs; // no command before this
        const uint16_t firstSequence = m_sequence;

        int garbage = 0, badChecksum = 0, badCrc = 0;
        QElapsedTimer wall;
        wall.start();
        uint32_t firmwareElapsed = 0;
        int i = 0;
        while (firmwareElapsed < 600 && wall.elapsed() < 20000) {
            RadioCommand c = command();
            c.mode = DriveMode::WheelSpeeds;
            for (int w = 0; w < 4; ++w) {
                c.wheelRpm[w] = rpm[w];
            }
            const Bytes good = fwtest::frameFor(c);
            if (i % 7 == 3) { // garbage (no 0x7E) then the frame
                send({0x00, 0x55, 0xAA, 0xFF, 0x10, 0x90});
                garbage += 6;
            } else if (i % 7 == 5) { // a corrupted copy (XBee checksum) first
                Bytes bad = good;
                fwtest::corruptChecksum(bad);
                // a 0x7E inside the data would open a second candidate on the
                // rescan (also correct, but a different count): skip those
                if (std::count(bad.begin() + 1, bad.end(), uint8_t(0x7E)) == 0) {
                    send(bad);
                    ++badChecksum;
                    garbage += int(bad.size()) - 1; // rescanned after the failed delimiter
                }
            } else if (i % 7 == 6) { // a valid frame whose CRC-16 is wrong
                Bytes rf = fwtest::payloadFor(c);
                rf[8] ^= 0x04;
                send(fwtest::receiveFrame(rf.data(), rf.size()));
                ++badCrc;
            }
            send(good);
            pump(kCommandPeriodMs);
            ++i;
            firmwareElapsed = m_out.telemetry.back().uptimeMs - t0Low;
        }
        if (firmwareElapsed < 600) {
            return "emulated robot too slow";
        }
        qInfo("firmware time %u ms in %lld ms of wall time", firmwareElapsed, wall.elapsed());
        // wait (bounded) until a report has seen the last command
        const uint16_t lastSent = uint16_t(m_sequence - 1);
        wall.restart();
        while (m_out.telemetry.back().lastSequence != lastSent && wall.elapsed() < 2000) {
            pump(10);
        }
        pump(20);

        // t0: when the first command arrived (firmware time)
        uint32_t t0 = 0;
        size_t firstWithSetpoint = 0;
        for (size_t k = before; k < m_out.telemetry.size(); ++k) {
            // the first report that has seen a command of this attempt
            if (uint16_t(m_out.telemetry[k].lastSequence - firstSequence) < uint16_t(m_sequence - firstSequence)) {
                firstWithSetpoint = k;
                const Telemetry& t = m_out.telemetry[k];
                t0 = t.lastSequence == firstSequence ? t.lastCommandRxMs
                                                     : m_out.telemetry[k - 1].uptimeMs; // conservative
                break;
            }
        }
        if (firstWithSetpoint == 0) {
            return "no report ever showed the commanded setpoints";
        }

        // Predicted: the thesis's discrete loop, 5 % band, plus one telemetry
        // period (the report that shows it) and one control period. (Not the
        // 2 % band: the Hall period measurement lags by up to one electrical
        // period, 10 ms at 100 Hz, so slow wheels ring a little longer inside
        // +-5 % than the linear model predicts; the host closed-loop test
        // covers the 2 % settling of a 200 Hz step.)
        const double predictedMs = predictedSettling(0.05) * 1000.0 + 10.0 + 2.0;
        uint32_t settledAt = t0;
        for (size_t k = firstWithSetpoint; k < m_out.telemetry.size(); ++k) {
            const Telemetry& t = m_out.telemetry[k];
            if (t.status & kStatusFailsafe) {
                return QString("failsafe tripped at %1 ms while commands were flowing: host starved?")
                    .arg(t.failsafeTripMs);
            }
            for (int w = 0; w < 4; ++w) {
                if (t.wheelSetpointDeciHz[w] != hzToDeciHz(float(setpointHz[w]))) {
                    return QString("wheel %1 setpoint %2").arg(w).arg(t.wheelSetpointDeciHz[w]);
                }
                const double err = std::abs(t.wheelSpeedDeciHz[w] / 10.0 - setpointHz[w]);
                if (err > 0.05 * std::abs(setpointHz[w])) {
                    settledAt = t.uptimeMs;
                }
            }
        }
        qInfo("settled (5%%) %u ms after the first command; predicted <= %.0f ms", settledAt - t0, predictedMs);
        if (double(settledAt - t0) > predictedMs) {
            return QString("settled after %1 ms, predicted <= %2 ms").arg(settledAt - t0).arg(predictedMs);
        }

        const Telemetry& t = m_out.telemetry.back();
        for (int w = 0; w < 4; ++w) { // no steady-state error (eq. 3.50)
            if (std::abs(t.wheelSpeedDeciHz[w] / 10.0 - setpointHz[w]) > 0.01 * std::abs(setpointHz[w])) {
                return QString("wheel %1 steady at %2 Hz").arg(w).arg(t.wheelSpeedDeciHz[w] / 10.0);
            }
        }
        // every corrupted input rejected and counted, the link kept going
        const int frameErrors = int(uint16_t(t.rxFrameErrors - base.rxFrameErrors));
        const int messageErrors = int(uint16_t(t.rxMessageErrors - base.rxMessageErrors));
        const int garbageSeen = int(uint16_t(t.rxGarbageBytes - base.rxGarbageBytes));
        const int framesOk = int(uint16_t(t.rxFramesOk - base.rxFramesOk));
        if (frameErrors != badChecksum || messageErrors != badCrc || garbageSeen != garbage || framesOk != i + badCrc) {
            return QString("counters: frame errors %1/%2, message errors %3/%4, garbage %5/%6, frames ok %7/%8")
                .arg(frameErrors).arg(badChecksum).arg(messageErrors).arg(badCrc)
                .arg(garbageSeen).arg(garbage).arg(framesOk).arg(i + badCrc);
        }
        if (t.lastSequence != lastSent || badChecksum == 0 || badCrc == 0) {
            return "last sequence not seen";
        }
        return QString();
    }

    // Drives, then goes silent; returns "" if the failsafe engaged 100..102 ms
    // (firmware time) after the last command with zero duty from then on.
    QString failsafeAfterSilence()
    {
        RadioCommand c = command();
        c.mode = DriveMode::WheelSpeeds;
        for (int16_t& rpm : c.wheelRpm) {
            rpm = 1500;
        }
        for (int k = 0; k < 30; ++k) {
            c.sequence = m_sequence++;
            send(fwtest::frameFor(c));
            pump(kCommandPeriodMs);
        }
        const uint16_t lastSent = uint16_t(m_sequence - 1);
        QElapsedTimer seen;
        seen.start();
        while (m_out.telemetry.back().lastSequence != lastSent && seen.elapsed() < 2000) {
            pump(5);
        }
        const size_t before = m_out.telemetry.size();
        if (m_out.telemetry.back().status & kStatusFailsafe) {
            return "failsafe engaged while commands were flowing: host starved?";
        }
        QElapsedTimer wall;
        wall.start();
        while (wall.elapsed() < 10000
               && (m_out.telemetry.size() == before || !(m_out.telemetry.back().status & kStatusFailsafe)
                   || m_out.telemetry.back().uptimeMs < m_out.telemetry.back().failsafeTripMs + 50)) {
            pump(20);
        }
        const Telemetry& t = m_out.telemetry.back();
        if (!(t.status & kStatusFailsafe)) {
            return "failsafe never engaged";
        }
        const uint32_t delay = t.failsafeTripMs - t.lastCommandRxMs;
        qInfo("failsafe engaged %u ms after the last command (firmware time)", delay);
        if (delay < 100 || delay > 102) {
            return QString("failsafe after %1 ms").arg(delay);
        }
        bool drivingBefore = false;
        for (size_t k = before; k < m_out.telemetry.size(); ++k) {
            const Telemetry& r = m_out.telemetry[k];
            if (r.uptimeMs >= t.failsafeTripMs) {
                for (int w = 0; w < 4; ++w) {
                    if (r.dutySteps[w] != 0) {
                        return QString("duty %1 at %2 ms after the trip").arg(r.dutySteps[w]).arg(r.uptimeMs);
                    }
                }
            } else if (r.dutySteps[0] != 0) {
                drivingBefore = true;
            }
        }
        return drivingBefore ? QString() : QString("motors were not driven before the trip");
    }

    // QEMU and this process share the host: under heavy load this process may
    // not get to send for 100 ms, and the firmware then (rightly) engages the
    // failsafe. Such an attempt is repeated; a firmware bug fails every attempt.
    template <class Attempt>
    void withRetries(Attempt attempt)
    {
        QString why;
        for (int n = 0; n < 3; ++n) {
            why = attempt();
            if (why.isEmpty()) {
                return;
            }
            qWarning("attempt %d: %s", n + 1, qPrintable(why));
        }
        QFAIL(qPrintable(why));
    }

private Q_SLOTS:
    void wheelSpeedsSettleDespiteGarbage()
    {
        withRetries([this] { return driveWithGarbage(); });
    }

    void failsafeZeroesDutyWithin100ms()
    {
        withRetries([this] { return failsafeAfterSilence(); });
    }

    void stepTestOverTheLink()
    {
        StepTestRequest r;
        r.address = {TeamColor::Blue, kRobotId};
        r.sequence = 9;
        r.wheel = 1;
        r.dutySteps = 600;
        r.sampleCount = 200;
        m_out.chunks.clear();
        send(fwtest::frameFor(r));
        QElapsedTimer wall;
        wall.start();
        while (m_out.chunks.size() < 7 && wall.elapsed() < 10000) {
            pump(20);
        }
        QCOMPARE(m_out.chunks.size(), size_t(7)); // ceil(200 / 32)
        QCOMPARE(m_out.chunks.back().firstSample, uint16_t(192));
        QCOMPARE(m_out.chunks.back().count, uint8_t(8));
        // 540 (1 - e^{-0.199/0.0465}) = 532 Hz at the last sample (thesis plant)
        const double last = m_out.chunks.back().hallDeciHz[7] / 10.0;
        QVERIFY2(std::abs(last - 532.3) < 3.0, qPrintable(QString::number(last)));
        QVERIFY(!(m_out.telemetry.back().status & kStatusWatchdogReset));
    }

    // Gains service over the link: accepted gains are echoed (gains_sequence),
    // gains outside the Jury region of eq. 3.46 (Kd_dis 0.2 > 0.10889 -
    // 0.001 Kp_dis) are refused and flagged; the thesis gains are restored.
    void gainsServiceOverTheLink()
    {
        const auto sendGains = [this](uint16_t sequence, int32_t kp, int32_t kd) {
            SetGains g;
            g.address = {TeamColor::Blue, kRobotId};
            g.sequence = sequence;
            g.kpDisMicro = kp;
            g.kdDisMicro = kd;
            send(fwtest::frameFor(g));
            // the answer: a report with either the echo or the rejection flag
            const size_t before = m_out.telemetry.size();
            QElapsedTimer wall;
            wall.start();
            while (wall.elapsed() < 3000
                   && (m_out.telemetry.size() < before + 2
                       || (m_out.telemetry.back().gainsSequence != sequence
                           && !(m_out.telemetry.back().status & kStatusGainsRejected)))) {
                pump(10);
            }
        };
        sendGains(77, 100000, 2000);
        QCOMPARE(m_out.telemetry.back().gainsSequence, uint16_t(77));
        QVERIFY(!(m_out.telemetry.back().status & kStatusGainsRejected));
        sendGains(78, 100000, 200000);
        QVERIFY(m_out.telemetry.back().status & kStatusGainsRejected);
        QCOMPARE(m_out.telemetry.back().gainsSequence, uint16_t(77));
        sendGains(79, 210000, 4000); // the thesis's design again
        QCOMPARE(m_out.telemetry.back().gainsSequence, uint16_t(79));
        QVERIFY(!(m_out.telemetry.back().status & kStatusGainsRejected));
        QCOMPARE(m_out.badFrames, 0);
    }

#if SSL_FW_QEMU_CONSOLE
    // stm32f405 image: the clock-timeout path ran (QEMU models no RCC, so
    // HSERDY never comes and the image must run on the 16 MHz HSI and say so),
    // the tick timer and the ADC ran, and the cost report is printed.
    void consoleReport()
    {
        // wait for a report that covers all the traffic of the slots before
        // (reports come every 500 ticks = 1 s of firmware time)
        const uint targetTicks = m_out.telemetry.back().uptimeMs / 2;
        const QRegularExpression ticksRe("ticks=(\\d+) ");
        // Complete lines only: on a loaded machine the console arrives in
        // pieces, and a report line can be cut anywhere.
        const auto complete = [](const QString& text) { return text.left(text.lastIndexOf('\n') + 1); };
        const auto lastTicks = [&](const QString& text) {
            const QStringList lines = complete(text).split('\n').filter("cost ticks=");
            return lines.isEmpty() ? 0u : ticksRe.match(lines.last()).captured(1).toUInt();
        };
        QElapsedTimer wall;
        wall.start();
        while (lastTicks(console()) < targetTicks && wall.elapsed() < 10000) {
            pump(50);
        }
        const QString text = complete(console());
        for (const QString& line : text.split('\n').mid(0, 3)) {
            qInfo("%s", qPrintable(line.trimmed()));
        }
        const QStringList costs = text.split('\n').filter("cost ticks=");
        QVERIFY2(!costs.isEmpty(), qPrintable(text));
        qInfo("%d reports; last: %s", int(costs.size()), qPrintable(costs.last().trimmed()));
        QVERIFY2(text.contains("source=HSI fallback=timeout:HSE ready"), qPrintable(text));
        QVERIFY(text.contains("sysclk_hz=16000000"));
        QVERIFY(text.contains("radio_rx=interrupt"));
        // every tick read one ADC conversion; QEMU never sets EOC
        const QRegularExpression eocRe("adc_eoc_missing=(\\d+)");
        const uint ticks = ticksRe.match(costs.last()).captured(1).toUInt();
        QVERIFY(ticks >= 500);
        const uint eocMissing = eocRe.match(costs.last()).captured(1).toUInt();
        // Ticks go on while the line is printed (a loaded host slows QEMU's
        // UART against its timer), so the count is bounded by the ticks read
        // at the start of this line and of the next one, not by a fixed slack.
        QVERIFY2(eocMissing >= ticks, qPrintable(costs.last()));
        if (costs.size() >= 2) {
            const QString &before = costs[costs.size() - 2];
            const uint eocBefore = eocRe.match(before).captured(1).toUInt();
            QVERIFY2(eocBefore >= ticksRe.match(before).captured(1).toUInt() && eocBefore <= ticks,
                     qPrintable(before + " / " + costs.last()));
        }
        // the radio bytes of this test came through the RX interrupt
        const QRegularExpression rxRe("rx_bytes=(\\d+) ");
        QVERIFY(rxRe.match(costs.last()).captured(1).toUInt() > 1000);
    }
#endif // only images with a console have a report to check (mps2 has none)
};

QTEST_GUILESS_MAIN(TestQemuE2e)
#include "tst_qemu_e2e.moc"
