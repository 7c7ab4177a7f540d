// The built-in simulator as a server of the league's simulation protocol
// (sim::SimProtocolServer) and the station's client of it (net::
// SimProtocolSink), everything on 127.0.0.1 with ports the system picks. The
// server runs on virtual time here (wallClock = false, pump() by the test),
// so no assertion depends on how fast the machine is. Expected numbers come
// from the protocol's definition and the knobs' meaning (a miss rate p leaves
// 1 − p of the detections; σ of a static object's detections is the set
// noise; a ball decelerating at a stops after v²/2a), not from the code.
#include "../../common/LoopbackPort.h"

#include "net/SimProtocolSink.h"
#include "net/SslVisionReceiver.h"
#include "sim/ScenarioFile.h"
#include "sim/SimProtocolServer.h"
#include "sim/SimulationSession.h"

#include "ssl_simulation_config.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_custom_erforce_realism.pb.h"
#include "net/SslVisionConversion.h"
#include "ssl_vision_geometry.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

#include <Eigen/Cholesky>
#include <QNetworkDatagram>
#include <QtTest>

#include <cmath>
#include <memory>
#include <numeric>
#include <random>

using namespace ssl;

namespace {

constexpr double kStep_s = 0.005; // wall time per pump (the server's physics step is 1 ms)
const RobotId kBlue0{Team::Blue, 0}, kBlue1{Team::Blue, 1};

sim::Scenario testbed()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    return *load.scenario;
}

// A server, an SSL-Vision listener on its vision port, and a raw client socket.
struct Rig
{
    std::unique_ptr<sim::SimProtocolServer> server;
    std::unique_ptr<net::SslVisionReceiver> vision;
    QUdpSocket raw;
    std::vector<DetectionFrame> frames; // everything vision sent so far

    explicit Rig(const sim::Scenario &scenario)
    {
        net::SslVisionReceiver::Options vo;
        vo.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}}; // a port the system picks
        vo.convertStamps = false; // the server's stamps as sent
        vo.maxQueuedFrames = 100000;
        vision = std::make_unique<net::SslVisionReceiver>(vo);
        QString error;
        if (!vision->open(&error))
            qFatal("%s", qPrintable(error));
        sim::SimProtocolServer::Options o;
        o.vision = {QHostAddress(QHostAddress::LocalHost), vision->localPort(), {}};
        o.controlPort = o.bluePort = o.yellowPort = 0; // any free port
        o.wallClock = false;
        server = std::make_unique<sim::SimProtocolServer>(scenario, o);
        if (!server->start(&error))
            qFatal("%s", qPrintable(error));
        raw.bind(QHostAddress(QHostAddress::LocalHost), 0);
    }
    // Wall time, in pumps; every frame vision sends is collected.
    void run(double seconds)
    {
        const int n = std::max(1, static_cast<int>(std::ceil(seconds / kStep_s - 1e-9)));
        for (int i = 0; i < n; ++i) {
            server->pump(seconds / n);
            for (DetectionFrame &f : vision->takeDetections())
                frames.push_back(std::move(f));
        }
    }
    // One datagram to a server port; the reply (empty if none came).
    QByteArray request(quint16 port, const QByteArray &bytes)
    {
        raw.writeDatagram(bytes, QHostAddress(QHostAddress::LocalHost), port);
        server->pump(0.0);
        if (!raw.hasPendingDatagrams())
            raw.waitForReadyRead(2000);
        return raw.hasPendingDatagrams() ? raw.receiveDatagram().data() : QByteArray();
    }
    template <class Message>
    QByteArray request(quint16 port, const Message &m)
    {
        const std::string s = m.SerializePartialAsString(); // a client may send what does not parse
        return request(port, QByteArray(s.data(), static_cast<int>(s.size())));
    }
    const sim::RobotTruth *robot(RobotId id) const
    {
        static sim::WorldTruth t;
        t = server->truth();
        for (const auto &r : t.robots)
            if (r.robot == id)
                return &r;
        return nullptr;
    }
};

net::SimProtocolSink::Options sinkOptions(const Rig &rig, Team team)
{
    net::SimProtocolSink::Options o;
    o.team = team;
    o.robotPort = team == Team::Blue ? rig.server->bluePort() : rig.server->yellowPort();
    o.controlPort = rig.server->controlPort();
    return o;
}

QStringList errorCodes(const google::protobuf::RepeatedPtrField<sslsim::SimulatorError> &errors)
{
    QStringList codes;
    for (const auto &e : errors)
        codes << QString::fromStdString(e.code());
    return codes;
}

double mean(const std::vector<double> &v)
{
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double stddev(const std::vector<double> &v)
{
    const double m = mean(v);
    double s = 0.0;
    for (double x : v)
        s += (x - m) * (x - m);
    return v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}

// Robot detections of one robot, per camera.
std::vector<Eigen::Vector2d> seen(const std::vector<DetectionFrame> &frames, RobotId id, int camera)
{
    std::vector<Eigen::Vector2d> out;
    for (const DetectionFrame &f : frames)
        if (f.cameraId == camera)
            for (const RobotDetection &d : f.robots)
                if (d.robot == id)
                    out.push_back(d.position_m);
    return out;
}

int framesOf(const std::vector<DetectionFrame> &frames, int camera)
{
    return static_cast<int>(std::count_if(frames.begin(), frames.end(), [camera](const DetectionFrame &f) { return f.cameraId == camera; }));
}

// Least squares x(t) = c0 + c1 t + c2 t² through the samples: the deceleration −2 c2.
double decelerationOf(const std::vector<std::pair<double, double>> &tx)
{
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    const double t0 = tx.empty() ? 0.0 : tx.front().first;
    for (const auto &[t, x] : tx) {
        const Eigen::Vector3d row(1.0, t - t0, (t - t0) * (t - t0));
        a += row * row.transpose();
        b += row * x;
    }
    return -2.0 * a.ldlt().solve(b).z();
}

// The ball's x in vision's frames over time (first ball of each frame).
std::vector<std::pair<double, double>> ballTrack(const std::vector<DetectionFrame> &frames)
{
    std::vector<std::pair<double, double>> out;
    for (const DetectionFrame &f : frames)
        if (!f.balls.empty())
            out.emplace_back(f.captureTime_s, f.balls.front().position_m.x());
    return out;
}

} // namespace

class TestSimProtocolServer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void visionOnePacketPerCameraWithGeometry()
    {
        sim::Scenario s = testbed();
        s.visionRealism.cameras = 2;
        Rig rig(s);
        rig.run(1.0);
        // 60 Hz for 1 s: 60 frames per camera (± one at the ends).
        QVERIFY2(std::abs(framesOf(rig.frames, 0) - 60) <= 1, qPrintable(QString::number(framesOf(rig.frames, 0))));
        QVERIFY(std::abs(framesOf(rig.frames, 1) - 60) <= 1);
        QVERIFY(rig.vision->geometry().has_value());
        QCOMPARE(rig.vision->geometry()->length_m, s.field.length_m);
        // Both robots are at x = −1: camera 0 (x < 0.3) sees them, camera 1 (x > −0.3) does not.
        QCOMPARE(static_cast<int>(seen(rig.frames, kBlue0, 0).size()), framesOf(rig.frames, 0));
        QCOMPARE(static_cast<int>(seen(rig.frames, kBlue0, 1).size()), 0);
        // Stamps are Unix seconds (SSL-Vision's convention): the server's epoch + simulated time.
        const DetectionFrame &last = rig.frames.back();
        QVERIFY(std::abs(last.captureTime_s - (rig.server->unixEpoch_s() + rig.server->time())) < 0.05);
    }

    void realismKnobsFromTheScenarioFile()
    {
        const auto load = sim::ScenarioFile::parse(R"({"format": "ssl-station scenario", "version": 1, "name": "x",
            "field": "b", "seed": 1, "robots": [],
            "vision": {"latency_ms": 20, "position_noise_mm": 2, "orientation_noise_deg": 0.5, "miss_probability": 0.1,
                       "cameras": 4, "camera_overlap_mm": 250, "jitter_ms": 5, "edge_miss_probability": 0.2,
                       "edge_width_mm": 100, "false_balls_per_s": 3, "camera_noise_mm": [1, 2, 3, 4]},
            "ball_physics": {"rolling_deceleration_mps2": 0.4, "sliding_deceleration_mps2": 2.5, "floor_restitution": 0.7, "wall_restitution": 0.3, "goal_restitution": 0.1},
            "robot": {"kick_speed_noise_mps": 0.2, "dribbler_max_accel_mps2": 6},
            "command_link": {"blue": {"delay_ms": 30, "loss": 0.1}, "yellow": {"jitter_ms": 4}}})", "k.json");
        QVERIFY2(load.scenario, qPrintable(load.error));
        const sim::Scenario &s = *load.scenario;
        QCOMPARE(s.visionRealism.cameras, 4);
        QCOMPARE(s.visionRealism.overlap_m, 0.25);
        QCOMPARE(s.visionRealism.jitter_s, 0.005);
        QCOMPARE(s.visionRealism.edgeMissProbability, 0.2);
        QCOMPARE(s.visionRealism.edgeWidth_m, 0.1);
        QCOMPARE(s.visionRealism.falseBallRate_hz, 3.0);
        QCOMPARE(s.visionRealism.cameraNoise_m.size(), size_t{4});
        QCOMPARE(s.visionRealism.cameraNoise_m[3], 0.004);
        QCOMPARE(s.ballPhysics.rollingDeceleration_mps2, 0.4);
        QCOMPARE(s.ballPhysics.slidingDeceleration_mps2, 2.5);
        QCOMPARE(s.ballPhysics.floorRestitution, 0.7);
        QCOMPARE(s.ballPhysics.wallRestitution, 0.3);
        QCOMPARE(s.ballPhysics.goalRestitution, 0.1);
        QCOMPARE(s.body.kickSpeedNoise_mps, 0.2);
        QCOMPARE(s.body.dribblerMaxAcceleration_mps2, 6.0);
        QCOMPARE(s.blueLink.delay_s, 0.03);
        QCOMPARE(s.blueLink.loss, 0.1);
        QCOMPARE(s.yellowLink.jitter_s, 0.004);
        QCOMPARE(s.yellowLink.delay_s, 0.0);
        QCOMPARE(s.instantiate()->ball().params().wallRestitution, 0.3);
        QCOMPARE(s.instantiate()->ball().params().goalRestitution, 0.1);
        // Bad values name their path.
        auto error = [](const char *section) {
            return sim::ScenarioFile::parse(QByteArray(R"({"format": "ssl-station scenario", "version": 1, "name": "x",
                "field": "b", "seed": 1, "robots": [], )") + section + "}", "k.json").error;
        };
        QVERIFY(error(R"("vision": {"latency_ms": 0, "position_noise_mm": 2, "orientation_noise_deg": 0, "miss_probability": 0, "cameras": 3})")
                    .contains("vision.cameras"));
        QVERIFY(error(R"("vision": {"latency_ms": 0, "position_noise_mm": 2, "orientation_noise_deg": 0, "miss_probability": 0, "camera_noise_mm": [1, -2]})")
                    .contains("vision.camera_noise_mm"));
        QVERIFY(error(R"("ball_physics": {"floor_restitution": 1.5})").contains("ball_physics.floor_restitution"));
        QVERIFY(error(R"("ball_physics": {"sliding_deceleration_mps2": 60})").contains("ball_physics.sliding_deceleration_mps2"));
        QVERIFY(error(R"("command_link": {"green": {}})").contains("command_link"));
        QVERIFY(error(R"("command_link": {"blue": {"loss": 2}})").contains("command_link.blue.loss"));
    }

    void inProcessSessionHasTheVisionKnobsToo()
    {
        // The in-process simulator with the same realism: two cameras and a 0.5 miss rate at the edge.
        sim::Scenario s = testbed();
        s.visionRealism.cameras = 2;
        s.visionRealism.edgeMissProbability = 1.0;
        s.robots[0].position_m = Eigen::Vector2d(0.1, 0.0); // in camera 0's edge band, not camera 1's
        sim::SimulationSession session(s);
        session.advance(1.0);
        const std::vector<DetectionFrame> frames = session.takeDetections();
        QVERIFY(std::abs(framesOf(frames, 0) - 60) <= 1 && std::abs(framesOf(frames, 1) - 60) <= 1);
        QCOMPARE(static_cast<int>(seen(frames, kBlue0, 0).size()), 0);
        QCOMPARE(static_cast<int>(seen(frames, kBlue0, 1).size()), framesOf(frames, 1));
        // Plain scenarios keep the one-camera detector.
        sim::SimulationSession plain(testbed());
        plain.advance(0.5);
        for (const DetectionFrame &f : plain.takeDetections())
            QCOMPARE(f.cameraId, 0);
    }

    void teleportAndSpeedTakeEffect()
    {
        Rig rig(testbed());
        sslsim::SimulatorCommand c;
        sslsim::TeleportRobot *t = c.mutable_control()->add_teleport_robot();
        t->mutable_id()->set_id(0);
        t->mutable_id()->set_team(sslsim::BLUE);
        t->set_x(1.0f);
        t->set_y(0.25f);
        t->set_orientation(1.5f);
        sslsim::TeleportBall *b = c.mutable_control()->mutable_teleport_ball();
        b->set_x(-0.5f);
        b->set_y(0.75f);
        sslsim::SimulatorResponse r;
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), c).toStdString()));
        QCOMPARE(r.errors_size(), 0);
        QVERIFY(std::abs(rig.robot(kBlue0)->position_m.x() - 1.0) < 1e-6);
        QVERIFY(std::abs(rig.robot(kBlue0)->position_m.y() - 0.25) < 1e-6);
        QVERIFY(std::abs(rig.robot(kBlue0)->orientation_rad - 1.5) < 1e-6);
        QVERIFY((rig.server->truth().ball->position_m.head<2>() - Eigen::Vector2d(-0.5, 0.75)).norm() < 1e-6);
        // The robot the command did not name stays where it was.
        QVERIFY((rig.robot(kBlue1)->position_m - Eigen::Vector2d(-1.0, 0.5)).norm() < 1e-3);
        // Vision reports the new place.
        rig.run(0.2);
        const auto at = seen(rig.frames, kBlue0, 0);
        QVERIFY(!at.empty());
        QVERIFY((at.back() - Eigen::Vector2d(1.0, 0.25)).norm() < 0.01);

        // Speed 2: 1 s of wall time is 2 s simulated; speed 0 pauses.
        sslsim::SimulatorCommand speed;
        speed.mutable_control()->set_simulation_speed(2.0f);
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), speed).toStdString()));
        QCOMPARE(r.errors_size(), 0);
        double t0 = rig.server->time();
        rig.run(1.0);
        QVERIFY2(std::abs(rig.server->time() - t0 - 2.0) < 0.002, qPrintable(QString::number(rig.server->time() - t0)));
        speed.mutable_control()->set_simulation_speed(0.0f);
        rig.request(rig.server->controlPort(), speed);
        QVERIFY(rig.server->paused());
        t0 = rig.server->time();
        rig.run(0.5);
        QCOMPARE(rig.server->time(), t0);

        // Through the station's client (the window's simulator controls).
        net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
        QVERIFY(sink.simulatorCapabilities() & SimulatorControl::Speed);
        sink.setSimulatorPaused(false);
        sink.setSimulatorSpeed(0.5);
        QVERIFY(sink.placeSimulatedRobot(kBlue1, Eigen::Vector2d(0.5, -0.5), 0.0));
        QVERIFY(sink.placeSimulatedBall(Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d::Zero()));
        rig.server->pump(0.0);
        QVERIFY(!rig.server->paused());
        QCOMPARE(rig.server->speed(), 0.5);
        QVERIFY((rig.robot(kBlue1)->position_m - Eigen::Vector2d(0.5, -0.5)).norm() < 1e-6);
        QVERIFY((rig.server->truth().ball->position_m.head<2>() - Eigen::Vector2d(0.2, 0.1)).norm() < 1e-6);
        QVERIFY_EXCEPTION_THROWN(sink.setSimulatorSpeed(0.0), std::invalid_argument);
        sink.poll();
        QCOMPARE(sink.replies().simulatorErrors, std::uint64_t{0});
        QVERIFY(sink.replies().responses >= 3);
    }

    void malformedAndUnsupportedAreAnsweredAndCounted()
    {
        Rig rig(testbed());
        sslsim::SimulatorResponse sr;
        sslsim::RobotControlResponse rr;
        // Bytes that are no message at all (an unterminated varint tag), on every port.
        const QByteArray garbage("\xff\xff\xff", 3);
        QVERIFY(sr.ParseFromString(rig.request(rig.server->controlPort(), garbage).toStdString()));
        QCOMPARE(errorCodes(sr.errors()), QStringList{QStringLiteral("MALFORMED_SIMULATOR_COMMAND")});
        QVERIFY(rr.ParseFromString(rig.request(rig.server->bluePort(), garbage).toStdString()));
        QCOMPARE(errorCodes(rr.errors()), QStringList{QStringLiteral("MALFORMED_ROBOT_CONTROL")});
        QVERIFY(rr.ParseFromString(rig.request(rig.server->yellowPort(), garbage).toStdString()));
        QCOMPARE(rig.server->stats().malformed, std::uint64_t{3});
        // A RobotControl field the protocol does not have (field 15, varint 1).
        QVERIFY(rr.ParseFromString(rig.request(rig.server->bluePort(), QByteArray("\x78\x01", 2)).toStdString()));
        QCOMPARE(errorCodes(rr.errors()), QStringList{QStringLiteral("UNKNOWN_FIELD")});
        // A robot that is not on the field, a yellow robot on the blue port's team (none in this scenario).
        sslsim::RobotControl rc;
        rc.add_robot_commands()->set_id(9);
        QVERIFY(rr.ParseFromString(rig.request(rig.server->bluePort(), rc).toStdString()));
        QCOMPARE(errorCodes(rr.errors()), QStringList{QStringLiteral("UNKNOWN_ROBOT")});
        QVERIFY(rr.ParseFromString(rig.request(rig.server->yellowPort(), [] {
            sslsim::RobotControl y;
            y.add_robot_commands()->set_id(0);
            return y;
        }()).toStdString()));
        QCOMPARE(errorCodes(rr.errors()), QStringList{QStringLiteral("UNKNOWN_ROBOT")});
        // Unsupported features and bad values.
        sslsim::SimulatorCommand c;
        c.mutable_control()->mutable_teleport_ball()->set_by_force(true);
        c.mutable_control()->set_simulation_speed(-3.0f);
        sslsim::RobotSpecs *spec = c.mutable_config()->add_robot_specs();
        spec->mutable_id()->set_id(0);
        spec->mutable_id()->set_team(sslsim::BLUE);
        spec->set_radius(0.5f); // larger than any robot
        QVERIFY(sr.ParseFromString(rig.request(rig.server->controlPort(), c).toStdString()));
        QCOMPARE(errorCodes(sr.errors()), (QStringList{QStringLiteral("UNSUPPORTED_BY_FORCE"), QStringLiteral("INVALID_SPEED"),
                                                       QStringLiteral("INVALID_ROBOT_SPEC")}));
        QVERIFY(QString::fromStdString(sr.errors(2).message()).contains(QStringLiteral("radius")));
        sslsim::SimulatorCommand far;
        sslsim::TeleportRobot *t = far.mutable_control()->add_teleport_robot();
        t->mutable_id()->set_id(0);
        t->mutable_id()->set_team(sslsim::BLUE);
        t->set_x(std::nanf(""));
        QVERIFY(sr.ParseFromString(rig.request(rig.server->controlPort(), far).toStdString()));
        QCOMPARE(errorCodes(sr.errors()), QStringList{QStringLiteral("INVALID_TELEPORT")});
        QCOMPARE(rig.server->stats().errorsSent, std::uint64_t{10});
        // Still serving: the robot is where it was, a good command is answered without errors.
        QVERIFY((rig.robot(kBlue0)->position_m - Eigen::Vector2d(-1.0, -0.5)).norm() < 1e-3);
        sslsim::RobotControl ok;
        ok.add_robot_commands()->set_id(0);
        QVERIFY(rr.ParseFromString(rig.request(rig.server->bluePort(), ok).toStdString()));
        QCOMPARE(rr.errors_size(), 0);
        QCOMPARE(rr.feedback_size(), 1);

        // Random datagrams (seeded) on every port: each is answered, none stops the server.
        std::mt19937 rng(7);
        const std::uint64_t answeredBefore = rig.server->stats().responsesSent;
        for (int i = 0; i < 300; ++i) {
            QByteArray junk(static_cast<int>(rng() % 64), '\0');
            for (char &ch : junk)
                ch = static_cast<char>(rng() & 0xff);
            const quint16 port = i % 3 == 0 ? rig.server->controlPort() : i % 3 == 1 ? rig.server->bluePort() : rig.server->yellowPort();
            rig.request(port, junk);
        }
        QCOMPARE(rig.server->stats().responsesSent - answeredBefore, std::uint64_t{300});
        rig.run(0.1);
        QVERIFY(rig.server->running());

        // The client counts the errors it is answered with.
        net::SimProtocolSink::Options so = sinkOptions(rig, Team::Blue);
        net::SimProtocolSink sink(so);
        RobotCommand ghost = RobotCommand::stop({Team::Blue, 7});
        sink.sendCommands({ghost});
        rig.server->pump(0.0);
        QTRY_VERIFY_WITH_TIMEOUT((sink.poll(), sink.replies().simulatorErrors == 1), 5000);
        QVERIFY(sink.replies().lastError.startsWith(QStringLiteral("UNKNOWN_ROBOT")));
        QVERIFY(sink.sinkName().contains(QStringLiteral("1 simulator errors")));
    }

    void clientDrivesOurTeamAndReportsBallContact()
    {
        Rig rig(testbed());
        net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
        // The ball just in front of blue 0 (front at 0.075 m, ball radius 21.5 mm).
        QVERIFY(sink.placeSimulatedBall(Eigen::Vector2d(-1.0 + 0.075 + 0.0215, -0.5), Eigen::Vector2d::Zero()));
        auto cycle = [&](double vx, double dribbler) {
            RobotCommand c0 = RobotCommand::stop(kBlue0), c1 = RobotCommand::stop(kBlue1);
            c0.vx_mps = vx;
            c0.dribbler_rpm = dribbler;
            RobotCommand other = RobotCommand::stop({Team::Yellow, 0});
            sink.sendCommands({c0, c1, other});
            rig.run(1.0 / 60.0);
            sink.poll();
        };
        for (int i = 0; i < 30; ++i)
            cycle(0.0, 8000.0);
        const SinkFeedback fb = *sink.feedback();
        QVERIFY(fb.ballContact.count(kBlue0) && fb.ballContact.at(kBlue0));
        QVERIFY(fb.ballContact.count(kBlue1) && !fb.ballContact.at(kBlue1));
        QCOMPARE(sink.wrongTeam(), std::uint64_t{30}); // the yellow command never left
        QCOMPARE(rig.server->stats().robotControls[1], std::uint64_t{0});
        // Dribbling forward for 1 s at 0.5 m/s: the ball stays at the dribbler and moves with the robot.
        for (int i = 0; i < 60; ++i)
            cycle(0.5, 8000.0);
        QVERIFY(sink.feedback()->ballContact.at(kBlue0));
        const double moved = rig.robot(kBlue0)->position_m.x() + 1.0;
        QVERIFY2(moved > 0.3 && moved < 0.55, qPrintable(QString::number(moved)));
        QVERIFY(std::abs(rig.server->truth().ball->position_m.x() - (rig.robot(kBlue0)->position_m.x() + 0.0965)) < 0.02);
        // Stop: zero velocities (HALT) and the dribbler off; the ball contact is still reported (it lies there).
        RobotCommand halt = RobotCommand::stop(kBlue0);
        halt.halt = true;
        sink.sendCommands({halt});
        rig.run(0.5);
        QVERIFY(rig.robot(kBlue0)->velocity_mps.norm() < 0.02);
    }

    void sameMotionAsTheInProcessSimulator()
    {
        // The same 1 s of commands in-process (SimulationSession) and over the
        // protocol: the robot ends where it does in-process (the protocol adds
        // no dynamics, only the same firmware commands a frame later at most).
        const sim::Scenario s = testbed();
        RobotCommand c = RobotCommand::stop(kBlue0);
        c.vx_mps = 1.0;
        c.vy_mps = 0.3;
        c.omega_radps = 1.0;
        sim::SimulationSession local(s);
        for (int i = 0; i < 60; ++i) {
            local.sendCommands({c});
            local.advance((i + 1) / 60.0 - local.time()); // to the slice's end (no rounding drift)
        }
        Rig rig(s);
        net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
        for (int i = 0; i < 60; ++i) {
            sink.sendCommands({c});
            rig.run(1.0 / 60.0);
        }
        Eigen::Vector2d inProcess;
        for (const auto &r : local.truth().robots)
            if (r.robot == kBlue0)
                inProcess = r.position_m;
        const double diff = (rig.robot(kBlue0)->position_m - inProcess).norm();
        qInfo("in-process (%.4f, %.4f) m, over the protocol (%.4f, %.4f) m: %.1f mm apart", inProcess.x(), inProcess.y(),
              rig.robot(kBlue0)->position_m.x(), rig.robot(kBlue0)->position_m.y(), diff * 1e3);
        QVERIFY((inProcess - Eigen::Vector2d(-1.0, -0.5)).norm() > 0.5); // it did drive
        QVERIFY2(diff < 0.001, qPrintable(QString::number(diff)));
    }

    void missRateAndEdgeMisses()
    {
        sim::Scenario s = testbed();
        s.vision.missProbability = 0.3;
        Rig rig(s);
        rig.run(10.0);
        const int frames = framesOf(rig.frames, 0);
        const double rate = static_cast<double>(seen(rig.frames, kBlue0, 0).size()) / frames;
        // Binomial: 600 frames, p = 0.7, σ = 0.019.
        QVERIFY2(std::abs(rate - 0.7) < 0.06, qPrintable(QString::number(rate)));

        // Two cameras, edges: a robot at x = 0.1 is 0.2 m inside camera 0's
        // edge (its view ends at 0.3) and 0.4 m from camera 1's (from −0.3).
        sim::Scenario e = testbed();
        e.visionRealism.cameras = 2;
        e.visionRealism.edgeMissProbability = 1.0;
        e.visionRealism.edgeWidth_m = 0.3;
        e.robots[0].position_m = Eigen::Vector2d(0.1, 0.0);
        Rig edge(e);
        edge.run(2.0);
        QCOMPARE(static_cast<int>(seen(edge.frames, kBlue0, 0).size()), 0);
        QCOMPARE(static_cast<int>(seen(edge.frames, kBlue0, 1).size()), framesOf(edge.frames, 1));
        QCOMPARE(static_cast<int>(seen(edge.frames, kBlue1, 0).size()), framesOf(edge.frames, 0)); // at x = −1: far from edges
    }

    void perCameraNoiseAndFalseBalls()
    {
        sim::Scenario s = testbed();
        s.visionRealism.cameras = 2;
        s.visionRealism.cameraNoise_m = {0.001, 0.02};
        s.robots[0].position_m = Eigen::Vector2d(0.0, 0.0); // both cameras see it
        s.ball.reset();
        Rig rig(s);
        rig.run(5.0);
        std::vector<double> x0, x1;
        for (const auto &p : seen(rig.frames, kBlue0, 0))
            x0.push_back(p.x());
        for (const auto &p : seen(rig.frames, kBlue0, 1))
            x1.push_back(p.x());
        // 300 samples: σ within ~10 %.
        QVERIFY2(std::abs(stddev(x0) - 0.001) < 0.0002, qPrintable(QString::number(stddev(x0))));
        QVERIFY2(std::abs(stddev(x1) - 0.02) < 0.004, qPrintable(QString::number(stddev(x1))));

        sim::Scenario f = testbed();
        f.ball.reset();
        f.visionRealism.falseBallRate_hz = 30.0;
        Rig fb(f);
        fb.run(10.0);
        std::size_t balls = 0;
        for (const DetectionFrame &fr : fb.frames)
            balls += fr.balls.size();
        // Poisson, 30/s for 10 s: 300 ± 17.
        QVERIFY2(balls > 240 && balls < 360, qPrintable(QString::number(balls)));
    }

    void visionDelayAndJitter()
    {
        sim::Scenario s = testbed();
        s.vision.latency_s = 0.030;
        s.visionRealism.jitter_s = 0.010;
        Rig rig(s);
        rig.run(5.0);
        std::vector<double> delay;
        for (const DetectionFrame &f : rig.frames)
            delay.push_back(f.sentTime_s - f.captureTime_s);
        QVERIFY(delay.size() > 250);
        const auto [lo, hi] = std::minmax_element(delay.begin(), delay.end());
        // Uniform ±10 ms around 30 ms: mean 30, σ = 10/√3 = 5.8 ms, all in [20, 40] ms (+ in-order holds).
        QVERIFY2(std::abs(mean(delay) - 0.030) < 0.002, qPrintable(QString::number(mean(delay))));
        QVERIFY2(std::abs(stddev(delay) - 0.0058) < 0.0015, qPrintable(QString::number(stddev(delay))));
        QVERIFY(*lo >= 0.020 - 1e-6 && *hi <= 0.040 + 0.017);
        // The packet left when its stamp says: a frame captured now is not out before 20 ms.
        const double newest = rig.frames.back().captureTime_s - rig.server->unixEpoch_s();
        QVERIFY(rig.server->time() - newest >= 0.020 - 1e-6);
    }

    void commandDelayAndLossPerTeam()
    {
        // Blue's commands 100 ms late, yellow's not: a step in velocity shows up that much later.
        auto startOfMotion = [](double delay_s) {
            sim::Scenario s = testbed();
            s.blueLink.delay_s = delay_s;
            Rig rig(s);
            net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
            RobotCommand c = RobotCommand::stop(kBlue0);
            c.vx_mps = 1.0;
            const double t0 = rig.server->time();
            for (int i = 0; i < 30; ++i) {
                sink.sendCommands({c});
                for (int k = 0; k < 17; ++k) {
                    rig.server->pump(0.001);
                    if (rig.robot(kBlue0)->velocity_mps.norm() > 0.01)
                        return rig.server->time() - t0;
                }
            }
            return -1.0;
        };
        const double fast = startOfMotion(0.0), slow = startOfMotion(0.100);
        QVERIFY(fast >= 0.0 && slow >= 0.0);
        QVERIFY2(std::abs((slow - fast) - 0.100) < 0.004, qPrintable(QStringLiteral("%1 %2").arg(fast).arg(slow)));

        sim::Scenario s = testbed();
        s.blueLink.loss = 0.5;
        Rig rig(s);
        net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
        for (int i = 0; i < 400; ++i) {
            sink.sendCommands({RobotCommand::stop(kBlue0)});
            rig.server->pump(0.001);
        }
        const auto &st = rig.server->stats();
        const double lost = static_cast<double>(st.robotControlsLost[0]) / static_cast<double>(st.robotControls[0]);
        QCOMPARE(st.robotControls[0], std::uint64_t{400});
        QVERIFY2(std::abs(lost - 0.5) < 0.08, qPrintable(QString::number(lost))); // σ = 0.025
    }

    void ballFrictionAndBounce()
    {
        // Rolling at 1.5 m/s: stops after v²/2a — 2.25 m at 0.5 m/s², 1.125 m at 1 m/s².
        auto rollDistance = [](double deceleration) {
            sim::Scenario s = testbed();
            s.ballPhysics.rollingDeceleration_mps2 = deceleration;
            s.robots.clear();
            Rig rig(s);
            sslsim::SimulatorCommand c;
            sslsim::TeleportBall *b = c.mutable_control()->mutable_teleport_ball();
            b->set_x(-2.0f);
            b->set_y(1.0f);
            b->set_vx(1.5f);
            b->set_vy(0.0f);
            rig.request(rig.server->controlPort(), c);
            rig.run(5.0);
            // Where vision last saw it.
            for (auto f = rig.frames.rbegin(); f != rig.frames.rend(); ++f)
                if (!f->balls.empty())
                    return f->balls.front().position_m.x() + 2.0;
            return -1.0;
        };
        QVERIFY2(std::abs(rollDistance(0.5) - 2.25) < 0.02, qPrintable(QString::number(rollDistance(0.5))));
        QVERIFY2(std::abs(rollDistance(1.0) - 1.125) < 0.02, qPrintable(QString::number(rollDistance(1.0))));

        // Into the wall at 1 m/s (no friction): back at restitution × 1 m/s.
        auto rebound = [](double restitution) {
            sim::Scenario s = testbed();
            s.ballPhysics.rollingDeceleration_mps2 = 0.0;
            s.ballPhysics.wallRestitution = restitution;
            s.robots.clear();
            sim::SimProtocolServer::Options o;
            Rig rig(s);
            rig.server->world().placeBall({s.field.wallX() - 0.2, 1.5, 0.0}, {1.0, 0.0, 0.0}); // beside the goal
            rig.run(0.5);
            return -rig.server->truth().ball->velocity_mps.x();
        };
        QVERIFY(std::abs(rebound(0.6) - 0.6) < 1e-6);
        QVERIFY(std::abs(rebound(0.3) - 0.3) < 1e-6);

        // Dropped from 0.5 m (centre): after the first bounce it rises to e² of its fall (+ its radius).
        auto apex = [](double restitution) {
            sim::Scenario s = testbed();
            s.ballPhysics.floorRestitution = restitution;
            s.robots.clear();
            sslsim::SimulatorCommand c;
            sslsim::TeleportBall *b = c.mutable_control()->mutable_teleport_ball();
            b->set_x(0.0f);
            b->set_y(0.0f);
            b->set_z(0.5f);
            b->set_vz(0.0f);
            Rig rig(s);
            rig.request(rig.server->controlPort(), c);
            double highest = 0.0;
            bool bounced = false;
            for (int i = 0; i < 1500; ++i) {
                rig.server->pump(0.001);
                const double z = rig.server->truth().ball->position_m.z(), vz = rig.server->truth().ball->velocity_mps.z();
                bounced = bounced || vz > 0.0;
                if (bounced)
                    highest = std::max(highest, z);
                if (bounced && vz < 0.0)
                    break;
            }
            return highest;
        };
        const double fall = 0.5 - 0.0215;
        QVERIFY2(std::abs(apex(0.5) - (0.25 * fall + 0.0215)) < 0.01, qPrintable(QString::number(apex(0.5))));
        QVERIFY2(std::abs(apex(0.8) - (0.64 * fall + 0.0215)) < 0.01, qPrintable(QString::number(apex(0.8))));
    }

    void kickedBallSlidesThenRolls()
    {
        // Kicked at 3 m/s from rest (the firmware pulses 1 µs per mm/s): it slides at
        // a_s until it rolls at 5/7 · 3 = 2.14 m/s, after 2 · 3 / (7 a_s) = 0.29 s for
        // a_s = 3 m/s², then rolls at a_r. Fitted from vision's positions: the
        // deceleration in each phase is the knob's value.
        auto decelerations = [](double sliding) {
            sim::Scenario s = testbed();
            s.ballPhysics.slidingDeceleration_mps2 = sliding;
            s.ballPhysics.rollingDeceleration_mps2 = 0.5;
            s.vision.position_m = 0.0002; // 0.2 mm: the fits see the physics, not the noise
            s.robots.erase(s.robots.begin() + 1);
            Rig rig(s);
            net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
            sink.placeSimulatedRobot(kBlue0, Eigen::Vector2d(-2.5, 0.0), 0.0);
            sink.placeSimulatedBall(Eigen::Vector2d(-2.5 + 0.075 + 0.0215, 0.0), Eigen::Vector2d::Zero());
            RobotCommand c = RobotCommand::stop(kBlue0);
            for (int i = 0; i < 120; ++i) { // the kicker charges
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            rig.frames.clear();
            c.kickSpeed_mps = 3.0;
            for (int i = 0; i < 6; ++i) {
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            c.kickSpeed_mps = 0.0;
            for (int i = 0; i < 90; ++i) {
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            const auto track = ballTrack(rig.frames);
            const double x0 = -2.5 + 0.075 + 0.0215;
            double tKick = -1.0;
            for (const auto &[t, x] : track)
                if (tKick < 0.0 && x > x0 + 0.01)
                    tKick = t;
            std::vector<std::pair<double, double>> slide, roll;
            for (const auto &p : track) {
                if (p.first > tKick + 0.02 && p.first < tKick + 0.24)
                    slide.push_back(p);
                if (p.first > tKick + 0.40 && p.first < tKick + 1.30)
                    roll.push_back(p);
            }
            return std::make_pair(decelerationOf(slide), decelerationOf(roll));
        };
        const auto on = decelerations(3.0), off = decelerations(0.0);
        qInfo("sliding 3 m/s²: fitted %.3f m/s² sliding, %.3f rolling; sliding 0: %.3f, %.3f", on.first, on.second, off.first,
              off.second);
        QVERIFY2(std::abs(on.first - 3.0) < 0.15, qPrintable(QString::number(on.first)));
        QVERIFY2(std::abs(on.second - 0.5) < 0.05, qPrintable(QString::number(on.second)));
        QVERIFY2(std::abs(off.first - 0.5) < 0.1, qPrintable(QString::number(off.first)));
        QVERIFY2(std::abs(off.second - 0.5) < 0.05, qPrintable(QString::number(off.second)));
    }

    void configGeometryChangesTheFieldAndItsPackets()
    {
        // A 5 × 3.5 m field with a 0.25 m boundary: walls at x = ±2.75 m. A ball
        // rolling without friction at 2 m/s from x = 2 turns at 2.75 − 0.0215 m
        // and comes back at the wall's restitution 0.5 × 2 = 1 m/s.
        sim::Scenario s = testbed();
        s.robots.clear();
        s.ballPhysics.rollingDeceleration_mps2 = 0.0;
        s.ballPhysics.wallRestitution = 0.5;
        Rig rig(s);
        FieldGeometry f = FieldGeometry::divisionB();
        f.length_m = 5.0;
        f.width_m = 3.5;
        f.boundaryWidth_m = 0.25;
        f.goalWidth_m = 0.8;
        f.goalDepth_m = 0.18;
        f.defenseAreaDepth_m = 0.8;
        f.defenseAreaWidth_m = 1.6;
        sslsim::SimulatorCommand c;
        net::SslVisionConversion::toProto(f, *c.mutable_config()->mutable_geometry());
        sslsim::SimulatorResponse r;
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), c).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{});
        sslsim::SimulatorCommand t;
        sslsim::TeleportBall *b = t.mutable_control()->mutable_teleport_ball();
        b->set_x(2.0f);
        b->set_y(1.2f); // beside the goal (its walls would stop it first)
        b->set_vx(2.0f);
        b->set_vy(0.0f);
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), t).toStdString()));
        QCOMPARE(r.errors_size(), 0);
        rig.run(1.0);
        QVERIFY(rig.vision->geometry().has_value());
        QCOMPARE(rig.vision->geometry()->length_m, 5.0);
        QCOMPARE(rig.vision->geometry()->width_m, 3.5);
        QCOMPARE(rig.vision->geometry()->boundaryWidth_m, 0.25);
        double furthest = -10.0;
        for (const auto &[when, x] : ballTrack(rig.frames))
            furthest = std::max(furthest, x);
        // Frames every 1/60 s at 2 m/s: the last one before the wall is within 34 mm of it.
        QVERIFY2(furthest < 2.7285 + 0.01 && furthest > 2.7285 - 0.04, qPrintable(QString::number(furthest)));
        QVERIFY2(std::abs(rig.server->truth().ball->velocity_mps.x() + 1.0) < 1e-6,
                 qPrintable(QString::number(rig.server->truth().ball->velocity_mps.x())));

        // An absurd field (200 m) is refused: the 5 m one stays and keeps being sent.
        sslsim::SimulatorCommand absurd;
        FieldGeometry huge = f;
        huge.length_m = 200.0;
        net::SslVisionConversion::toProto(huge, *absurd.mutable_config()->mutable_geometry());
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), absurd).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{QStringLiteral("INVALID_GEOMETRY")});
        QVERIFY(QString::fromStdString(r.errors(0).message()).contains(QStringLiteral("200")));
        rig.run(1.1);
        QCOMPARE(rig.vision->geometry()->length_m, 5.0);
        QCOMPARE(rig.server->field().length_m, 5.0);
    }

    void configRobotSpecsChangeTheBody()
    {
        // Radius: a ball 0.13 m beside blue 0's centre does not touch a 0.09 m robot
        // (0.09 + 0.0215 < 0.13); with a 0.12 m radius it is pushed out to
        // 0.12 + 0.0215 = 0.1415 m, which vision shows.
        sim::Scenario s = testbed();
        Rig rig(s);
        net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
        sink.placeSimulatedBall(Eigen::Vector2d(-1.0, -0.5 + 0.13), Eigen::Vector2d::Zero());
        rig.run(0.3);
        auto ballY = [&rig] {
            double sum = 0.0;
            int n = 0;
            for (auto f = rig.frames.rbegin(); f != rig.frames.rend() && n < 10; ++f)
                if (!f->balls.empty()) {
                    sum += f->balls.front().position_m.y();
                    ++n;
                }
            return n ? sum / n : 0.0;
        };
        QVERIFY2(std::abs(ballY() - (-0.5 + 0.13)) < 0.003, qPrintable(QString::number(ballY())));
        sslsim::SimulatorCommand c;
        sslsim::RobotSpecs *spec = c.mutable_config()->add_robot_specs();
        spec->mutable_id()->set_id(0);
        spec->mutable_id()->set_team(sslsim::BLUE);
        spec->set_radius(0.12f);
        spec->mutable_limits()->set_vel_absolute_max(1.0f);
        sslsim::RobotWheelAngles *w = spec->mutable_wheel_angles();
        w->set_front_right(0.4f);
        w->set_back_right(2.3f);
        w->set_back_left(3.9f);
        w->set_front_left(5.9f);
        sslsim::SimulatorResponse r;
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), c).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{QStringLiteral("UNSUPPORTED_ROBOT_SPEC")});
        QVERIFY(QString::fromStdString(r.errors(0).message()).contains(QStringLiteral("wheel_angles")));
        rig.run(0.3);
        QVERIFY2(std::abs(ballY() - (-0.5 + 0.1415)) < 0.004, qPrintable(QString::number(ballY())));

        // vel_absolute_max 1 m/s: driven at 3 m/s forward for 2 s, the tyres' drag holds it at 1 m/s
        // (blue 1, a 0.09 m robot without specs, gets to 3 m/s's side of 2 m/s).
        RobotCommand fast = RobotCommand::stop(kBlue0);
        fast.vx_mps = 3.0;
        RobotCommand other = RobotCommand::stop(kBlue1);
        other.vx_mps = 3.0;
        sink.placeSimulatedBall(Eigen::Vector2d(0.0, 2.0), Eigen::Vector2d::Zero());
        sink.placeSimulatedRobot(kBlue0, Eigen::Vector2d(-3.0, -0.5), 0.0);
        sink.placeSimulatedRobot(kBlue1, Eigen::Vector2d(-3.0, 0.5), 0.0);
        rig.frames.clear();
        for (int i = 0; i < 120; ++i) {
            sink.sendCommands({fast, other});
            rig.run(1.0 / 60.0);
        }
        auto speedOf = [&rig](RobotId id) {
            const std::vector<Eigen::Vector2d> p = seen(rig.frames, id, 0);
            const std::size_t n = p.size();
            return n > 31 ? (p[n - 1] - p[n - 31]).norm() / 0.5 : 0.0; // the last 0.5 s
        };
        qInfo("vel_absolute_max 1 m/s: %.3f m/s; without specs: %.3f m/s", speedOf(kBlue0), speedOf(kBlue1));
        QVERIFY2(std::abs(speedOf(kBlue0) - 1.0) < 0.1, qPrintable(QString::number(speedOf(kBlue0))));
        QVERIFY2(speedOf(kBlue1) > 1.8, qPrintable(QString::number(speedOf(kBlue1))));
    }

    void configErForceRealismMapsOntoOurKnobs()
    {
        // RealismConfigErForce in an Any: 0.3 of the detections missing (robots and
        // ball alike), a 50 ms vision delay (t_sent − t_capture), 1 mm σ.
        sim::Scenario s = testbed();
        Rig rig(s);
        RealismConfigErForce e;
        e.set_missing_robot_detections(0.3f);
        e.set_missing_ball_detections(0.3f);
        e.set_vision_delay(50'000'000);
        e.set_stddev_robot_p(0.001f);
        e.set_enable_invisible_ball(true); // not modelled here: named in an error, the rest applies
        sslsim::SimulatorCommand c;
        google::protobuf::Any *any = c.mutable_config()->mutable_realism_config()->add_custom();
        any->PackFrom(e);
        QCOMPARE(QString::fromStdString(any->type_url()), QStringLiteral("type.googleapis.com/RealismConfigErForce"));
        sslsim::SimulatorResponse r;
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), c).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{QStringLiteral("UNSUPPORTED_REALISM")});
        QVERIFY(QString::fromStdString(r.errors(0).message()).contains(QStringLiteral("enable_invisible_ball")));
        rig.run(0.2);
        rig.frames.clear();
        rig.run(10.0);
        const double rate = static_cast<double>(seen(rig.frames, kBlue0, 0).size()) / framesOf(rig.frames, 0);
        qInfo("RealismConfigErForce missing 0.3: detection rate %.3f", rate);
        QVERIFY2(std::abs(rate - 0.7) < 0.06, qPrintable(QString::number(rate))); // 600 frames: σ = 0.019
        for (const DetectionFrame &f : rig.frames)
            QVERIFY(std::abs(f.sentTime_s - f.captureTime_s - 0.05) < 1e-6);
        QCOMPARE(rig.server->realism().vision.position_m, double(0.001f));

        // Another simulator's Any, and ER-Force's with contradicting values: refused, knobs kept.
        sslsim::SimulatorCommand other;
        google::protobuf::Any *foreign = other.mutable_config()->mutable_realism_config()->add_custom();
        foreign->set_type_url("type.googleapis.com/grsim.Realism");
        foreign->set_value("\x08\x01");
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), other).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{QStringLiteral("UNSUPPORTED_REALISM")});
        QVERIFY(QString::fromStdString(r.errors(0).message()).contains(QStringLiteral("grsim.Realism")));
        sslsim::SimulatorCommand bad;
        RealismConfigErForce loss;
        loss.set_robot_command_loss(1.5f);
        bad.mutable_config()->mutable_realism_config()->add_custom()->PackFrom(loss);
        QVERIFY(r.ParseFromString(rig.request(rig.server->controlPort(), bad).toStdString()));
        QCOMPARE(errorCodes(r.errors()), QStringList{QStringLiteral("INVALID_REALISM")});
        QCOMPARE(rig.server->realism().blueLink.loss, 0.0);
        QCOMPARE(rig.server->realism().vision.missProbability, double(0.3f));
    }

    void dribblerStrengthAndKickNoise()
    {
        // Holding the ball, the robot brakes from 1 m/s to 0 in one frame's commands:
        // a strong dribbler keeps the ball, a weak one (1 m/s²) loses it.
        auto keepsBall = [](double maxAccel) {
            sim::Scenario s = testbed();
            s.body.dribblerMaxAcceleration_mps2 = maxAccel;
            Rig rig(s);
            net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
            sink.placeSimulatedBall(Eigen::Vector2d(-1.0 + 0.075 + 0.0215, -0.5), Eigen::Vector2d::Zero());
            RobotCommand c = RobotCommand::stop(kBlue0);
            c.dribbler_rpm = 8000.0;
            for (int i = 0; i < 20; ++i) {
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            c.vx_mps = 1.0;
            for (int i = 0; i < 60; ++i) {
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            c.vx_mps = -1.0; // full reverse
            for (int i = 0; i < 30; ++i) {
                sink.sendCommands({c});
                rig.run(1.0 / 60.0);
            }
            sink.poll();
            return sink.feedback()->ballContact.at(kBlue0);
        };
        QVERIFY(keepsBall(std::numeric_limits<double>::infinity()));
        QVERIFY(!keepsBall(1.0));

        // Kick speed noise: σ of the kicked ball's speed over repeated kicks.
        auto kickSpeeds = [](double noise) {
            sim::Scenario s = testbed();
            s.body.kickSpeedNoise_mps = noise;
            Rig rig(s);
            net::SimProtocolSink sink(sinkOptions(rig, Team::Blue));
            std::vector<double> speeds;
            for (int k = 0; k < 12; ++k) {
                sink.placeSimulatedRobot(kBlue0, Eigen::Vector2d(-1.0, -0.5), 0.0);
                sink.placeSimulatedBall(Eigen::Vector2d(-1.0 + 0.075 + 0.0215, -0.5), Eigen::Vector2d::Zero());
                RobotCommand c = RobotCommand::stop(kBlue0);
                // Kick speed 0 re-arms the kicker; the capacitor recharges (τ 0.8 s to 180 V: 1.4 s).
                for (int i = 0; i < 120; ++i) {
                    sink.sendCommands({c});
                    rig.run(1.0 / 60.0);
                }
                c.kickSpeed_mps = 3.0;
                double best = 0.0;
                for (int i = 0; i < 30; ++i) {
                    sink.sendCommands({c});
                    rig.run(1.0 / 60.0);
                    best = std::max(best, rig.server->truth().ball->velocity_mps.head<2>().norm());
                }
                speeds.push_back(best);
            }
            return speeds;
        };
        const std::vector<double> exact = kickSpeeds(0.0), noisy = kickSpeeds(0.3);
        QVERIFY2(mean(exact) > 2.0, qPrintable(QString::number(mean(exact)))); // it kicked
        QVERIFY2(stddev(exact) < 0.05, qPrintable(QString::number(stddev(exact))));
        QVERIFY2(stddev(noisy) > 0.15 && stddev(noisy) < 0.5, qPrintable(QString::number(stddev(noisy))));
    }
};

QTEST_GUILESS_MAIN(TestSimProtocolServer)
#include "tst_simprotocolserver.moc"
