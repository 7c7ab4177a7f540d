// The match loop on live network ports, loopback only: an SslVisionPublisher
// on 127.0.0.1 feeds an engine whose source is "ssl-vision:127.0.0.1:P"; its
// "grsim:127.0.0.1:Q" sink sends to a local socket read back with the grSim
// parser; a referee HALT datagram on 127.0.0.1 turns the next cycle's
// commands into halts. Plus the port factory's error messages.
#include "loop/Engine.h"
#include "../../common/LoopbackPort.h"
#include "loop/PortFactory.h"
#include "net/GrSimSink.h"
#include "net/RefereeConversion.h"
#include "net/RefereeReceiver.h"
#include "net/SslVisionPublisher.h"
#include "net/SslVisionReceiver.h"

#include "grSim_Packet.pb.h"

#include <QElapsedTimer>
#include <QUdpSocket>
#include <QtTest>

#include <chrono>
#include <cmath>

using namespace ssl;

namespace {

double unixNow()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

struct FakeGrSim
{
    QUdpSocket socket;
    FakeGrSim() { socket.bind(QHostAddress(QHostAddress::LocalHost), 0); }
    // Every packet that has arrived within the wait.
    std::vector<grSim_Packet> take(int wait_ms = 200)
    {
        std::vector<grSim_Packet> out;
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < wait_ms) {
            if (!socket.hasPendingDatagrams()) {
                if (!out.empty())
                    break;
                socket.waitForReadyRead(20);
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

DetectionFrame frameOfRobotAt(std::uint32_t n, double x, double y)
{
    DetectionFrame f;
    f.frameNumber = n;
    f.cameraId = 0;
    f.captureTime_s = unixNow();
    f.sentTime_s = f.captureTime_s;
    RobotDetection r;
    r.robot = {Team::Blue, 0};
    r.position_m = {x, y};
    r.orientation_rad = 0.0;
    f.robots.push_back(r);
    return f;
}

// Sends one frame and runs engine cycles until the receiver has handed it over.
bool feed(net::SslVisionPublisher &pub, loop::Engine &engine, const DetectionFrame &f)
{
    const std::uint64_t before = engine.snapshot() ? engine.snapshot()->framesUsed : 0;
    if (!pub.publish(f))
        return false;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 2000) {
        QTest::qWait(2);
        engine.cycle();
        if (engine.snapshot() && engine.snapshot()->framesUsed > before)
            return true;
    }
    return false;
}

const grSim_Robot_Command *blue0(const std::vector<grSim_Packet> &packets)
{
    for (auto it = packets.rbegin(); it != packets.rend(); ++it)
        if (!it->commands().isteamyellow())
            for (int i = 0; i < it->commands().robot_commands_size(); ++i)
                if (it->commands().robot_commands(i).id() == 0)
                    return &it->commands().robot_commands(i);
    return nullptr;
}

} // namespace

class TestLivePorts : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void visionToGrSimTowardsGoalAndRefereeHalt()
    {
        const quint16 visionPort = freeLoopbackPort();
        const quint16 refereePort = freeLoopbackPort();
        FakeGrSim grsim;
        QString error;
        const auto source = loop::PortFactory::createSource(
            QStringLiteral("ssl-vision:127.0.0.1:%1").arg(visionPort), {}, &error);
        QVERIFY2(source, qPrintable(error));
        QVERIFY(source->sslVision);
        const auto sink = loop::PortFactory::createSink(
            QStringLiteral("grsim:127.0.0.1:%1").arg(grsim.socket.localPort()), nullptr, &error);
        QVERIFY2(sink, qPrintable(error));
        QVERIFY(sink->grSim);
        auto referee = loop::PortFactory::createReferee(QStringLiteral("127.0.0.1:%1").arg(refereePort), &error);
        QVERIFY2(referee, qPrintable(error));

        // Go-to-point: the first command's direction is the goal's (the
        // planner would stop short of the goal's defense area).
        loop::EngineConfig config;
        config.motionMode = loop::MotionMode::Thesis;
        loop::Engine engine(config);
        loop::PortFactory::attach(engine, *source);
        engine.setSink(sink->sink);
        engine.setReferee(referee);

        net::SslVisionPublisher::Options po;
        po.target = {QHostAddress(QHostAddress::LocalHost), visionPort, {}};
        net::SslVisionPublisher pub(po);

        // Geometry: a division A field replaces the default division B one.
        QVERIFY(pub.publishGeometry(FieldGeometry::divisionA()));
        // The goal: the centre of the opponents' goal on +x, 6 m away on a 12 m field.
        const Eigen::Vector2d goal(6.0, 0.0);
        engine.setIntent(loop::GoToIntent{{Team::Blue, 0}, {goal, std::nullopt}});
        // The robot at (0, -1) facing +x: the goal lies at atan2(1, 6) = 9.46° left of its heading.
        for (std::uint32_t n = 1; n <= 5; ++n)
            QVERIFY(feed(pub, engine, frameOfRobotAt(n, 0.0, -1.0)));
        QCOMPARE(engine.field().length_m, 12.0);
        QCOMPARE(engine.snapshot()->field.width_m, 9.0);
        const auto packets = grsim.take();
        const grSim_Robot_Command *c = blue0(packets);
        QVERIFY(c);
        QVERIFY(c->veltangent() > 0.0f);
        const double direction = std::atan2(double(c->velnormal()), double(c->veltangent()));
        QVERIFY2(std::abs(direction - std::atan2(1.0, 6.0)) < 0.05,
                 qPrintable(QStringLiteral("direction %1 rad").arg(direction)));
        QCOMPARE(engine.mode(), loop::GameMode::Running);

        // HALT from the game controller (on 127.0.0.1): the next cycle's commands are halts.
        net::RefereeState halt;
        halt.command = net::RefereeState::Command::Halt;
        halt.commandCounter = 7;
        halt.stage = net::RefereeState::Stage::NormalFirstHalf;
        halt.yellow.score = 1;
        halt.blue.score = 2;
        halt.packetTime_s = unixNow();
        QUdpSocket gc;
        QVERIFY(gc.writeDatagram(net::RefereeConversion::serialize(halt), QHostAddress(QHostAddress::LocalHost),
                                 refereePort) > 0);
        QTRY_VERIFY_WITH_TIMEOUT((referee->poll(), referee->latest().has_value()), 2000);
        grsim.take(50); // what went out before
        QVERIFY(feed(pub, engine, frameOfRobotAt(6, 0.0, -1.0)));
        QCOMPARE(engine.mode(), loop::GameMode::Halted);
        const auto afterHalt = grsim.take();
        QVERIFY(!afterHalt.empty());
        for (const auto &p : afterHalt)
            for (int i = 0; i < p.commands().robot_commands_size(); ++i) {
                const auto &rc = p.commands().robot_commands(i);
                QCOMPARE(rc.veltangent(), 0.0f);
                QCOMPARE(rc.velnormal(), 0.0f);
                QCOMPARE(rc.velangular(), 0.0f);
                QCOMPARE(rc.kickspeedx(), 0.0f);
                QVERIFY(!rc.spinner());
            }
        const auto snap = engine.snapshot();
        QVERIFY(snap->referee);
        QCOMPARE(snap->referee->command, net::RefereeState::Command::Halt);
        QCOMPARE(snap->referee->blue.score, 2);

        // NORMAL_START: back to running, the robot driven again.
        net::RefereeState start = halt;
        start.command = net::RefereeState::Command::NormalStart;
        start.commandCounter = 8;
        start.packetTime_s = unixNow();
        QVERIFY(gc.writeDatagram(net::RefereeConversion::serialize(start), QHostAddress(QHostAddress::LocalHost),
                                 refereePort) > 0);
        QTRY_VERIFY_WITH_TIMEOUT((engine.cycle(), engine.mode() == loop::GameMode::Running), 2000);
        engine.setReferee(nullptr);
    }

    void badSpecsAreClearErrors()
    {
        QString error;
        QVERIFY(!loop::PortFactory::createSource(QStringLiteral("webcam"), {}, &error));
        QVERIFY(error.contains(QStringLiteral("unknown source \"webcam\"")));
        QVERIFY(!loop::PortFactory::createSource(QStringLiteral("camera:0"), {}, &error));
        QVERIFY2(error.contains(QStringLiteral("calibration")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSource(QStringLiteral("camera:0"), {QStringLiteral("/nonexistent/calib.json"), {}}, &error));
        QVERIFY2(error.contains(QStringLiteral("/nonexistent/calib.json")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSource(QStringLiteral("log:/nonexistent.log"), {}, &error));
        QVERIFY2(error.contains(QStringLiteral("/nonexistent.log")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSource(QStringLiteral("ssl-vision:nowhere"), {}, &error));
        QVERIFY2(error.contains(QStringLiteral("nowhere")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("simulator"), nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("simulator")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("grsim:1.2.3"), nullptr, &error));
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("radio:/dev/nonexistent-tty@9600"), nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("/dev/nonexistent-tty")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("radio:/dev/ttyUSB0@fast"), nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("baud")), qPrintable(error));
        QVERIFY(!loop::PortFactory::createSink(QStringLiteral("pigeon"), nullptr, &error));
        QVERIFY(error.contains(QStringLiteral("unknown sink")));
        QVERIFY(loop::PortFactory::createSink(QStringLiteral("none"), nullptr, &error));
        QVERIFY(!loop::PortFactory::createReferee(QStringLiteral("garbage"), &error));
    }
};

QTEST_GUILESS_MAIN(TestLivePorts)
#include "tst_liveports.moc"
