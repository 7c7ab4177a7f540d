#include "CliRun.h"
#include "../common/LoopbackPort.h"

#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"

#include <QBuffer>
#include <QRegularExpression>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>
#include <QUdpSocket>
#include <QtTest>

using ssl::app::CommandLine;
using namespace ssl;
using namespace ssl::net;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("listen"), args);
}

} // namespace

class TestListenCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void reportsWhatArrives()
    {
        const quint16 vp = freeLoopbackPort(), rp = freeLoopbackPort();
        QUdpSocket sender;
        QTimer::singleShot(100, [&] {
            DetectionFrame f;
            RobotDetection r;
            f.robots = {r, r};
            for (int k = 0; k < 4; ++k) {
                f.cameraId = k % 2;
                f.captureTime_s = k;
                const FieldGeometry g = FieldGeometry::divisionA();
                sender.writeDatagram(SslVisionPublisher::encode(&f, k == 0 ? &g : nullptr),
                                     QHostAddress(QHostAddress::LocalHost), vp);
            }
            sender.writeDatagram(QByteArray("junk"), QHostAddress(QHostAddress::LocalHost), vp);
            RefereeState s;
            s.command = RefereeState::Command::ForceStart;
            s.blue.score = 3;
            sender.writeDatagram(RefereeConversion::serialize(s), QHostAddress(QHostAddress::LocalHost), rp);
        });
        const Run r = run({"--vision", QStringLiteral("127.0.0.1:%1").arg(vp), "--referee",
                           QStringLiteral("127.0.0.1:%1").arg(rp), "--duration", "1", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonObject v = o["vision"].toObject();
        QCOMPARE(v["frames"].toInt(), 4);
        QCOMPARE(v["frames_per_camera"].toObject()["1"].toInt(), 2);
        QCOMPARE(v["robot_detections"].toInt(), 8);
        QCOMPARE(v["field_length_m"].toDouble(), 12.0);
        QCOMPARE(v["stats"].toObject()["malformed"].toInt(), 1);
        const QJsonObject ref = o["referee"].toObject();
        QCOMPARE(ref["command"].toString(), QStringLiteral("FORCE_START"));
        QCOMPARE(ref["score_blue"].toInt(), 3);
    }

    void textOutputIsUtf8WithClocks()
    {
        // One geometry packet and 30 frames from a "grSim": t_capture in
        // seconds since its start, so ~56 years behind our (Unix) clock.
        const quint16 vp = freeLoopbackPort();
        QUdpSocket sender;
        QTimer::singleShot(100, [&] {
            for (int k = 0; k < 30; ++k) {
                DetectionFrame f;
                f.cameraId = 0;
                f.captureTime_s = 10.0 + k / 60.0;
                f.sentTime_s = f.captureTime_s + 0.001;
                const FieldGeometry g = FieldGeometry::divisionA();
                sender.writeDatagram(SslVisionPublisher::encode(&f, k == 0 ? &g : nullptr),
                                     QHostAddress(QHostAddress::LocalHost), vp);
            }
        });
        const Run r = run({"--vision", QStringLiteral("127.0.0.1:%1").arg(vp), "--no-referee", "--duration", "1"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains(QStringLiteral("field 12 \u00d7 9 m")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("camera 0 clock: offset \u22125\\d\\.\\d years \\(absurd"))),
                 qPrintable(r.out));

        // The streams main() writes through encode × as UTF-8 (0xC3 0x97), whatever the locale.
        QByteArray bytes;
        QBuffer buffer(&bytes);
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        QTextStream out(&buffer);
        CommandLine::useUtf8(out);
        out << QStringLiteral("12 \u00d7 9 m");
        out.flush();
        QCOMPARE(bytes, QByteArray("12 \xc3\x97 9 m"));
    }

    void helpNamesGrSimsVisionAddress()
    {
        const Run r = run({"--help"});
        QCOMPARE(r.code, 0);
        const QString help = r.out.simplified(); // the help text wraps lines
        QVERIFY2(help.contains(QStringLiteral("grSim: 224.5.23.2:10020")), qPrintable(r.out));
        QVERIFY(!help.contains(QStringLiteral("224.5.23.3")));
    }

    void takesRunsSourceSpelling()
    {
        // `listen --source ssl-vision:ADDR:PORT` as `run --source` spells it (what a user copies).
        const quint16 vp = freeLoopbackPort();
        QUdpSocket sender;
        QTimer::singleShot(100, [&] {
            for (int k = 0; k < 3; ++k) {
                DetectionFrame f;
                f.cameraId = 2;
                f.captureTime_s = 5.0 + k / 60.0;
                sender.writeDatagram(SslVisionPublisher::encode(&f, nullptr), QHostAddress(QHostAddress::LocalHost), vp);
            }
        });
        const Run r = run({"--source", QStringLiteral("ssl-vision:127.0.0.1:%1").arg(vp), "--no-referee", "--duration", "0.6",
                           "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject v = QJsonDocument::fromJson(r.out.toUtf8()).object()["vision"].toObject();
        QCOMPARE(v["address"].toString(), QStringLiteral("127.0.0.1:%1").arg(vp));
        QCOMPARE(v["frames_per_camera"].toObject()["2"].toInt(), 3);
        QCOMPARE(run({"--source", "log:x.log", "--no-referee"}).code, 2);
        QCOMPARE(run({"--source", "ssl-vision:127.0.0.1:1", "--vision", "127.0.0.1:2", "--no-referee"}).code, 2);
    }

    void badUsage()
    {
        // All of these fail before any socket is opened (no multicast join in tests).
        QCOMPARE(run({"--vision", "fieldpc:10006"}).code, 2);
        QCOMPARE(run({"--no-vision", "--no-referee"}).code, 2);
        QCOMPARE(run({"--duration", "-1"}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestListenCommand)
#include "tst_listencommand.moc"
