// The wheel workflow end to end on the cross-compiled firmware booted in
// QEMU (mps2-an386: its on-chip plant is the thesis's wheel). The robot's
// UART is a pty QEMU makes; this test plays the two XBee modules between it
// and the station's own radio sink (XBeeSerialLink), which opens the slave of
// a sim::PseudoTerminal as its serial port — the robot's 0x10 frames reach
// the station as 0x90 and the other way round. A step test whose fit recovers the thesis motor (K = 0.02 ×
// 45 = 0.9 Hz per duty step, τ = 46.5 ms), gains accepted with the robot's
// gains_sequence, gains outside the Jury region (eq. 3.46) rejected, and a
// closed-loop step with the accepted gains. QEMU runs on the wall clock:
// waits are generous and event-driven; QEMU's output is read in complete
// lines only (a loaded machine delivers them in pieces).
#include "loop/Engine.h"
#include "loop/PortFactory.h"
#include "sim/PseudoTerminal.h"

#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <functional>

using namespace ssl;
using namespace ssl::loop;

namespace {
constexpr int kStartTimeoutMs = 10000;
constexpr int kWaitMs = 30000; // per step: generous, QEMU may run slower than real time
const RobotId kRobot{Team::Blue, SSL_FW_QEMU_ROBOT_ID};
constexpr double kThesisGain_HzPerStep = 0.02 * 45.0;
constexpr double kThesisTau_s = 0.0465;
constexpr std::uint64_t kStationModule64 = 0x0013A20040A1B2C3ull;
constexpr std::uint64_t kRobotModule64 = 0x0013A20040000003ull;

// One XBee module's air side: the 0x10 transmit requests its host writes
// come out of the other module as 0x90 receive packets.
class AirHop final : public ssl::fw::XBeeFrameHandler
{
public:
    explicit AirHop(std::uint64_t source64) : m_source64(source64) {}
    std::vector<std::uint8_t> relay(const std::uint8_t *data, size_t length)
    {
        m_out.clear();
        m_parser.feed(data, length, *this);
        return m_out;
    }
    void onFrame(const std::uint8_t *frameData, size_t length) override
    {
        ssl::fw::XBeeTransmitRequest request;
        if (!ssl::fw::decodeTransmitRequest(frameData, length, request))
            return; // AT commands and the like: a module answers them itself
        ssl::fw::XBeeReceivePacket packet;
        packet.source64 = m_source64;
        packet.rfData = request.rfData;
        packet.rfLength = request.rfLength;
        std::uint8_t frame[ssl::fw::kXBeeMaxFrameData + ssl::fw::kXBeeFrameOverhead];
        const size_t n = ssl::fw::encodeReceivePacket(packet, frame, sizeof frame);
        m_out.insert(m_out.end(), frame, frame + n);
    }

private:
    std::uint64_t m_source64;
    ssl::fw::XBeeParser m_parser;
    std::vector<std::uint8_t> m_out;
};

// Writes all of it (a pty takes a few kB at a time).
bool writeAll(int fd, const std::vector<std::uint8_t> &bytes)
{
    size_t done = 0;
    for (int tries = 0; done < bytes.size() && tries < 1000; ++tries) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n > 0)
            done += static_cast<size_t>(n);
        else
            ::usleep(1000);
    }
    return done == bytes.size();
}

} // namespace

class TestFwQemuWheel : public QObject
{
    Q_OBJECT

    QProcess m_qemu;
    QString m_pty;
    QByteArray m_output;
    int m_robotUart = -1;              // QEMU's pty slave: the robot's UART
    ssl::sim::PseudoTerminal m_station; // the station's XBee serial port
    AirHop m_toStation{kRobotModule64}, m_toRobot{kStationModule64};
    std::unique_ptr<Engine> m_engine;

    // Moves what both sides wrote across the air.
    void pumpAir()
    {
        std::uint8_t buf[4096];
        ssize_t n;
        while ((n = ::read(m_robotUart, buf, sizeof buf)) > 0) {
            const auto out = m_toStation.relay(buf, static_cast<size_t>(n));
            if (!out.empty())
                m_station.write(out.data(), out.size());
        }
        const std::vector<std::uint8_t> fromStation = m_station.read();
        if (!fromStation.empty())
            writeAll(m_robotUart, m_toRobot.relay(fromStation.data(), fromStation.size()));
    }

    bool waitFor(const std::function<bool()> &done, int timeoutMs = kWaitMs)
    {
        QElapsedTimer t;
        t.start();
        while (!done() && t.elapsed() < timeoutMs && m_qemu.state() == QProcess::Running) {
            pumpAir();
            QTest::qWait(2);
        }
        return done();
    }

    const WheelTestReport &report() const { return m_engine->wheelTests().report(); }

private Q_SLOTS:
    void initTestCase()
    {
        m_qemu.setProcessChannelMode(QProcess::MergedChannels);
        m_qemu.start(SSL_QEMU_SYSTEM_ARM, {"-M", SSL_FW_QEMU_MACHINE, "-nographic", "-monitor", "none", "-chardev",
                                           "pty,id=radio", "-serial", "chardev:radio", "-kernel", SSL_FW_QEMU_ELF});
        QVERIFY2(m_qemu.waitForStarted(kStartTimeoutMs), qPrintable(m_qemu.errorString()));
        // "char device redirected to /dev/pts/N (label radio)", read as whole lines
        static const QRegularExpression redirected(QStringLiteral("redirected to (/dev/pts/\\d+)"));
        QElapsedTimer t;
        t.start();
        while (m_pty.isEmpty() && t.elapsed() < kStartTimeoutMs && m_qemu.state() == QProcess::Running) {
            m_qemu.waitForReadyRead(100);
            m_output += m_qemu.readAll();
            int nl;
            while ((nl = m_output.indexOf('\n')) >= 0) {
                const QString line = QString::fromLocal8Bit(m_output.left(nl));
                m_output.remove(0, nl + 1);
                const auto m = redirected.match(line);
                if (m.hasMatch())
                    m_pty = m.captured(1);
            }
        }
        QVERIFY2(!m_pty.isEmpty(), "QEMU did not report its pty");
        m_robotUart = ::open(m_pty.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY2(m_robotUart >= 0, qPrintable(m_pty));
        termios raw{};
        QVERIFY(::tcgetattr(m_robotUart, &raw) == 0);
        ::cfmakeraw(&raw);
        QVERIFY(::tcsetattr(m_robotUart, TCSANOW, &raw) == 0);
        QString error;
        QVERIFY2(m_station.open(&error), qPrintable(error));
        const auto sink = PortFactory::createSink(QStringLiteral("radio:%1").arg(m_station.slavePath()), nullptr, &error);
        QVERIFY2(sink, qPrintable(error));
        m_engine = std::make_unique<Engine>();
        m_engine->setSink(sink->sink);
        m_engine->start();
        QVERIFY2(waitFor([&] {
                     const auto *page = m_engine->radio().page(kRobot);
                     return page && page->telemetry;
                 }),
                 "no telemetry from the emulated robot over the pty");
    }

    void cleanupTestCase()
    {
        m_engine.reset(); // halts, closes the port
        if (m_robotUart >= 0)
            ::close(m_robotUart);
        m_qemu.kill();
        m_qemu.waitForFinished(5000);
    }

    void stepTestIdentifiesTheThesisWheel()
    {
        WheelStepRequest r;
        r.robot = kRobot;
        r.wheel = 1;
        r.dutySteps = 300;
        r.duration_s = 0.4;
        r.robotLifted = true;
        m_engine->wheelTest(r);
        QVERIFY2(report().refusal.isEmpty(), qPrintable(report().refusal));
        QVERIFY(waitFor([&] { return report().step.finished(); }));
        const WheelStepStatus &s = report().step;
        QVERIFY2(s.state == WheelStepStatus::State::Done, qPrintable(s.message));
        QCOMPARE(s.samples.size(), size_t(400));
        QVERIFY(s.fit && s.fit->model);
        const lti::FopdtModel &f = *s.fit->model;
        qInfo("QEMU fit: K = %.4f Hz/step, tau = %.2f ms, delay = %.2f ms (%d resend requests, %d repeats)", f.gain,
              f.tau_s * 1e3, f.delay_s * 1e3, s.resendRequests, s.requestRepeats);
        QVERIFY(std::abs(f.gain / kThesisGain_HzPerStep - 1.0) < 0.05);
        QVERIFY(std::abs(f.tau_s / kThesisTau_s - 1.0) < 0.05);
    }

    void gainsLoadAndVerify()
    {
        WheelGainsRequest g;
        g.robots = {kRobot};
        g.kpDis = 0.1;
        g.kdDis = 0.002;
        m_engine->wheelTest(g);
        QVERIFY(waitFor([&] { return report().gains && report().gains->finished(); }));
        const GainsVerdict accepted = report().gains->robots.at(0);
        QCOMPARE(accepted.state, GainsVerdict::State::Accepted);
        QCOMPARE(accepted.reportedSequence, accepted.sequence);

        // closed loop with them: the PI reaches the setpoint
        WheelStepRequest r;
        r.robot = kRobot;
        r.wheel = 0;
        r.setpoint_hz = 200.0;
        r.duration_s = 0.5;
        r.robotLifted = true;
        m_engine->wheelTest(r);
        QVERIFY(waitFor([&] { return report().step.finished(); }));
        QVERIFY2(report().step.state == WheelStepStatus::State::Done, qPrintable(report().step.message));
        QVERIFY(std::abs(report().step.samples.value.back() - 200.0) < 4.0);

        // outside the region: refused, the accepted sequence stays
        g.kdDis = 0.2;
        m_engine->wheelTest(g);
        QVERIFY(waitFor([&] { return report().gains && report().gains->finished(); }));
        QCOMPARE(report().gains->robots.at(0).state, GainsVerdict::State::Rejected);
        QCOMPARE(report().gains->robots.at(0).reportedSequence, accepted.sequence);
    }
};

QTEST_GUILESS_MAIN(TestFwQemuWheel)
#include "tst_fw_qemu_wheel.moc"
