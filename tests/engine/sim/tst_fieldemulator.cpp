// FieldEmulator driven by hand (wallClock = false, pump() in 1 ms steps) so
// the numbers are exact: its SSL-Vision packets as the station's receiver
// decodes them (rate, Unix stamps, vision latency, geometry period), and the
// scenario's radio latency and loss as the station's XBeeSerialLink sees them
// through the pty. Option and path errors come back as messages.
#include "sim/FieldEmulator.h"

#include "net/SslVisionReceiver.h"
#include "net/XBeeSerialLink.h"
#include "sim/ScenarioFile.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include <chrono>
#include <cmath>

using namespace ssl;
using namespace ssl::sim;

namespace {

constexpr double kStep_s = 0.001;

quint16 freePort()
{
    QUdpSocket s;
    s.bind(QHostAddress(QHostAddress::LocalHost), 0);
    return s.localPort();
}

Scenario testbed()
{
    const ScenarioLoad load = ScenarioFile::load(ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    return *load.scenario;
}

FieldEmulator::Options manual(quint16 port)
{
    FieldEmulator::Options o;
    o.vision = {QHostAddress(QHostAddress::LocalHost), port, {}};
    o.wallClock = false;
    return o;
}

// The station side of the pty on the emulator's (virtual) clock.
struct Station
{
    net::XBeeSerialLink link;
    Station(const QString &port, FieldEmulator &emu)
        : link(
              [&] {
                  net::XBeeSerialLink::Options o;
                  o.portName = port;
                  return o;
              }(),
              [&emu] { return emu.time(); })
    {
    }
};

void pumpMs(FieldEmulator &emu, int ms)
{
    for (int i = 0; i < ms; ++i) {
        QCoreApplication::processEvents();
        emu.pump(kStep_s);
        QCoreApplication::processEvents();
    }
}

RobotCommand forward(RobotId id, double vx)
{
    RobotCommand c;
    c.robot = id;
    c.vx_mps = vx;
    return c;
}

} // namespace

class TestFieldEmulator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void publishesSslVision()
    {
        Scenario s = testbed();
        s.vision.latency_s = 0.025;
        net::SslVisionReceiver::Options vo;
        vo.endpoint = {QHostAddress(QHostAddress::LocalHost), freePort(), {}};
        // The emulator runs faster than the wall clock here: read its stamps
        // as sent (the receiver would otherwise map them onto our clock).
        vo.convertStamps = false;
        net::SslVisionReceiver receiver(vo);
        QVERIFY(receiver.open());
        FieldEmulator emu(s, manual(vo.endpoint.port));
        QString error;
        QVERIFY2(emu.start(&error), qPrintable(error));
        const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
        QVERIFY(std::abs(emu.unixEpoch_s() - now) < 60.0);

        std::vector<DetectionFrame> frames;
        for (int ms = 0; ms < 1000; ++ms) {
            emu.pump(kStep_s);
            if (ms % 50 == 0)
                for (auto &f : receiver.takeDetections())
                    frames.push_back(std::move(f));
        }
        QTRY_VERIFY_WITH_TIMEOUT((([&] {
                                     for (auto &f : receiver.takeDetections())
                                         frames.push_back(std::move(f));
                                 }()),
                                  frames.size() >= 59),
                                 5000);
        // Frame k is captured at the first 1 ms step at or after k/60 s and
        // sent 25 ms later; by t = 1 s those with k/60 + 0.025 ≤ 1, k ≤ 58.
        QCOMPARE(frames.size(), size_t(59));
        QCOMPARE(emu.stats().framesPublished, std::uint64_t(59));
        for (size_t k = 0; k < frames.size(); ++k) {
            const DetectionFrame &f = frames[k];
            const double capture = f.captureTime_s - emu.unixEpoch_s();
            const double expected = static_cast<double>(k) / 60.0;
            QVERIFY2(capture >= expected - 1e-6 && capture <= expected + kStep_s + 1e-6, qPrintable(QString::number(capture)));
            QVERIFY(std::abs(f.sentTime_s - f.captureTime_s - 0.025) < 1e-6); // micro-second resolution on the wire
            QCOMPARE(f.robots.size(), size_t(2));
        }
        // Where the scenario put them, within a few σ of the 2 mm noise.
        for (const RobotDetection &r : frames.front().robots) {
            const Eigen::Vector2d start(-1.0, r.robot.id == 0 ? -0.5 : 0.5);
            QCOMPARE(r.robot.team, Team::Blue);
            QVERIFY((r.position_m - start).norm() < 0.01);
        }
        QCOMPARE(frames.front().balls.size(), size_t(1));
        // Geometry with the first packet, then once a second: t ≈ 0.025, 1.025, 2.025.
        QVERIFY(receiver.geometry());
        QCOMPARE(receiver.geometry()->length_m, 6.05);
        QCOMPARE(receiver.geometryUpdates(), std::uint64_t(1));
        pumpMs(emu, 1500);
        QTRY_VERIFY_WITH_TIMEOUT((receiver.takeDetections(), receiver.geometryUpdates() == 3), 5000);
        QCOMPARE(receiver.stats().rejected(), std::uint64_t(0));
        emu.stop();
    }

    void radioLatencyComesFromTheScenario()
    {
        // One-way latency L = 40 ms, no jitter: a command sent at t0 reaches
        // the firmware at t0 + L (+ up to one 2 ms firmware tick); the next
        // telemetry (every 10 ms) reports it and arrives L later. So the first
        // report counting it arrives in [2L, 2L + 10 + 2 + 1] ms.
        Scenario s = testbed();
        s.radio.latency_s = 0.040;
        s.radio.jitter_s = 0.0;
        FieldEmulator emu(s, manual(freePort()));
        QString error;
        QVERIFY2(emu.start(&error), qPrintable(error));
        QVERIFY(emu.radioPort().startsWith(QStringLiteral("/dev/")));
        QVERIFY(!emu.stationAttached());
        Station station(emu.radioPort(), emu);
        QVERIFY2(station.link.start(&error), qPrintable(error));
        pumpMs(emu, 200);
        QVERIFY(emu.stationAttached());
        auto before = station.link.takeTelemetry();
        QVERIFY(before.size() >= 10); // 200 ms of 10 ms reports, less the first 40 ms in the air
        QCOMPARE(before.back().report.rxFramesOk, std::uint16_t(0));

        const double t0 = emu.time();
        station.link.sendCommands({forward({Team::Blue, 0}, 0.2)});
        double arrived = -1.0;
        for (int ms = 0; ms < 300 && arrived < 0.0; ++ms) {
            pumpMs(emu, 1);
            for (const auto &t : station.link.takeTelemetry())
                if (t.robot.id == 0 && t.report.rxFramesOk >= 1 && arrived < 0.0)
                    arrived = t.receivedAt_s;
        }
        const double delay_ms = (arrived - t0) * 1e3;
        qInfo("command to acknowledging telemetry: %.1f ms (2L = 80 ms)", delay_ms);
        QVERIFY2(arrived > 0.0, "no telemetry acknowledged the command");
        QVERIFY2(delay_ms >= 80.0 - 1.0 && delay_ms <= 80.0 + 13.0 + 1.0, qPrintable(QString::number(delay_ms)));
        emu.stop();
    }

    void radioLossComesFromTheScenario()
    {
        // 25 % of packets lost each way: the link's two estimates land near 0.25.
        Scenario s = testbed();
        s.radio.lossProbability = 0.25;
        FieldEmulator emu(s, manual(freePort()));
        QVERIFY(emu.start());
        Station station(emu.radioPort(), emu);
        QVERIFY(station.link.start());
        for (int cycle = 0; cycle < 400; ++cycle) {
            station.link.sendCommands({forward({Team::Blue, 0}, 0.0), forward({Team::Blue, 1}, 0.0)});
            pumpMs(emu, 10);
            station.link.takeTelemetry();
        }
        const auto q = station.link.linkQuality();
        QCOMPARE(q.size(), size_t(2));
        for (const auto &l : q) {
            qInfo("robot %d: command loss %.3f, telemetry loss %.3f (true 0.25) over %llu reports", l.robot.id,
                  l.commandLoss(), l.telemetryLoss(), static_cast<unsigned long long>(l.reports));
            QVERIFY(l.reports > 200);
            QVERIFY(std::abs(l.commandLoss() - 0.25) < 0.07);
            QVERIFY(std::abs(l.telemetryLoss() - 0.25) < 0.07);
        }
        QCOMPARE(station.link.codec().badFrames(), std::uint64_t(0));
    }

    void unplugAndPlugKeepTheName()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("xbee"));
        QVERIFY(QFile::link(QStringLiteral("/nonexistent/old-pty"), link)); // a stale link from an earlier run
        FieldEmulator::Options o = manual(freePort());
        o.radioLinkPath = link;
        FieldEmulator emu(testbed(), o);
        QString error;
        QVERIFY2(emu.start(&error), qPrintable(error));
        QCOMPARE(QFileInfo(link).symLinkTarget(), emu.radioPort());
        const QString first = emu.radioPort();
        emu.unplugRadio();
        QVERIFY(!emu.radioPlugged());
        QVERIFY(emu.radioPort().isEmpty());
        QVERIFY(!QFileInfo(link).isSymLink());
        pumpMs(emu, 20); // runs on without a radio
        QVERIFY(emu.time() > 0.019);
        QVERIFY2(emu.plugRadio(&error), qPrintable(error));
        QVERIFY(emu.radioPlugged());
        QCOMPARE(QFileInfo(link).symLinkTarget(), emu.radioPort());
        QCOMPARE(emu.stats().unplugs, std::uint64_t(1));
        emu.stop();
        QVERIFY(!QFileInfo(link).isSymLink());
        Q_UNUSED(first);
    }

    void errorsComeBackAsMessages()
    {
        QString error;
        {
            FieldEmulator emu(testbed(), manual(0));
            QVERIFY(!emu.start(&error));
            QVERIFY2(error.contains(QStringLiteral("vision")), qPrintable(error));
            QVERIFY(!emu.running());
        }
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("file"));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        for (const QString &path : {file, dir.filePath(QStringLiteral("no/such/dir"))}) {
            FieldEmulator::Options o = manual(freePort());
            o.radioLinkPath = path;
            FieldEmulator emu(testbed(), o);
            QVERIFY(!emu.start(&error));
            QVERIFY2(error.contains(path), qPrintable(error));
            QVERIFY(!emu.radioPlugged());
        }
        QVERIFY(QFileInfo(file).isFile()); // left alone
        FieldEmulator::Options o = manual(freePort());
        o.frameRate_hz = 0.0;
        FieldEmulator emu(testbed(), o);
        QVERIFY(!emu.start(&error));
        QVERIFY2(error.contains(QStringLiteral("frame rate")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestFieldEmulator)
#include "tst_fieldemulator.moc"
