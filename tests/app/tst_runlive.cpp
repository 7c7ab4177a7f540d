// ssl-station run on non-simulator sources: a match log written here with
// MatchLogWriter replayed on the wall clock, the grSim sink's stop when run
// ends (read from a loopback socket), and bad source / sink specs.
#include "CliRun.h"

#include "net/MatchLogWriter.h"

#include "grSim_Packet.pb.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include <tuple>

using namespace ssl;
using ssl::app::CommandLine;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("run"), args);
}

// 2 s of 60 Hz vision: blue 3 standing at (0.5, 0.2) m, facing 90°, and the ball at (−1, 0).
QString writeLog(const QString &dir)
{
    const QString path = dir + QStringLiteral("/match.log");
    net::MatchLogWriter w;
    if (!w.open(path))
        return {};
    const std::int64_t t0 = 1'700'000'000'000'000'000;
    for (int n = 0; n < 120; ++n) {
        DetectionFrame f;
        f.frameNumber = static_cast<std::uint32_t>(n);
        f.captureTime_s = static_cast<double>(t0) * 1e-9 + n / 60.0;
        f.sentTime_s = f.captureTime_s + 0.002;
        RobotDetection r;
        r.robot = {Team::Blue, 3};
        r.position_m = {0.5, 0.2};
        r.orientation_rad = 1.5707963267948966;
        f.robots.push_back(r);
        BallDetection b;
        b.position_m = {-1.0, 0.0};
        f.balls.push_back(b);
        const FieldGeometry g = FieldGeometry::divisionB();
        if (!w.writeVision(t0 + static_cast<std::int64_t>(n) * 16'666'667, &f, n == 0 ? &g : nullptr))
            return {};
    }
    w.close();
    return path;
}
} // namespace

class TestRunLive : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void replaysALogOnTheWallClock()
    {
        QTemporaryDir dir;
        const QString log = writeLog(dir.path());
        QVERIFY(!log.isEmpty());
        const Run r = run({"--source", "log:" + log, "--duration", "0.4", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["source"].toString(), "log:" + log);
        const QJsonObject received = o["received"].toObject();
        QCOMPARE(received["log_frames"].toInt(), 120);
        QVERIFY(received["frames_used"].toInt() >= 1);
        // 119 frame intervals of 1/60 s.
        QVERIFY(std::abs(received["log_duration_s"].toDouble() - 119.0 / 60.0) < 1e-3);
        const QJsonArray robots = o["robots"].toArray();
        QCOMPARE(robots.size(), 1);
        const QJsonObject blue3 = robots[0].toObject();
        QCOMPARE(blue3["team"].toString(), QStringLiteral("blue"));
        QCOMPARE(blue3["id"].toInt(), 3);
        // Standing still at the logged place: the tracker on log time agrees.
        QVERIFY(std::abs(blue3["x_m"].toDouble() - 0.5) < 0.005);
        QVERIFY(std::abs(blue3["y_m"].toDouble() - 0.2) < 0.005);
        QVERIFY(std::abs(blue3["orientation_deg"].toDouble() - 90.0) < 0.5);
        QCOMPARE(o["sent"].toObject()["sink"].toString(), QStringLiteral("none"));
    }

    void reportsGoalsFromTheTrackerOnLiveSources()
    {
        // The log's blue 3 stands at (0.5, 0.2) and nothing is sent (sink
        // none): a goal 1 m ahead of it along x stays 1 m away, never reached,
        // no overshoot; a goal on its spot counts as reached at once.
        QTemporaryDir dir;
        const QString log = writeLog(dir.path());
        for (const auto &[goal, error, reached] : {std::tuple{QStringLiteral("blue3:1.5,0.2"), 1.0, false},
                                                    std::tuple{QStringLiteral("blue3:0.5,0.2"), 0.0, true}}) {
            const Run r = run({"--source", "log:" + log, "--goto", goal, "--duration", "0.5", "--json"});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            const QJsonObject blue3 = QJsonDocument::fromJson(r.out.toUtf8()).object()["robots"].toArray()[0].toObject();
            QVERIFY2(std::abs(blue3["error_m"].toDouble() - error) < 0.005, qPrintable(goal + ": " + QString::number(blue3["error_m"].toDouble())));
            QCOMPARE(blue3["overshoot_m"].toDouble(), 0.0);
            QVERIFY2(blue3["max_speed_mps"].toDouble() < 0.05, qPrintable(QString::number(blue3["max_speed_mps"].toDouble())));
            QCOMPARE(!blue3["time_to_reach_s"].isNull(), reached);
            QCOMPARE(blue3["goal"].toArray()[0].toDouble(), goal == QStringLiteral("blue3:1.5,0.2") ? 1.5 : 0.5);
        }
    }

    void grSimSinkStopsTheRobotsWhenRunEnds()
    {
        // A 2 s log drives blue 3 towards (1.5, 0.2) through the grSim sink for
        // 0.6 s (the log still running); grSim's port is a socket here.
        QTemporaryDir dir;
        const QString log = writeLog(dir.path());
        QUdpSocket grSim;
        QVERIFY(grSim.bind(QHostAddress(QHostAddress::LocalHost), 0));
        const QString sink = QStringLiteral("grsim:127.0.0.1:%1").arg(grSim.localPort());
        const Run r = run({"--source", "log:" + log, "--sink", sink, "--team", "blue", "--goto", "blue3:1.5,0.2",
                           "--duration", "0.6", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject sent = QJsonDocument::fromJson(r.out.toUtf8()).object()["sent"].toObject();
        QCOMPARE(sent["convention"].toString(), QStringLiteral("local velocities"));
        QVERIFY2(sent["sink"].toString().contains(QStringLiteral("blue only, local velocities")), qPrintable(sent["sink"].toString()));

        std::vector<grSim_Packet> packets;
        while (grSim.hasPendingDatagrams()) {
            QByteArray d(static_cast<int>(grSim.pendingDatagramSize()), '\0');
            grSim.readDatagram(d.data(), d.size());
            grSim_Packet p;
            QVERIFY(p.ParseFromArray(d.constData(), d.size()));
            packets.push_back(p);
        }
        QVERIFY2(packets.size() >= 2, qPrintable(QString::number(packets.size())));
        bool moved = false;
        for (size_t i = 0; i + 1 < packets.size(); ++i)
            for (const auto &c : packets[i].commands().robot_commands())
                moved = moved || c.veltangent() != 0.0f || c.velnormal() != 0.0f;
        QVERIFY(moved); // it was driving while run ran
        // The last packet, after run ended: blue 3 told to stand still.
        const grSim_Commands &last = packets.back().commands();
        QVERIFY(!last.isteamyellow());
        QCOMPARE(last.robot_commands_size(), 1);
        const grSim_Robot_Command &c = last.robot_commands(0);
        QCOMPARE(c.id(), 3u);
        QCOMPARE(c.veltangent(), 0.0f);
        QCOMPARE(c.velnormal(), 0.0f);
        QCOMPARE(c.velangular(), 0.0f);
        QCOMPARE(c.kickspeedx(), 0.0f);
        QCOMPARE(c.kickspeedz(), 0.0f);
        QVERIFY(!c.spinner());
    }

    void badTeamAndGoalsOfTheOtherTeam()
    {
        QTemporaryDir dir;
        const QString log = writeLog(dir.path());
        Run r = run({"--source", "log:" + log, "--team", "green", "--sink", "grsim", "--duration", "1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--team must be blue or yellow")), qPrintable(r.err));
        // The station plays one team: a goal for the other is refused, not sent.
        r = run({"--source", "log:" + log, "--team", "yellow", "--goto", "blue3:1,0", "--duration", "1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("blue3 is not ours")), qPrintable(r.err));
        r = run({"--source", "log:" + log, "--vision-stamps", "maybe", "--duration", "1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--vision-stamps must be convert or trust")), qPrintable(r.err));
    }

    void badSpecsExitWithTwo()
    {
        QTemporaryDir dir;
        const QString log = writeLog(dir.path());
        struct Case
        {
            QStringList args;
            QString message;
        };
        const std::vector<Case> cases{
            {{"--source", "webcam", "--duration", "1"}, "unknown source \"webcam\""},
            {{"--source", "camera:0", "--duration", "1"}, "calibration"},
            {{"--source", "log:/nonexistent/x.log", "--duration", "1"}, "/nonexistent/x.log"},
            {{"--source", "log:" + log, "--sink", "pigeon", "--duration", "1"}, "unknown sink \"pigeon\""},
            {{"--source", "log:" + log, "--sink", "simulator", "--duration", "1"}, "needs the simulator"},
            {{"--source", "log:" + log, "--referee", "bogus", "--duration", "1"}, "referee"},
            {{"--source", "sim", "--sink", "grsim", "--duration", "1"}, "simulator or none"},
        };
        for (const Case &c : cases) {
            const Run r = run(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + ": " + r.err));
            QVERIFY2(r.err.contains(c.message), qPrintable(r.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestRunLive)
#include "tst_runlive.moc"
