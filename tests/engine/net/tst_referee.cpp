#include "net/GrSimSink.h"
#include "net/RefereeCommandFilter.h"
#include "net/RefereeConversion.h"
#include "net/RefereeReceiver.h"

#include "grSim_Packet.pb.h"
#include "ssl_gc_referee_message.pb.h"

#include <QSignalSpy>
#include <QUdpSocket>
#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::net;

namespace {
Referee message(Referee::Command command, std::uint32_t counter, std::uint64_t packetUs)
{
    Referee r;
    r.set_packet_timestamp(packetUs);
    r.set_stage(Referee::NORMAL_SECOND_HALF);
    r.set_stage_time_left(-2500000); // 2.5 s of overtime
    r.set_command(command);
    r.set_command_counter(counter);
    r.set_command_timestamp(packetUs - 1000);
    for (Referee::TeamInfo *t : {r.mutable_yellow(), r.mutable_blue()}) {
        t->set_name(t == r.mutable_yellow() ? "Yellows" : "Blues");
        t->set_score(t == r.mutable_yellow() ? 2 : 1);
        t->set_red_cards(0);
        t->set_yellow_cards(1);
        t->add_yellow_card_times(90000000); // 90 s left
        t->set_timeouts(4);
        t->set_timeout_time(300000000);
        t->set_goalkeeper(0);
    }
    r.mutable_designated_position()->set_x(1000.0f);
    r.mutable_designated_position()->set_y(-500.0f);
    return r;
}

QByteArray bytesOf(const Referee &r)
{
    const std::string s = r.SerializeAsString();
    return QByteArray(s.data(), static_cast<int>(s.size()));
}
} // namespace

class TestReferee : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void convertsToSiUnits()
    {
        const RefereeState s = RefereeConversion::fromProto(message(Referee::STOP, 3, 1700000000123456ull));
        QCOMPARE(s.command, RefereeState::Command::Stop);
        QCOMPARE(s.stage, RefereeState::Stage::NormalSecondHalf);
        QCOMPARE(*s.stageTimeLeft_s, -2.5);
        QCOMPARE(s.packetTime_s, 1700000000.123456);
        QCOMPARE(s.yellow.name, QStringLiteral("Yellows"));
        QCOMPARE(s.yellow.score, 2);
        QCOMPARE(s.blue.score, 1);
        QCOMPARE(s.blue.yellowCardTimesLeft_s.at(0), 90.0);
        QCOMPARE(s.blue.timeoutTimeLeft_s, 300.0);
        QCOMPARE(s.designatedPosition_m->x(), 1.0);
        QCOMPARE(s.designatedPosition_m->y(), -0.5);
        QCOMPARE(RefereeState::commandName(s.command), QStringLiteral("STOP"));
        QCOMPARE(RefereeState::stageName(s.stage), QStringLiteral("NORMAL_SECOND_HALF"));
        QCOMPARE(RefereeState::commandName(RefereeState::Command::BallPlacementBlue), QStringLiteral("BALL_PLACEMENT_BLUE"));
        QCOMPARE(s.maxSpeed_mps(), 1.5);
        QCOMPARE(s.minBallDistance_m(), 0.5);
        // Round trip through our serializer.
        RefereeState back;
        QVERIFY(RefereeConversion::parse(RefereeConversion::serialize(s), back));
        QCOMPARE(back.commandCounter, 3u);
        QCOMPARE(back.blue.yellowCardTimesLeft_s.at(0), 90.0);
        QCOMPARE(*back.stageTimeLeft_s, -2.5);
    }

    void haltOverLoopbackStopsEveryRobotInTheSameCycle()
    {
        RefereeReceiver::Options o;
        o.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}};
        RefereeReceiver rx(o);
        QVERIFY(rx.open());
        QSignalSpy halts(&rx, &RefereeReceiver::haltRequested);
        QSignalSpy changes(&rx, &RefereeReceiver::commandChanged);
        QUdpSocket gc;
        gc.writeDatagram(bytesOf(message(Referee::NORMAL_START, 1, 1000000)), QHostAddress(QHostAddress::LocalHost), rx.localPort());
        gc.writeDatagram(bytesOf(message(Referee::NORMAL_START, 1, 1100000)), QHostAddress(QHostAddress::LocalHost), rx.localPort());
        gc.writeDatagram(bytesOf(message(Referee::HALT, 2, 1200000)), QHostAddress(QHostAddress::LocalHost), rx.localPort());
        QTRY_COMPARE_WITH_TIMEOUT((rx.poll(), rx.stats().accepted), std::uint64_t(3), 5000);
        QCOMPARE(halts.count(), 1);
        QCOMPARE(changes.count(), 2); // NORMAL_START once, then HALT
        // One engine cycle: poll, then filter what the AI wanted.
        std::vector<RobotCommand> ai(3);
        for (int i = 0; i < 3; ++i) {
            ai[size_t(i)].robot = {Team::Blue, i};
            ai[size_t(i)].vx_mps = 2.0;
            ai[size_t(i)].kickSpeed_mps = 3.0;
            ai[size_t(i)].dribbler_rpm = 1000;
        }
        const auto out = RefereeCommandFilter::apply(rx.latest() ? &*rx.latest() : nullptr, ai);
        QCOMPARE(out.size(), size_t(3));
        for (const RobotCommand &c : out) {
            QVERIFY(c.halt);
            QCOMPARE(c.vx_mps, 0.0);
            QCOMPARE(c.kickSpeed_mps, 0.0);
            QCOMPARE(c.dribbler_rpm, 0.0);
        }
        QCOMPARE(out[2].robot, (RobotId{Team::Blue, 2}));
        const auto taken = rx.takeCommandChanges();
        QCOMPARE(taken.size(), size_t(2));
        QVERIFY(taken.back().isHalt());
    }

    void haltReachesTheSinkInOneCycle()
    {
        // Game controller → receiver → filter → grSim sink, all on loopback:
        // the cycle that polls the HALT sends only halted robots.
        RefereeReceiver::Options o;
        o.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}};
        RefereeReceiver rx(o);
        QVERIFY(rx.open());
        QUdpSocket grsim;
        QVERIFY(grsim.bind(QHostAddress(QHostAddress::LocalHost), 0));
        GrSimSink::Options so;
        so.target = {QHostAddress(QHostAddress::LocalHost), grsim.localPort(), {}};
        GrSimSink sink(so, [] { return 0.0; });
        QUdpSocket gc;
        gc.writeDatagram(bytesOf(message(Referee::HALT, 5, 9000000)), QHostAddress(QHostAddress::LocalHost), rx.localPort());
        QTRY_VERIFY_WITH_TIMEOUT((rx.poll(), rx.latest().has_value()), 5000); // the datagram is in
        // One engine cycle.
        std::vector<RobotCommand> ai(2);
        ai[0].robot = {Team::Yellow, 0};
        ai[0].vx_mps = 2.5;
        ai[1].robot = {Team::Yellow, 1};
        ai[1].omega_radps = 4.0;
        sink.sendCommands(RefereeCommandFilter::apply(&*rx.latest(), ai));
        QTRY_VERIFY_WITH_TIMEOUT(grsim.hasPendingDatagrams(), 5000);
        QByteArray d(static_cast<int>(grsim.pendingDatagramSize()), '\0');
        grsim.readDatagram(d.data(), d.size());
        grSim_Packet p;
        QVERIFY(p.ParseFromArray(d.constData(), d.size()));
        QCOMPARE(p.commands().robot_commands_size(), 2);
        for (const auto &r : p.commands().robot_commands()) {
            QCOMPARE(r.veltangent(), 0.0f);
            QCOMPARE(r.velangular(), 0.0f);
        }
    }

    void stopCapsSpeedAndKicks()
    {
        RefereeState s;
        s.command = RefereeState::Command::Stop;
        RobotCommand c;
        c.vx_mps = 3.0; // |(3, 4)| = 5 m/s → (0.9, 1.2)
        c.vy_mps = 4.0;
        c.omega_radps = 2.0;
        c.kickSpeed_mps = 6.0;
        RobotCommand slow;
        slow.vx_mps = 1.0;
        const auto out = RefereeCommandFilter::apply(&s, {c, slow});
        QVERIFY(std::abs(out[0].vx_mps - 0.9) < 1e-12);
        QVERIFY(std::abs(out[0].vy_mps - 1.2) < 1e-12);
        QCOMPARE(out[0].omega_radps, 2.0);
        QCOMPARE(out[0].kickSpeed_mps, 0.0);
        QCOMPARE(out[1].vx_mps, 1.0);
        QVERIFY(!out[0].halt);
        s.command = RefereeState::Command::ForceStart;
        QCOMPARE(RefereeCommandFilter::apply(&s, {c})[0].vx_mps, 3.0);
        QVERIFY(std::isinf(s.maxSpeed_mps()));
        QCOMPARE(RefereeCommandFilter::apply(nullptr, {c})[0].vy_mps, 4.0);
    }

    void badPacketsCounted()
    {
        RefereeReceiver::Options o;
        o.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}};
        o.maxDatagramBytes = 500;
        RefereeReceiver rx(o);
        QVERIFY(!rx.processDatagram(QByteArray("nonsense")));
        Referee missing = message(Referee::STOP, 1, 5000000);
        missing.clear_yellow(); // required field missing
        QVERIFY(!rx.processDatagram(QByteArray::fromStdString(missing.SerializePartialAsString())));
        QVERIFY(!rx.processDatagram(QByteArray(501, 'x')));
        QVERIFY(rx.processDatagram(bytesOf(message(Referee::STOP, 1, 5000000))));
        QVERIFY(!rx.processDatagram(bytesOf(message(Referee::HALT, 2, 4600000)))); // 0.4 s older
        QCOMPARE(rx.stats().malformed, std::uint64_t(2));
        QCOMPARE(rx.stats().oversized, std::uint64_t(1));
        QCOMPARE(rx.stats().stale, std::uint64_t(1));
        QVERIFY(rx.latest()->isStop());
        // 4 s older: the game controller restarted (its clock began again), not a stale packet.
        QVERIFY(rx.processDatagram(bytesOf(message(Referee::HALT, 3, 1000000))));
        QVERIFY(rx.latest()->isHalt());
        QCOMPARE(rx.stats().stale, std::uint64_t(1));
    }

    void stampsConvertedToOurClock()
    {
        // The game controller's clock 1000 s behind ours; 2 ms on the wire.
        double ours = 5000.0;
        RefereeReceiver::Options o;
        o.clock = [&ours] { return ours; };
        RefereeReceiver rx(o);
        for (int k = 0; k < 20; ++k) {
            const double sent = 5000.0 + k * 0.1;
            ours = sent + 0.002;
            QVERIFY(rx.processDatagram(bytesOf(message(Referee::STOP, 1, static_cast<std::uint64_t>((sent - 1000.0) * 1e6)))));
        }
        // sender − ours, less the floor: −1000 − 0.002; the last packet's time in ours is its arrival.
        QVERIFY2(std::abs(rx.clock().offset_s - (-1000.002)) < 1e-5, qPrintable(QString::number(rx.clock().offset_s, 'f', 6)));
        QVERIFY(std::abs(rx.latest()->packetTime_s - ours) < 1e-5);
        QVERIFY(!rx.clock().absurd);
    }
};

QTEST_GUILESS_MAIN(TestReferee)
#include "tst_referee.moc"
