// Tracker (type 5) records in match logs: decoding TrackerWrapperPacket,
// replaying a tracker-only log through LogPlayer, malformed payloads.
#include "net/LogPlayer.h"
#include "net/MatchLogWriter.h"
#include "net/SslVisionPublisher.h"
#include "net/TrackedConversion.h"

#include "ssl_vision_wrapper_tracked.pb.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace ssl;
using namespace ssl::net;

namespace {
constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL; // an arbitrary match start [ns]
constexpr std::int64_t kFrame_ns = 1000000000LL / 60;     // 60 Hz

QByteArray bytesOf(const ::google::protobuf::Message &m)
{
    const std::string s = m.SerializeAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}

QByteArray partialBytesOf(const ::google::protobuf::Message &m)
{
    const std::string s = m.SerializePartialAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}

// Tracker frame k of a little scene: the ball rolls along +x at 1.2 m/s from
// (0, 0.3), yellow 3 stands at (2, 1) facing 1.2 rad, blue 0 walks along -y
// at 0.6 m/s from (-1, 0) with visibility 0.5.
QByteArray trackerPacket(int k, const std::string &uuid = "uuid-1", const std::string &name = "TestTracker")
{
    TrackerWrapperPacket p;
    p.set_uuid(uuid);
    p.set_source_name(name);
    TrackedFrame *f = p.mutable_tracked_frame();
    f->set_frame_number(static_cast<std::uint32_t>(100 + k));
    f->set_timestamp(1700000000.0 + k / 60.0);
    TrackedBall *b = f->add_balls();
    b->mutable_pos()->set_x(static_cast<float>(1.2 * k / 60.0));
    b->mutable_pos()->set_y(0.3f);
    b->mutable_pos()->set_z(0.0f);
    TrackedRobot *y = f->add_robots();
    y->mutable_robot_id()->set_id(3);
    y->mutable_robot_id()->set_team_color(TEAM_COLOR_YELLOW);
    y->mutable_pos()->set_x(2.0f);
    y->mutable_pos()->set_y(1.0f);
    y->set_orientation(1.2f);
    TrackedRobot *bl = f->add_robots();
    bl->mutable_robot_id()->set_id(0);
    bl->mutable_robot_id()->set_team_color(TEAM_COLOR_BLUE);
    bl->mutable_pos()->set_x(-1.0f);
    bl->mutable_pos()->set_y(static_cast<float>(-0.6 * k / 60.0));
    bl->set_orientation(-1.5f);
    bl->set_visibility(0.5f);
    f->add_capabilities(CAPABILITY_DETECT_MULTIPLE_BALLS);
    return bytesOf(p);
}

// Protobuf wire format by hand: tag = field << 3 | wire type (0 varint,
// 1 64-bit, 2 length-delimited, 5 32-bit), little-endian fixed values.
QByteArray tag(int field, int wireType) { return QByteArray(1, static_cast<char>((field << 3) | wireType)); }
QByteArray varint(std::uint32_t v)
{
    QByteArray out;
    do {
        std::uint8_t b = v & 0x7f;
        v >>= 7;
        out.append(static_cast<char>(v ? (b | 0x80) : b));
    } while (v);
    return out;
}
QByteArray f32(int field, float v)
{
    char b[4];
    std::memcpy(b, &v, 4); // x86/ARM hosts are little-endian like the wire
    return tag(field, 5) + QByteArray(b, 4);
}
QByteArray f64(int field, double v)
{
    char b[8];
    std::memcpy(b, &v, 8);
    return tag(field, 1) + QByteArray(b, 8);
}
QByteArray len(int field, const QByteArray &body) { return tag(field, 2) + varint(std::uint32_t(body.size())) + body; }
QByteArray varintField(int field, std::uint32_t v) { return tag(field, 0) + varint(v); }

// TrackerWrapperPacket{uuid "abc", source_name "hand", tracked_frame{frame 42,
// t 12.5, ball (0.25, -0.75, 0.05) visibility 0.9, robot blue 7 at (1.5, -2) 0.5 rad
// visibility 0.75}}
QByteArray handBuilt()
{
    const QByteArray vec3 = f32(1, 0.25f) + f32(2, -0.75f) + f32(3, 0.05f);
    const QByteArray ball = len(1, vec3) + f32(3, 0.9f);
    const QByteArray robotId = varintField(1, 7) + varintField(2, 2); // TEAM_COLOR_BLUE = 2
    const QByteArray vec2 = f32(1, 1.5f) + f32(2, -2.0f);
    const QByteArray robot = len(1, robotId) + len(2, vec2) + f32(3, 0.5f) + f32(6, 0.75f);
    const QByteArray frame = varintField(1, 42) + f64(2, 12.5) + len(3, ball) + len(4, robot);
    return len(1, "abc") + len(2, "hand") + len(3, frame);
}

MatchLogRecord record(std::int64_t t_ns, std::int32_t type, const QByteArray &payload)
{
    MatchLogRecord r;
    r.receiveTime_ns = t_ns;
    r.type = type;
    r.payload = payload;
    return r;
}
} // namespace

class TestTrackedLog : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void generatedPacketDecodes()
    {
        TrackerWrapperPacket p;
        QString why;
        QVERIFY2(TrackedConversion::parse(trackerPacket(30), p, &why), qPrintable(why));
        QCOMPARE(p.source_name(), std::string("TestTracker"));
        DetectionFrame f;
        QVERIFY2(TrackedConversion::toDetectionFrame(p.tracked_frame(), f, &why), qPrintable(why));
        QCOMPARE(f.frameNumber, 130u);
        QCOMPARE(f.cameraId, TrackedConversion::kPseudoCameraId);
        QCOMPARE(f.captureTime_s, 1700000000.0 + 0.5);
        QCOMPARE(int(f.balls.size()), 1);
        // 1.2 m/s × 0.5 s = 0.6 m; metres on the wire, no mm conversion.
        QVERIFY(std::abs(f.balls[0].position_m.x() - 0.6) < 1e-6);
        QVERIFY(std::abs(f.balls[0].position_m.y() - 0.3) < 1e-6);
        QCOMPARE(f.balls[0].confidence, 1.0); // no visibility → 1
        QCOMPARE(int(f.robots.size()), 2);
        QCOMPARE(f.robots[0].robot, (ssl::RobotId{Team::Yellow, 3}));
        QVERIFY(std::abs(f.robots[0].position_m.x() - 2.0) < 1e-6);
        QVERIFY(std::abs(f.robots[0].orientation_rad - 1.2) < 1e-6);
        QCOMPARE(f.robots[1].robot, (ssl::RobotId{Team::Blue, 0}));
        QVERIFY(std::abs(f.robots[1].position_m.y() - (-0.3)) < 1e-6);
        QCOMPARE(f.robots[1].confidence, 0.5);
    }

    void handBuiltWireBytesDecode()
    {
        TrackerWrapperPacket p;
        QString why;
        QVERIFY2(TrackedConversion::parse(handBuilt(), p, &why), qPrintable(why));
        QCOMPARE(p.uuid(), std::string("abc"));
        QCOMPARE(p.source_name(), std::string("hand"));
        QVERIFY(p.has_tracked_frame());
        DetectionFrame f;
        QVERIFY2(TrackedConversion::toDetectionFrame(p.tracked_frame(), f, &why), qPrintable(why));
        QCOMPARE(f.frameNumber, 42u);
        QCOMPARE(f.captureTime_s, 12.5);
        QCOMPARE(int(f.balls.size()), 1);
        QCOMPARE(f.balls[0].position_m.x(), double(0.25f));
        QCOMPARE(f.balls[0].position_m.y(), double(-0.75f));
        QCOMPARE(f.balls[0].height_m, double(0.05f));
        QCOMPARE(f.balls[0].confidence, double(0.9f));
        QCOMPARE(int(f.robots.size()), 1);
        QCOMPARE(f.robots[0].robot, (ssl::RobotId{Team::Blue, 7}));
        QCOMPARE(f.robots[0].position_m.x(), 1.5);
        QCOMPARE(f.robots[0].position_m.y(), -2.0);
        QCOMPARE(f.robots[0].orientation_rad, 0.5);
        QCOMPARE(f.robots[0].confidence, 0.75);
        // And the generated encoder writes the same bytes for the same message.
        QCOMPARE(bytesOf(p), handBuilt());
    }

    void trackerOnlyLogReplays()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("tracker.log"));
        {
            MatchLogWriter w;
            QVERIFY(w.open(path));
            for (int k = 0; k < 60; ++k)
                QVERIFY(w.write(kT0 + k * kFrame_ns, MatchLogFormat::Tracker2020, trackerPacket(k)));
        }
        LogPlayer player;
        QString error;
        QVERIFY2(player.load(path, &error), qPrintable(error));
        QCOMPARE(player.visionFrames(), size_t(60));
        QCOMPARE(player.trackerRecords(), size_t(60));
        QCOMPARE(player.undecodable(), size_t(0));
        QVERIFY(player.replaysTracker());
        QCOMPARE(player.trackerSource(), QStringLiteral("TestTracker"));
        QVERIFY2(player.loadMessage().contains(QStringLiteral("no raw vision")), qPrintable(player.loadMessage()));
        // Half a second in: frames 0..30 (frame k received at k/60 s).
        player.play();
        player.advance(0.5 + 1e-6);
        const std::vector<DetectionFrame> out = player.takeDetections();
        QCOMPARE(int(out.size()), 31);
        for (int k = 0; k <= 30; ++k) {
            const DetectionFrame &f = out[size_t(k)];
            QCOMPARE(f.frameNumber, std::uint32_t(100 + k));
            QVERIFY(std::abs(f.sentTime_s - k / 60.0) < 1e-6); // player time
            QVERIFY(std::abs(f.balls.at(0).position_m.x() - 1.2 * k / 60.0) < 1e-6);
            QCOMPARE(f.robots.at(1).robot, (ssl::RobotId{Team::Blue, 0}));
            QVERIFY(std::abs(f.robots.at(1).position_m.y() - (-0.6 * k / 60.0)) < 1e-6);
        }
    }

    void rawVisionWinsOverTracker()
    {
        std::vector<MatchLogRecord> records;
        for (int k = 0; k < 10; ++k) {
            DetectionFrame f;
            f.frameNumber = std::uint32_t(k);
            BallDetection b;
            b.position_m = {-2.0, 0.0};
            f.balls.push_back(b);
            records.push_back(record(kT0 + k * kFrame_ns, MatchLogFormat::Tracker2020, trackerPacket(k)));
            records.push_back(record(kT0 + k * kFrame_ns + 1000, MatchLogFormat::Vision2014,
                                     SslVisionPublisher::encode(&f, nullptr)));
        }
        LogPlayer player(records);
        QCOMPARE(player.visionFrames(), size_t(10));
        QVERIFY(!player.replaysTracker());
        QCOMPARE(player.trackerRecords(), size_t(10));
        QVERIFY2(player.loadMessage().contains(QStringLiteral("not replayed")), qPrintable(player.loadMessage()));
        QVERIFY(player.stepForward());
        QCOMPARE(player.takeDetections().at(0).balls.at(0).position_m.x(), -2.0);
    }

    void busiestTrackerIsReplayed()
    {
        std::vector<MatchLogRecord> records;
        for (int k = 0; k < 10; ++k)
            records.push_back(record(kT0 + k * kFrame_ns, MatchLogFormat::Tracker2020, trackerPacket(k, "a", "A")));
        for (int k = 0; k < 4; ++k)
            records.push_back(record(kT0 + k * kFrame_ns + 5, MatchLogFormat::Tracker2020, trackerPacket(k, "b", "B")));
        LogPlayer player(records);
        QCOMPARE(player.trackerSource(), QStringLiteral("A"));
        QCOMPARE(player.visionFrames(), size_t(10));
        QVERIFY(player.loadMessage().contains(QStringLiteral("1 other")));
    }

    void malformedPayloadsAreCountedNotFatal()
    {
        const QByteArray good = trackerPacket(1);
        TrackerWrapperPacket noUuid;
        QVERIFY(noUuid.ParseFromString(good.toStdString()));
        noUuid.clear_uuid();
        TrackerWrapperPacket badId;
        QVERIFY(badId.ParseFromString(good.toStdString()));
        badId.mutable_tracked_frame()->mutable_robots(0)->mutable_robot_id()->set_id(20);
        TrackerWrapperPacket nan;
        QVERIFY(nan.ParseFromString(good.toStdString()));
        nan.mutable_tracked_frame()->mutable_balls(0)->mutable_pos()->set_x(std::nanf(""));
        TrackerWrapperPacket noTeam;
        QVERIFY(noTeam.ParseFromString(good.toStdString()));
        noTeam.mutable_tracked_frame()->mutable_robots(1)->mutable_robot_id()->set_team_color(TEAM_COLOR_UNKNOWN);
        const std::vector<QByteArray> bad = {
            QByteArray("\xff\xff\xff\xff garbage", 13),  // not protobuf
            good.left(good.size() / 2),                  // cut off
            partialBytesOf(noUuid),                      // required uuid missing
            bytesOf(badId),                              // robot id 20
            bytesOf(nan),                                // NaN position
            bytesOf(noTeam),                             // no team colour
            QByteArray(),                                // empty: lacks uuid
        };
        std::vector<MatchLogRecord> records;
        std::int64_t t = kT0;
        records.push_back(record(t, MatchLogFormat::Tracker2020, good));
        for (const QByteArray &b : bad)
            records.push_back(record(t += kFrame_ns, MatchLogFormat::Tracker2020, b));
        records.push_back(record(t += kFrame_ns, MatchLogFormat::Tracker2020, trackerPacket(2)));
        LogPlayer player(records);
        QCOMPARE(player.undecodable(), bad.size());
        QCOMPARE(player.visionFrames(), size_t(2));
        // Parsed packets whose frame is unusable still count as tracker records.
        QCOMPARE(player.trackerRecords(), size_t(2 + 3));
    }
};

QTEST_GUILESS_MAIN(TestTrackedLog)
#include "tst_trackedlog.moc"
