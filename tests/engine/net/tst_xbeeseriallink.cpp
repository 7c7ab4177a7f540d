// The XBee link end to end over a pseudo-terminal: XBeeSerialLink on the
// slave side; on the master side the simulator's radio (WorldSimulator plays
// the station's XBee module and the robots' modules, each robot running its
// real firmware on the host port). Station → API frames → firmware →
// telemetry → station.
#include "net/XBeeSerialLink.h"

#include "sim/WorldSimulator.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cerrno>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace ssl;
using namespace ssl::net;

namespace {

struct Pty
{
    int master = -1;
    QString slavePath;
    bool open()
    {
        int slave = -1;
        char name[256] = {};
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
            return false;
        termios t{};
        ::tcgetattr(slave, &t);
        ::cfmakeraw(&t);
        ::tcsetattr(slave, TCSANOW, &t);
        ::close(slave); // the link opens it by name
        ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
        slavePath = QString::fromLocal8Bit(name);
        return true;
    }
    void close()
    {
        if (master >= 0)
            ::close(master);
        master = -1;
    }
    ~Pty() { close(); }
};

// The far side of the serial line: bytes in → the simulated radio → bytes out.
struct FarSide
{
    sim::WorldSimulator world;
    int fd = -1;
    explicit FarSide(const sim::WorldSimulatorConfig &c) : world(c) {}
    void exchange(double dt_s)
    {
        std::uint8_t buf[4096];
        for (;;) {
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n <= 0)
                break;
            world.stationTransmit(buf, static_cast<size_t>(n));
        }
        world.advance(dt_s);
        const auto out = world.stationReceive();
        size_t done = 0;
        while (done < out.size()) {
            const ssize_t n = ::write(fd, out.data() + done, out.size() - done);
            if (n <= 0)
                break;
            done += static_cast<size_t>(n);
        }
    }
};

RobotCommand forward(RobotId id, double vx)
{
    RobotCommand c;
    c.robot = id;
    c.vx_mps = vx;
    return c;
}

} // namespace

class TestXBeeSerialLink : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void stationToFirmwareAndBack()
    {
        Pty pty;
        QVERIFY(pty.open());
        sim::WorldSimulatorConfig config;
        FarSide far(config);
        far.fd = pty.master;
        const RobotId id{Team::Yellow, 4};
        far.world.addRobot(id, {0.0, 0.0}, 0.0);

        double simTime = 0.0;
        XBeeSerialLink::Options o;
        o.portName = pty.slavePath;
        o.baud = 230400;
        XBeeSerialLink link(o, [&] { return simTime; });
        QString error;
        QVERIFY2(link.start(&error), qPrintable(error));
        QVERIFY(link.isConnected());

        // 0.5 s of a 100 Hz control loop: command, let the bytes cross, step.
        std::vector<RobotTelemetry> telemetry;
        for (int cycle = 0; cycle < 50; ++cycle) {
            link.sendCommands({forward(id, 0.5)});
            for (int k = 0; k < 3; ++k) {
                QCoreApplication::processEvents();
                far.exchange(0.0);
            }
            far.exchange(0.01);
            simTime += 0.01;
            for (int k = 0; k < 3; ++k)
                QCoreApplication::processEvents();
            auto t = link.takeTelemetry();
            telemetry.insert(telemetry.end(), t.begin(), t.end());
        }
        QVERIFY2(telemetry.size() >= 30, qPrintable(QString::number(telemetry.size())));
        const RobotTelemetry &last = telemetry.back();
        QCOMPARE(last.robot, id);
        QVERIFY(!last.failsafe());                    // commands kept arriving
        QVERIFY(last.report.lastSequence >= 40);      // the firmware saw our sequence numbers
        QVERIFY(last.report.wheelSetpointDeciHz[0] != 0); // and drives its wheels
        QVERIFY(far.world.truth().robots.at(0).position_m.x() > 0.05); // the robot moved forward
        const auto q = link.linkQuality();
        QCOMPARE(q.size(), size_t(1));
        QCOMPARE(q[0].robot, id);
        QCOMPARE(q[0].commandsSent, std::uint64_t(50));
        QVERIFY(q[0].commandLoss() < 0.02);   // lossless simulated radio
        QVERIFY(q[0].telemetryLoss() < 0.1);
        QVERIFY(q[0].age_s(simTime) <= 0.02);
        QCOMPARE(link.codec().badFrames(), std::uint64_t(0));
    }

    void linkQualityEstimatesLoss()
    {
        // 20 % of packets lost each way: both estimates should land near 0.2.
        Pty pty;
        QVERIFY(pty.open());
        sim::WorldSimulatorConfig config;
        config.radio.lossProbability = 0.2;
        config.seed = 7;
        FarSide far(config);
        far.fd = pty.master;
        const RobotId id{Team::Blue, 1};
        far.world.addRobot(id, {0.0, 0.0}, 0.0);
        double simTime = 0.0;
        XBeeSerialLink::Options o;
        o.portName = pty.slavePath;
        XBeeSerialLink link(o, [&] { return simTime; });
        QVERIFY(link.start());
        for (int cycle = 0; cycle < 400; ++cycle) {
            link.sendCommands({forward(id, 0.0)});
            QCoreApplication::processEvents();
            far.exchange(0.0);
            far.exchange(0.01);
            simTime += 0.01;
            QCoreApplication::processEvents();
            QCoreApplication::processEvents();
            link.takeTelemetry();
        }
        const auto q = link.linkQuality().at(0);
        qInfo("command loss %.3f, telemetry loss %.3f (true 0.200 each) over %llu reports", q.commandLoss(),
              q.telemetryLoss(), static_cast<unsigned long long>(q.reports));
        QVERIFY(q.reports > 200);
        QVERIFY(std::abs(q.commandLoss() - 0.2) < 0.07);
        QVERIFY(std::abs(q.telemetryLoss() - 0.2) < 0.07);
    }

    void slowLineDropsCommandsInsteadOfQueueing()
    {
        // Nobody reads the far end: the kernel's buffer fills, then the port's.
        Pty pty;
        QVERIFY(pty.open());
        XBeeSerialLink::Options o;
        o.portName = pty.slavePath;
        o.maxBacklogBytes = 2048;
        XBeeSerialLink link(o);
        QVERIFY(link.start());
        std::vector<RobotCommand> team;
        for (int i = 0; i < 11; ++i)
            team.push_back(forward({Team::Blue, i}, 1.0));
        std::uint64_t sent = 0;
        qint64 maxBacklog = 0;
        for (int cycle = 0; cycle < 3000 && link.commandsDropped() == 0; ++cycle) {
            link.sendCommands(team);
            sent += team.size();
            QCoreApplication::processEvents();
            maxBacklog = std::max(maxBacklog, link.backlogBytes());
        }
        QVERIFY2(link.commandsDropped() > 0, "the line never filled up");
        for (int cycle = 0; cycle < 100; ++cycle) {
            link.sendCommands(team);
            QCoreApplication::processEvents();
            maxBacklog = std::max(maxBacklog, link.backlogBytes());
        }
        // Bounded: at most the limit plus one cycle of 11 frames (< 64 bytes each).
        QVERIFY2(maxBacklog <= o.maxBacklogBytes + 11 * 64, qPrintable(QString::number(maxBacklog)));
        // Nearly every later cycle is dropped; the kernel may still take a few
        // frames when the port flushes under load, so allow 10 %.
        QVERIFY2(link.commandsDropped() >= 90 * team.size(), qPrintable(QString::number(link.commandsDropped())));
    }

    void reconnectsAfterUnplug()
    {
        QTemporaryDir dir;
        const QString port = dir.filePath(QStringLiteral("xbee"));
        XBeeSerialLink::Options o;
        o.portName = port;
        o.reconnectMin_s = 0.02;
        o.reconnectMax_s = 0.1;
        XBeeSerialLink link(o);
        QSignalSpy connected(&link, &XBeeSerialLink::connectedChanged);
        QString error;
        QVERIFY(!link.start(&error)); // not plugged in yet: keeps trying
        QVERIFY2(error.contains(port), qPrintable(error));
        QVERIFY(link.currentBackoff_s() > 0.0);
        link.sendCommands({forward({Team::Blue, 0}, 1.0)}); // harmless while unplugged
        QCOMPARE(link.commandsDropped(), std::uint64_t(1));

        Pty first;
        QVERIFY(first.open());
        QVERIFY(QFile::link(first.slavePath, port));
        QTRY_VERIFY_WITH_TIMEOUT(link.isConnected(), 10000);
        QCOMPARE(link.reconnects(), std::uint64_t(1));

        // Unplug: the device goes away under the open port.
        first.close();
        QFile::remove(port);
        QTRY_VERIFY_WITH_TIMEOUT(!link.isConnected(), 10000);

        Pty second;
        QVERIFY(second.open());
        QVERIFY(QFile::link(second.slavePath, port));
        QTRY_VERIFY_WITH_TIMEOUT(link.isConnected(), 10000);
        QCOMPARE(link.reconnects(), std::uint64_t(2));
        // And it talks again: a command reaches the new line.
        link.sendCommands({forward({Team::Blue, 0}, 1.0)});
        QByteArray got;
        QTRY_VERIFY_WITH_TIMEOUT(([&] {
                                     char b[256];
                                     const ssize_t n = ::read(second.master, b, sizeof b);
                                     if (n > 0)
                                         got.append(b, static_cast<int>(n));
                                     return got.size() > 0 && got.at(0) == '\x7e';
                                 }()),
                                 5000);
        QVERIFY(connected.count() >= 3); // up, down, up
        link.stop();
        QVERIFY(!link.isConnected());
    }
};

QTEST_GUILESS_MAIN(TestXBeeSerialLink)
#include "tst_xbeeseriallink.moc"
