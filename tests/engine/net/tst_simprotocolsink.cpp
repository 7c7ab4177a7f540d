// net::SimProtocolSink: what goes into a RobotControl (checked field by field
// against the protocol's definition and the thesis's wheel geometry), sink
// specs, and that replies are read and counted. All datagrams to 127.0.0.1.
#include "loop/PortFactory.h"
#include "net/SimProtocolSink.h"

#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

#include <QNetworkDatagram>
#include <QtTest>

#include <cmath>

using namespace ssl;
using ssl::net::SimProtocolSink;

class TestSimProtocolSink : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void robotControlFields()
    {
        RobotCommand a = RobotCommand::stop({Team::Blue, 3});
        a.vx_mps = 1.25;
        a.vy_mps = -0.5;
        a.omega_radps = 2.0;
        a.kickSpeed_mps = 4.0;
        a.chip = true;
        a.dribbler_rpm = 6000.0;
        RobotCommand h = a;
        h.robot.id = 4;
        h.halt = true;
        RobotCommand w = RobotCommand::stop({Team::Blue, 5});
        w.wheelRpm = std::array<double, 4>{300.0, -600.0, 900.0, -1200.0};
        RobotCommand y = RobotCommand::stop({Team::Yellow, 3});
        // 25 mm wheels, 1:3 gear: 1 motor rpm = 2π·0.025 m / (60 s · 3) = 8.7266e-4 m/s at the rim.
        const double rim = 2.0 * M_PI * 0.025 / 180.0;
        QVERIFY(std::abs(SimProtocolSink::defaultRimSpeedPerMotorRpm() - rim) < 1e-9);
        const sslsim::RobotControl c = SimProtocolSink::robotControl(Team::Blue, {a, h, w, y}, rim);
        QCOMPARE(c.robot_commands_size(), 3); // the yellow one is not ours
        const sslsim::RobotCommand &ra = c.robot_commands(0);
        QCOMPARE(ra.id(), 3u);
        QVERIFY(ra.move_command().has_local_velocity());
        QCOMPARE(ra.move_command().local_velocity().forward(), 1.25f);
        QCOMPARE(ra.move_command().local_velocity().left(), -0.5f);
        QCOMPARE(ra.move_command().local_velocity().angular(), 2.0f);
        QCOMPARE(ra.kick_speed(), 4.0f);
        QCOMPARE(ra.kick_angle(), 45.0f);
        QCOMPARE(ra.dribbler_speed(), 6000.0f);
        const sslsim::RobotCommand &rh = c.robot_commands(1);
        QCOMPARE(rh.move_command().local_velocity().forward(), 0.0f);
        QCOMPARE(rh.move_command().local_velocity().angular(), 0.0f);
        QCOMPARE(rh.kick_speed(), 0.0f);
        QCOMPARE(rh.dribbler_speed(), 0.0f);
        const sslsim::RobotCommand &rw = c.robot_commands(2);
        QVERIFY(rw.move_command().has_wheel_velocity());
        const sslsim::MoveWheelVelocity &wv = rw.move_command().wheel_velocity();
        // Wheel 0 (Ψ 157°) is front left, 1 back left, 2 back right, 3 (Ψ 23°) front right.
        QVERIFY(std::abs(wv.front_left() - 300.0 * rim) < 1e-6);
        QVERIFY(std::abs(wv.back_left() + 600.0 * rim) < 1e-6);
        QVERIFY(std::abs(wv.back_right() - 900.0 * rim) < 1e-6);
        QVERIFY(std::abs(wv.front_right() + 1200.0 * rim) < 1e-6);
        QCOMPARE(rw.kick_speed(), 0.0f);
        QCOMPARE(rw.kick_angle(), 0.0f);
    }

    void specs()
    {
        SimProtocolSink::Options o;
        QString error;
        QVERIFY(SimProtocolSink::parseSpec(QString(), o, &error));
        QCOMPARE(o.address, QHostAddress(QHostAddress::LocalHost));
        QVERIFY(!o.robotPort);
        QVERIFY(SimProtocolSink::parseSpec(QStringLiteral("192.168.1.20@20301"), o, &error));
        QCOMPARE(o.address, QHostAddress(QStringLiteral("192.168.1.20")));
        QCOMPARE(*o.robotPort, quint16{20301});
        QCOMPARE(o.controlPort, quint16{10300});
        QVERIFY(SimProtocolSink::parseSpec(QStringLiteral("@20302,20300"), o, &error));
        QCOMPARE(*o.robotPort, quint16{20302});
        QCOMPARE(o.controlPort, quint16{20300});
        for (const char *bad : {"224.5.23.2", "nowhere", "127.0.0.1@0", "127.0.0.1@70000", "@x", "@1,2,3", "@10301,"}) {
            SimProtocolSink::Options b;
            QVERIFY2(!SimProtocolSink::parseSpec(QLatin1String(bad), b, &error), bad);
            QVERIFY(error.startsWith(QStringLiteral("sim-protocol")));
        }
        // Through the port factory, by team.
        auto blue = loop::PortFactory::createSink(QStringLiteral("sim-protocol"), nullptr, &error, Team::Blue);
        QVERIFY(blue && blue->simProtocol);
        QCOMPARE(blue->simProtocol->robotPort(), quint16{10301});
        QVERIFY(blue->description.startsWith(QStringLiteral("sim-protocol 127.0.0.1:10301, blue only, local velocities")));
        auto yellow = loop::PortFactory::createSink(QStringLiteral("sim-protocol@20302"), nullptr, &error, Team::Yellow);
        QVERIFY(yellow && yellow->simProtocol);
        QCOMPARE(yellow->simProtocol->robotPort(), quint16{20302});
        auto yellowDefault = loop::PortFactory::createSink(QStringLiteral("sim-protocol:127.0.0.1"), nullptr, &error, Team::Yellow);
        QCOMPARE(yellowDefault->simProtocol->robotPort(), quint16{10302});
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("sim-protocol:nowhere"), nullptr, &error, Team::Blue));
        QVERIFY(error.contains(QStringLiteral("sink \"sim-protocol:nowhere\"")));
    }

    void sendsToTheTeamPortAndReadsReplies()
    {
        QUdpSocket simulator, control;
        QVERIFY(simulator.bind(QHostAddress(QHostAddress::LocalHost), 0));
        QVERIFY(control.bind(QHostAddress(QHostAddress::LocalHost), 0));
        SimProtocolSink::Options o;
        o.team = Team::Yellow;
        o.robotPort = simulator.localPort();
        o.controlPort = control.localPort();
        SimProtocolSink sink(o);
        RobotCommand c = RobotCommand::stop({Team::Yellow, 2});
        c.vx_mps = 0.5;
        sink.sendCommands({c, RobotCommand::stop({Team::Blue, 2})});
        QVERIFY(simulator.hasPendingDatagrams() || simulator.waitForReadyRead(2000));
        const QNetworkDatagram d = simulator.receiveDatagram();
        sslsim::RobotControl rc;
        QVERIFY(rc.ParseFromString(d.data().toStdString()));
        QCOMPARE(rc.robot_commands_size(), 1);
        QCOMPARE(rc.robot_commands(0).id(), 2u);
        QCOMPARE(sink.wrongTeam(), std::uint64_t{1});
        // The simulator answers to the sender: contact, an error, then something that is no reply at all.
        sslsim::RobotControlResponse r;
        sslsim::RobotFeedback *fb = r.add_feedback();
        fb->set_id(2);
        fb->set_dribbler_ball_contact(true);
        sslsim::SimulatorError *e = r.add_errors();
        e->set_code("SOME_CODE");
        e->set_message("explained");
        const std::string bytes = r.SerializeAsString();
        simulator.writeDatagram(bytes.data(), static_cast<qint64>(bytes.size()), d.senderAddress(), static_cast<quint16>(d.senderPort()));
        simulator.writeDatagram(QByteArray("\xff\xff", 2), d.senderAddress(), static_cast<quint16>(d.senderPort()));
        QTRY_VERIFY_WITH_TIMEOUT((sink.poll(), sink.replies().responses == 1 && sink.replies().malformedReplies == 1), 5000);
        QVERIFY(sink.feedback()->ballContact.at(RobotId{Team::Yellow, 2}));
        QCOMPARE(sink.replies().simulatorErrors, std::uint64_t{1});
        QCOMPARE(sink.replies().lastError, QStringLiteral("SOME_CODE: explained"));
        QVERIFY(sink.sinkName().contains(QStringLiteral("1 simulator errors (last: SOME_CODE: explained)")));
        // Teleport and speed to the control port; pause is speed 0, resume the speed before.
        sink.setSimulatorSpeed(2.5);
        sink.setSimulatorPaused(true);
        sink.setSimulatorPaused(false);
        QVERIFY(sink.placeSimulatedRobot({Team::Blue, 1}, Eigen::Vector2d(0.5, -0.25), 1.0));
        std::vector<sslsim::SimulatorCommand> got;
        while (got.size() < 4 && (control.hasPendingDatagrams() || control.waitForReadyRead(2000))) {
            sslsim::SimulatorCommand sc;
            QVERIFY(sc.ParseFromString(control.receiveDatagram().data().toStdString()));
            got.push_back(sc);
        }
        QCOMPARE(got.size(), size_t{4});
        QCOMPARE(got[0].control().simulation_speed(), 2.5f);
        QCOMPARE(got[1].control().simulation_speed(), 0.0f);
        QCOMPARE(got[2].control().simulation_speed(), 2.5f);
        const sslsim::TeleportRobot &t = got[3].control().teleport_robot(0);
        QCOMPARE(t.id().team(), sslsim::BLUE);
        QCOMPARE(t.id().id(), 1u);
        QCOMPARE(t.x(), 0.5f);
        QCOMPARE(t.y(), -0.25f);
        QCOMPARE(t.orientation(), 1.0f);
    }
};

QTEST_GUILESS_MAIN(TestSimProtocolSink)
#include "tst_simprotocolsink.moc"
