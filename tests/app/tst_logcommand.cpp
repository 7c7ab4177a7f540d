#include "CliRun.h"
#include "../common/LoopbackPort.h"

#include "net/MatchLogWriter.h"
#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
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
    return runCommand(QStringLiteral("log"), args);
}

} // namespace

class TestLogCommand : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void summarisesALog()
    {
        const QString path = m_dir.filePath(QStringLiteral("match.log"));
        {
            MatchLogWriter w;
            QVERIFY(w.open(path));
            const std::int64_t t0 = 1000000000000LL;
            DetectionFrame f;
            for (int k = 0; k < 10; ++k) {
                f.cameraId = k % 2;
                w.writeVision(t0 + k * 100000000LL, &f); // 10 frames over 0.9 s, cameras 0 and 1
            }
            RefereeState s;
            s.command = RefereeState::Command::Stop;
            s.commandCounter = 1;
            w.writeReferee(t0 + 200000000LL, s);
            s.command = RefereeState::Command::NormalStart;
            s.commandCounter = 2;
            s.yellow.score = 1;
            w.writeReferee(t0 + 1500000000LL, s); // last record at 1.5 s
            RobotCommand c;
            w.writeCommand(t0 + 300000000LL, c, 1);
        }
        Run r = run({path, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["records"].toInt(), 13);
        QCOMPARE(o["duration_s"].toDouble(), 1.5);
        QCOMPARE(o["truncated"].toBool(), false);
        QCOMPARE(o["types"].toObject()["vision2014"].toInt(), 10);
        QCOMPARE(o["types"].toObject()["referee2013"].toInt(), 2);
        QCOMPARE(o["types"].toObject()["station-command"].toInt(), 1);
        QCOMPARE(o["cameras"].toArray().size(), 2);
        const QJsonArray ev = o["referee_events"].toArray();
        QCOMPARE(ev.size(), 2);
        QCOMPARE(ev[0].toObject()["command"].toString(), QStringLiteral("STOP"));
        QCOMPARE(ev[0].toObject()["time_s"].toDouble(), 0.2);
        QCOMPARE(ev[1].toObject()["command"].toString(), QStringLiteral("NORMAL_START"));
        QCOMPARE(ev[1].toObject()["score_yellow"].toInt(), 1);

        // Cut the file inside the last record: still summarised, and says so.
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.resize(file.size() - 3));
        file.close();
        r = run({path});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains(QStringLiteral("TRUNCATED")), qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("12 records")));
    }

    void badUsage()
    {
        QCOMPARE(run({}).code, 2);
        const Run missing = run({m_dir.filePath(QStringLiteral("none.log"))});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.err.contains(QStringLiteral("none.log")));
        QCOMPARE(run({"record", "--output", m_dir.filePath(QStringLiteral("x.log"))}).code, 2);
        const Run badAddr = run({"record", "--vision", "nowhere", "--output", m_dir.filePath(QStringLiteral("x.log"))});
        QCOMPARE(badAddr.code, 2);
        QVERIFY(badAddr.err.contains(QStringLiteral("nowhere")));
        QVERIFY(run({"--help"}).out.contains(QStringLiteral("record")));
    }

    void recordsWhatArrivesOnLoopback()
    {
        const quint16 visionPort = freeLoopbackPort();
        const quint16 refereePort = freeLoopbackPort();
        const QString path = m_dir.filePath(QStringLiteral("recorded.log"));
        DetectionFrame f;
        f.frameNumber = 5;
        const QByteArray vision = SslVisionPublisher::encode(&f, nullptr);
        RefereeState s;
        s.command = RefereeState::Command::Halt;
        const QByteArray referee = RefereeConversion::serialize(s);
        QUdpSocket sender;
        // Sent from inside the recorder's event loop, once it listens.
        QTimer::singleShot(200, [&] {
            sender.writeDatagram(vision, QHostAddress(QHostAddress::LocalHost), visionPort);
            sender.writeDatagram(referee, QHostAddress(QHostAddress::LocalHost), refereePort);
            sender.writeDatagram(vision, QHostAddress(QHostAddress::LocalHost), visionPort);
        });
        const Run r = run({"record", "--vision", QStringLiteral("127.0.0.1:%1").arg(visionPort), "--referee",
                           QStringLiteral("127.0.0.1:%1").arg(refereePort), "--output", path, "--records", "3",
                           "--duration", "20", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["records"].toInt(), 3);
        QCOMPARE(o["vision"].toInt(), 2);
        QCOMPARE(o["referee"].toInt(), 1);
        const Run summary = run({path, "--json"});
        const QJsonObject so = QJsonDocument::fromJson(summary.out.toUtf8()).object();
        QCOMPARE(so["types"].toObject()["vision2014"].toInt(), 2);
        QCOMPARE(so["referee_events"].toArray().at(0).toObject()["command"].toString(), QStringLiteral("HALT"));
    }
};

QTEST_GUILESS_MAIN(TestLogCommand)
#include "tst_logcommand.moc"
