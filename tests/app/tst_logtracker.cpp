// `ssl-station log FILE` on a log with tracker (type 5) records.
#include "CliRun.h"

#include "net/MatchLogWriter.h"

#include "ssl_vision_wrapper_tracked.pb.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace ssl::net;

namespace {
constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;

// Frame k: yellow 2 always; blue 5 from frame 5 on; the ball only in even frames.
QByteArray packet(int k, const char *uuid, const char *name)
{
    TrackerWrapperPacket p;
    p.set_uuid(uuid);
    p.set_source_name(name);
    TrackedFrame *f = p.mutable_tracked_frame();
    f->set_frame_number(static_cast<std::uint32_t>(k));
    f->set_timestamp(1700000000.0 + k * 0.01);
    auto addRobot = [&](std::uint32_t id, TeamColor team) {
        TrackedRobot *r = f->add_robots();
        r->mutable_robot_id()->set_id(id);
        r->mutable_robot_id()->set_team_color(team);
        r->mutable_pos()->set_x(0.5f);
        r->mutable_pos()->set_y(-0.5f);
        r->set_orientation(0.0f);
    };
    addRobot(2, TEAM_COLOR_YELLOW);
    if (k >= 5)
        addRobot(5, TEAM_COLOR_BLUE);
    if (k % 2 == 0) {
        TrackedBall *b = f->add_balls();
        b->mutable_pos()->set_x(1.0f);
        b->mutable_pos()->set_y(1.0f);
        b->mutable_pos()->set_z(0.0f);
    }
    const std::string s = p.SerializeAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}
} // namespace

class TestLogTracker : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void summarisesTrackerRecords()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("autoref.log"));
        {
            MatchLogWriter w;
            QVERIFY(w.open(path));
            for (int k = 0; k < 10; ++k)
                QVERIFY(w.write(kT0 + k * 10000000LL, MatchLogFormat::Tracker2020, packet(k, "u-tigers", "TIGERs")));
            for (int k = 0; k < 3; ++k)
                QVERIFY(w.write(kT0 + k * 10000000LL + 1, MatchLogFormat::Tracker2020, packet(k, "u-erforce", "ER-Force")));
            QVERIFY(w.write(kT0 + 200000000LL, MatchLogFormat::Tracker2020, QByteArray::fromHex("0a056162"))); // cut off
        }
        const CliRun r = runCommand("log", {path, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonObject t = o["tracker"].toObject();
        QCOMPARE(t["records"].toInt(), 14);
        QCOMPARE(t["decoded"].toInt(), 13);
        QCOMPARE(t["undecodable"].toInt(), 1);
        const QJsonArray sources = t["sources"].toArray();
        QCOMPARE(sources.size(), 2);
        QMap<QString, int> perSource;
        for (const QJsonValue &s : sources)
            perSource[s["source_name"].toString()] = s["records"].toInt();
        QCOMPARE(perSource["TIGERs"], 10);
        QCOMPARE(perSource["ER-Force"], 3);
        QCOMPARE(t["robots"].toArray().size(), 2); // yellow 2, blue 5
        QVERIFY(t["robots"].toArray().contains(QStringLiteral("blue 5")));
        QVERIFY(t["robots"].toArray().contains(QStringLiteral("yellow 2")));
        // Even frames: TIGERs 0,2,4,6,8 and ER-Force 0,2.
        QCOMPARE(t["frames_with_ball"].toInt(), 7);
        QCOMPARE(t["max_balls"].toInt(), 1);
        QCOMPARE(t["replayed"].toBool(), true);
        // No raw vision: the busiest tracker (TIGERs) is replayed.
        QCOMPARE(o["vision_frames"].toInt(), 10);
        QVERIFY(o["replay"].toString().contains(QStringLiteral("TIGERs")));

        const CliRun text = runCommand("log", {path});
        QCOMPARE(text.code, 0);
        QVERIFY2(text.out.contains(QStringLiteral("tracker records 14 (1 undecodable)")), qPrintable(text.out));
        QVERIFY(text.out.contains(QStringLiteral("no raw vision")));
    }
};

QTEST_MAIN(TestLogTracker)
#include "tst_logtracker.moc"
