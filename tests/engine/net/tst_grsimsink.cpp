#include "net/GrSimSink.h"

#include "grSim_Packet.pb.h"

#include <QUdpSocket>
#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::net;

namespace {
// Our own parser on the other end: what grSim would decode.
struct FakeGrSim
{
    QUdpSocket socket;
    FakeGrSim() { socket.bind(QHostAddress(QHostAddress::LocalHost), 0); }
    std::vector<grSim_Packet> take(size_t n)
    {
        std::vector<grSim_Packet> out;
        QElapsedTimer t;
        t.start();
        while (out.size() < n && t.elapsed() < 5000) {
            if (!socket.hasPendingDatagrams()) {
                socket.waitForReadyRead(50);
                continue;
            }
            QByteArray d(static_cast<int>(socket.pendingDatagramSize()), '\0');
            socket.readDatagram(d.data(), d.size());
            grSim_Packet p;
            if (p.ParseFromArray(d.constData(), d.size()))
                out.push_back(p);
        }
        return out;
    }
};

RobotCommand command(Team team, int id, double vx, double vy, double w)
{
    RobotCommand c;
    c.robot = {team, id};
    c.vx_mps = vx;
    c.vy_mps = vy;
    c.omega_radps = w;
    return c;
}
} // namespace

class TestGrSimSink : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void commandsReachGrSimAsVelocities()
    {
        FakeGrSim grsim;
        GrSimSink::Options o;
        o.target = {QHostAddress(QHostAddress::LocalHost), grsim.socket.localPort(), {}};
        GrSimSink sink(o, [] { return 123.5; });
        RobotCommand a = command(Team::Yellow, 2, 1.0, -0.5, 2.0);
        a.kickSpeed_mps = 4.0;
        a.dribbler_rpm = 3000;
        RobotCommand b = command(Team::Yellow, 7, 0.3, 0.0, 0.0);
        b.kickSpeed_mps = 2.0;
        b.chip = true;
        RobotCommand c = command(Team::Blue, 1, 0.0, 0.0, -1.0);
        sink.sendCommands({a, b, c});
        auto packets = grsim.take(2); // one per team
        QCOMPARE(packets.size(), size_t(2));
        const grSim_Packet &blue = packets[0].commands().isteamyellow() ? packets[1] : packets[0];
        const grSim_Packet &yellow = packets[0].commands().isteamyellow() ? packets[0] : packets[1];
        QCOMPARE(yellow.commands().timestamp(), 123.5);
        QCOMPARE(yellow.commands().robot_commands_size(), 2);
        const grSim_Robot_Command &ra = yellow.commands().robot_commands(0);
        QCOMPARE(ra.id(), 2u);
        QCOMPARE(ra.veltangent(), 1.0f);  // robot x forward
        QCOMPARE(ra.velnormal(), -0.5f);  // robot y left
        QCOMPARE(ra.velangular(), 2.0f);
        QCOMPARE(ra.kickspeedx(), 4.0f);
        QCOMPARE(ra.kickspeedz(), 0.0f);
        QVERIFY(ra.spinner());
        QVERIFY(!ra.wheelsspeed());
        // A 2 m/s chip at 45°: √2 m/s along x and up.
        const grSim_Robot_Command &rb = yellow.commands().robot_commands(1);
        QVERIFY(std::abs(rb.kickspeedx() - std::sqrt(2.0)) < 1e-5);
        QVERIFY(std::abs(rb.kickspeedz() - std::sqrt(2.0)) < 1e-5);
        QVERIFY(!rb.spinner());
        QCOMPARE(blue.commands().robot_commands_size(), 1);
        QCOMPARE(blue.commands().robot_commands(0).velangular(), -1.0f);
        QCOMPARE(sink.packetsSent(), std::uint64_t(2));
        QVERIFY(sink.takeTelemetry().empty());
    }

    void teamFilterWheelModeAndHalt()
    {
        FakeGrSim grsim;
        GrSimSink::Options o;
        o.target = {QHostAddress(QHostAddress::LocalHost), grsim.socket.localPort(), {}};
        o.team = Team::Blue;
        o.wheelSpeeds = [](const RobotCommand &c) { return std::array<double, 4>{c.vx_mps, 2 * c.vx_mps, -1.0, 4.5}; };
        GrSimSink sink(o, [] { return 0.0; });
        RobotCommand h = command(Team::Blue, 3, 1.0, 1.0, 1.0);
        h.halt = true;
        h.kickSpeed_mps = 5.0;
        sink.sendCommands({command(Team::Blue, 0, 1.5, 0, 0), command(Team::Yellow, 0, 1, 0, 0), h});
        auto packets = grsim.take(1);
        QCOMPARE(packets.size(), size_t(1));
        QCOMPARE(sink.wrongTeam(), std::uint64_t(1));
        const auto &cmds = packets[0].commands();
        QVERIFY(!cmds.isteamyellow());
        QCOMPARE(cmds.robot_commands_size(), 2);
        QVERIFY(cmds.robot_commands(0).wheelsspeed());
        QCOMPARE(cmds.robot_commands(0).wheel1(), 1.5f);
        QCOMPARE(cmds.robot_commands(0).wheel2(), 3.0f);
        QCOMPARE(cmds.robot_commands(0).wheel4(), 4.5f);
        // Halted robot: everything zero.
        QCOMPARE(cmds.robot_commands(1).veltangent(), 0.0f);
        QCOMPARE(cmds.robot_commands(1).wheel1(), 0.0f);
        QCOMPARE(cmds.robot_commands(1).kickspeedx(), 0.0f);
    }

    void replacementPlacesRobotsAndBall()
    {
        FakeGrSim grsim;
        GrSimSink::Options o;
        o.target = {QHostAddress(QHostAddress::LocalHost), grsim.socket.localPort(), {}};
        GrSimSink sink(o);
        QVERIFY(sink.placeRobot({Team::Yellow, 5}, {1.25, -2.0}, 3.14159265358979 / 2.0));
        QVERIFY(sink.placeBall({0.5, 0.25}, {-1.0, 2.0}));
        auto packets = grsim.take(2);
        QCOMPARE(packets.size(), size_t(2));
        QVERIFY(!packets[0].has_commands());
        const auto &robot = packets[0].replacement().robots(0);
        QCOMPARE(robot.x(), 1.25); // grSim replacement is in metres
        QCOMPARE(robot.y(), -2.0);
        QVERIFY(std::abs(robot.dir() - 90.0) < 1e-9); // and degrees
        QCOMPARE(robot.id(), 5u);
        QVERIFY(robot.yellowteam());
        QVERIFY(robot.turnon());
        const auto &ball = packets[1].replacement().ball();
        QCOMPARE(ball.x(), 0.5);
        QCOMPARE(ball.vy(), 2.0);
    }

    void wireBytesMatchTheLeagueFieldNumbers()
    {
        // grSim_Robot_Command{id=1, all else zero/false}: field 1 varint → 08 01,
        // floats 2..6 (tag 0x15, 0x1d, 0x25, 0x2d, 0x35) four zero bytes each,
        // bools 7, 8 → 38 00, 40 00.
        grSim_Robot_Command r;
        r.set_id(1);
        r.set_kickspeedx(0);
        r.set_kickspeedz(0);
        r.set_veltangent(1.0f); // 1.0f = 00 00 80 3f
        r.set_velnormal(0);
        r.set_velangular(0);
        r.set_spinner(false);
        r.set_wheelsspeed(false);
        const std::string s = r.SerializeAsString();
        const QByteArray hex = QByteArray(s.data(), static_cast<int>(s.size())).toHex();
        QCOMPARE(hex, QByteArray("0801"
                                 "1500000000"
                                 "1d00000000"
                                 "250000803f"
                                 "2d00000000"
                                 "3500000000"
                                 "3800"
                                 "4000"));
    }
};

QTEST_GUILESS_MAIN(TestGrSimSink)
#include "tst_grsimsink.moc"
