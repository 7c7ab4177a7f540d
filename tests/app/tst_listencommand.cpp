#include "CliRun.h"
#include "../common/LoopbackPort.h"

#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"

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
