// ssl-station field-emulator in-process: 180 vision packets of the thesis test bed
// publishing SSL-Vision to 127.0.0.1 (received here by the station's own
// SslVisionReceiver) while an XBeeSerialLink opened on the --radio-link name
// drives blue 0 forward through the pty; and bad input.
#include "CliRun.h"
#include "../common/LoopbackPort.h"

#include "net/SslVisionReceiver.h"
#include "net/XBeeSerialLink.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTimer>
#include <QUdpSocket>
#include <QtTest>

#include <cmath>

using namespace ssl;

class TestFieldEmulatorCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void publishesVisionAndServesTheRadio()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("xbee"));
        net::SslVisionReceiver::Options vo;
        vo.endpoint = {QHostAddress(QHostAddress::LocalHost), freeLoopbackPort(), {}};
        net::SslVisionReceiver vision(vo);
        QString error;
        QVERIFY2(vision.open(&error), qPrintable(error));

        // The station's side of the serial line, started as soon as the link appears.
        net::XBeeSerialLink::Options lo;
        lo.portName = link;
        net::XBeeSerialLink radio(lo);
        std::vector<RobotTelemetry> telemetry;
        QTimer station;
        connect(&station, &QTimer::timeout, this, [&] {
            if (!radio.isConnected() && QFileInfo(link).isSymLink())
                radio.start();
            RobotCommand c;
            c.robot = {Team::Blue, 0};
            c.vx_mps = 0.4; // forward, robot frame; blue 0 faces +x
            radio.sendCommands({c});
            for (const auto &t : radio.takeTelemetry())
                telemetry.push_back(t);
        });
        station.start(10);

        // Count-based: the emulator stops after kFrames packets (3 s of its
        // world), --duration only bounds a stuck run, so a loaded machine
        // changes how long this takes, not what it sees.
        constexpr int kFrames = 180;
        const CliRun r = runCommand(QStringLiteral("field-emulator"),
                                    {"--scenario", "thesis-testbed", "--vision", vo.endpoint.toString(), "--frames",
                                     QString::number(kFrames), "--duration", "120", "--radio-link", link});
        station.stop();
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("XBee serial port /dev/\\S+ \\(link ") +
                                                   QRegularExpression::escape(link))),
                 qPrintable(r.out));
        const QString hint = QStringLiteral("ssl-station run --source ssl-vision:127.0.0.1:%1 --sink radio:%2")
                                 .arg(vo.endpoint.port)
                                 .arg(link);
        QVERIFY2(r.out.contains(hint), qPrintable(r.out));
        QVERIFY(!QFileInfo(link).isSymLink()); // removed on the way out

        // Vision: kFrames packets sent (at most), both robots, the thesis field's geometry.
        QVERIFY2(r.out.contains(QStringLiteral(": %1 vision packets (0 failed)").arg(kFrames)), qPrintable(r.out));
        const auto frames = vision.takeDetections();
        // Loopback UDP may drop a few under load; none arrive beyond the limit.
        QVERIFY2(frames.size() >= size_t(kFrames / 2) && frames.size() <= size_t(kFrames), qPrintable(QString::number(frames.size())));
        QCOMPARE(frames.front().robots.size(), size_t(2));
        QVERIFY(vision.geometry());
        QCOMPARE(vision.geometry()->length_m, 6.05);
        QCOMPARE(vision.geometry()->width_m, 4.05);
        QCOMPARE(vision.stats().rejected(), std::uint64_t(0));

        // Radio: the firmware answered and blue 0 drove forward from x = −1.
        QVERIFY2(telemetry.size() >= 20, qPrintable(QString::number(telemetry.size())));
        const RobotTelemetry *last0 = nullptr; // blue 1 gets no commands and stays in its failsafe
        for (const auto &t : telemetry)
            if (t.robot == RobotId{Team::Blue, 0})
                last0 = &t;
        QVERIFY(last0);
        QVERIFY(!last0->failsafe());
        const QRegularExpression blue0(QStringLiteral("blue0 at \\(([-0-9.]+), ([-0-9.]+)\\) m"));
        const auto m = blue0.match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY2(m.captured(1).toDouble() > -0.9, qPrintable(r.out));
        QVERIFY2(std::abs(m.captured(2).toDouble() + 0.5) < 0.1, qPrintable(r.out));
    }

    void badInput()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("not-a-link"));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep me");
        }
        const QString vision = QStringLiteral("127.0.0.1:%1").arg(freeLoopbackPort());
        struct Case
        {
            QStringList args;
            int code;
            QString message;
        };
        const std::vector<Case> cases{
            {{"--duration", "1"}, 2, "--vision ADDR:PORT is required"},
            {{"--vision", "nowhere", "--duration", "1"}, 2, "--vision"},
            {{"--vision", ":10006", "--duration", "1"}, 2, "needs an address"},
            {{"--vision", vision, "--duration", "-1"}, 2, "--duration"},
            {{"--vision", vision, "--duration", "1", "--radio-loss", "2"}, 2, "--radio-loss"},
            {{"--vision", vision, "--duration", "1", "--frame-rate", "0"}, 2, "--frame-rate"},
            {{"--vision", vision, "--duration", "1", "--clock", "gps"}, 2, "--clock \"gps\": unix, since-start[,drift:PPM] or offset"},
            {{"--vision", vision, "--duration", "1", "--clock", "since-start,drift:x"}, 2, "since-start[,drift:PPM]"},
            {{"--vision", vision, "--duration", "1", "--clock", "since-start,offset:3"}, 2, "since-start[,drift:PPM]"},
            {{"--vision", vision, "--duration", "1", "--clock", "offset:abc"}, 2, "offset:S needs seconds"},
            {{"--vision", vision, "--duration", "1", "--clock", "offset:1,drift:x"}, 2, "drift:PPM"},
            {{"--vision", vision, "--frames", "0"}, 2, "--frames"},
            {{"--vision", vision, "--scenario", "no-such-scenario"}, 1, "no-such-scenario"},
            {{"--vision", vision, "--duration", "1", "--radio-link", file}, 1, "not a symbolic link"},
            {{"--vision", vision, "--duration", "1", "--radio-link", dir.filePath("missing/xbee")}, 1, "missing/xbee"},
        };
        for (const Case &c : cases) {
            const CliRun r = runCommand(QStringLiteral("field-emulator"), c.args);
            QVERIFY2(r.code == c.code, qPrintable(c.args.join(' ') + ": " + QString::number(r.code) + " " + r.err));
            QVERIFY2(r.err.contains(c.message), qPrintable(c.args.join(' ') + ": " + r.err));
        }
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep me")); // not replaced
    }
};

QTEST_GUILESS_MAIN(TestFieldEmulatorCommand)
#include "tst_fieldemulatorcommand.moc"
