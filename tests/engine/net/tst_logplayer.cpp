#include "net/LogPlayer.h"
#include "net/MatchLogWriter.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;
using namespace ssl::net;

namespace {
constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL; // an arbitrary match start [ns]

// 2 s of one camera at 60 Hz (frame k at k/60 s, its number k, capture 5 ms
// before receipt), and the referee at 10 Hz: HALT until 0.4 s, STOP from 0.5 s,
// FORCE_START from 1.2 s.
QString writeMatch(const QString &path)
{
    MatchLogWriter w;
    if (!w.open(path))
        return {};
    for (int k = 0; k <= 120; ++k) {
        DetectionFrame f;
        f.frameNumber = static_cast<std::uint32_t>(k);
        f.cameraId = 0;
        f.sentTime_s = 1000.0 + k / 60.0;
        f.captureTime_s = f.sentTime_s - 0.005;
        BallDetection b;
        b.position_m = {0.01 * k, 0.0};
        f.balls.push_back(b);
        const FieldGeometry g = FieldGeometry::divisionA();
        w.writeVision(kT0 + (k * 1000000000LL) / 60, &f, k == 0 ? &g : nullptr);
    }
    for (int i = 0; i < 20; ++i) {
        RefereeState s;
        const double t = i / 10.0;
        s.command = t < 0.45 ? RefereeState::Command::Halt
                  : t < 1.15 ? RefereeState::Command::Stop : RefereeState::Command::ForceStart;
        s.commandCounter = t < 0.45 ? 1u : t < 1.15 ? 2u : 3u;
        s.packetTime_s = 1000.0 + t;
        w.writeReferee(kT0 + i * 100000000LL, s);
    }
    return path;
}
} // namespace

class TestLogPlayer : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    LogPlayer m_player;

private Q_SLOTS:
    void initTestCase()
    {
        const QString p = writeMatch(m_dir.filePath(QStringLiteral("match.log")));
        QVERIFY(!p.isEmpty());
        QString error;
        QVERIFY2(m_player.load(p, &error), qPrintable(error));
        QVERIFY(!m_player.truncated());
    }

    void indexesTheLog()
    {
        QCOMPARE(m_player.visionFrames(), size_t(121));
        QCOMPARE(m_player.duration_s(), 2.0); // last frame at 120/60 s
        const auto &events = m_player.refereeEvents();
        QCOMPARE(events.size(), size_t(3));
        QCOMPARE(events[0].time_s, 0.0);
        QCOMPARE(events[1].time_s, 0.5);
        QVERIFY(std::abs(events[2].time_s - 1.2) < 1e-9);
        QCOMPARE(events[1].state.command, RefereeState::Command::Stop);
        QVERIFY(events[1].label.contains(QStringLiteral("STOP")));
        QCOMPARE(m_player.geometryAt(1.0)->length_m, 12.0);
        QCOMPARE(m_player.undecodable(), size_t(0));
    }

    void playsOnVirtualTimeAtSpeed()
    {
        m_player.seek(0.0);
        m_player.takeDetections();
        const auto current = m_player.takeRefereeStates(); // the state in force at 0 s, at once
        QCOMPARE(current.size(), size_t(1));
        QVERIFY(current[0].isHalt());
        m_player.advance(1.0); // paused: nothing moves
        QCOMPARE(m_player.position_s(), 0.0);
        QVERIFY(m_player.takeDetections().empty());
        m_player.setSpeed(2.0);
        m_player.play();
        m_player.advance(0.25); // 0.5 s of log: frames 0..30
        QCOMPARE(m_player.position_s(), 0.5);
        auto frames = m_player.takeDetections();
        QCOMPARE(frames.size(), size_t(31));
        QCOMPARE(frames.front().frameNumber, 0u);
        QCOMPARE(frames.back().frameNumber, 30u);
        // Player time: received at 30/60 = 0.5 s, captured 5 ms before.
        QCOMPARE(frames.back().sentTime_s, 0.5);
        QVERIFY(std::abs(frames.back().captureTime_s - 0.495) < 1e-9);
        QCOMPARE(frames.back().balls.at(0).position_m.x(), 0.30);
        const auto referee = m_player.takeRefereeStates(); // 0.1 … 0.5 s: 5 packets
        QCOMPARE(referee.size(), size_t(5));
        QVERIFY(referee.back().isStop());
        QVERIFY(m_player.refereeAt(0.45)->isHalt());
        // To the end: stops there.
        m_player.advance(10.0);
        QVERIFY(m_player.atEnd());
        QVERIFY(!m_player.playing());
        QCOMPARE(m_player.takeDetections().size(), size_t(90)); // frames 31..120
    }

    void stepsAndSeeks()
    {
        m_player.seek(1.0); // frame 60 is at exactly 1.0 s
        QVERIFY(m_player.takeDetections().empty());
        const auto atSeek = m_player.takeRefereeStates();
        QCOMPARE(atSeek.size(), size_t(1));
        QVERIFY(atSeek[0].isStop());
        QVERIFY(m_player.stepForward());
        auto f = m_player.takeDetections();
        QCOMPARE(f.size(), size_t(1));
        QCOMPARE(f[0].frameNumber, 60u);
        QVERIFY(m_player.stepForward());
        QCOMPARE(m_player.takeDetections().at(0).frameNumber, 61u);
        QVERIFY(m_player.stepBackward());
        QCOMPARE(m_player.takeDetections().at(0).frameNumber, 60u);
        QVERIFY(m_player.seekToRefereeEvent(2));
        QVERIFY(std::abs(m_player.position_s() - 1.2) < 1e-9);
        QCOMPARE(m_player.takeRefereeStates().at(0).command, RefereeState::Command::ForceStart);
        QVERIFY(!m_player.seekToRefereeEvent(3));
        m_player.seek(5.0);
        QCOMPARE(m_player.position_s(), 2.0);
        QVERIFY(m_player.stepForward() == false || m_player.takeDetections().size() == 1);
        m_player.seek(0.0);
        QVERIFY(!m_player.stepBackward()); // nothing before the first frame
        m_player.setSpeed(1000.0);
        QCOMPARE(m_player.speed(), 100.0);
    }

    void emptyAndBrokenInputs()
    {
        LogPlayer p;
        QCOMPARE(p.duration_s(), 0.0);
        p.play();
        p.advance(1.0);
        QVERIFY(p.takeDetections().empty());
        QVERIFY(!p.stepForward());
        std::vector<MatchLogRecord> junk{{0, MatchLogFormat::Vision2014, QByteArray("\xff\xff", 2)},
                                         {1000000000, MatchLogFormat::Referee2013, QByteArray("x")},
                                         {2000000000, 12345, QByteArray("ignored")}};
        LogPlayer q(junk);
        QCOMPARE(q.undecodable(), size_t(2));
        QCOMPARE(q.duration_s(), 2.0);
        QString error;
        QVERIFY(!p.load(m_dir.filePath(QStringLiteral("nope.log")), &error));
        QVERIFY(error.contains(QStringLiteral("nope.log")));
    }
};

QTEST_GUILESS_MAIN(TestLogPlayer)
#include "tst_logplayer.moc"
