// ssl-station run on non-simulator sources: a match log written here with
// MatchLogWriter replayed on the wall clock, and bad source / sink specs.
#include "CliRun.h"

#include "net/MatchLogWriter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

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
