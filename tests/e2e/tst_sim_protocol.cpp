// The station as a client of a simulator that speaks the league's simulation
// protocol — here its own simulator served over 127.0.0.1 (sim::
// SimProtocolServer, what `ssl-station sim --serve` runs) — against the
// in-process path (Engine::useSimulation). The station (a loop::Engine with
// ssl-vision:127.0.0.1:PORT as source and sim-protocol as sink, the way `run`
// and the window build them) drives blue 0 and blue 1 to goals while a second
// client drives yellow 0 on the yellow port. Everything runs in lock step on
// the server's simulated time (server pump, then one engine cycle per camera
// frame), so nothing depends on the machine's speed. Expected from the
// construction: the robots arrive within the in-process path's tolerance
// (2 cm), the yellow robot follows only its own client's commands, and every
// command sent was answered (no SimulatorErrors).
#include "../common/LoopbackPort.h"

#include "loop/Engine.h"
#include "loop/PortFactory.h"
#include "net/SimProtocolSink.h"
#include "net/SslVisionReceiver.h"
#include "sim/ScenarioFile.h"
#include "sim/SimProtocolServer.h"
#include "sim/SimulationSession.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::loop;

namespace {

constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kTolerance_m = 0.02; // the in-process path's own test (tst_match_loop)
const RobotId kA{Team::Blue, 0}, kB{Team::Blue, 1}, kY{Team::Yellow, 0};
const Eigen::Vector2d kGoalA(1.0, -1.0), kGoalB(0.5, 1.2);

sim::Scenario scenario()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    sim::Scenario s = *load.scenario;
    s.robots.push_back({kY, Eigen::Vector2d(2.0, -1.5), M_PI / 2}); // out of blue's way
    return s;
}

const sim::RobotTruth *truthOf(const sim::WorldTruth &t, RobotId id)
{
    for (const auto &r : t.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}

double errorOf(const sim::WorldTruth &t, RobotId id, const Eigen::Vector2d &goal)
{
    const sim::RobotTruth *r = truthOf(t, id);
    return r ? (r->position_m - goal).norm() : 1e9;
}

} // namespace

class TestSimProtocol : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void stationDrivesBlueOverTheProtocolWhileAnotherClientDrivesYellow()
    {
        // In-process reference.
        auto session = std::make_shared<sim::SimulationSession>(scenario());
        Engine local;
        local.useSimulation(session);
        local.runFor(0.2);
        local.setIntent(GoToIntent{kA, {kGoalA, 0.5 * M_PI}});
        local.setIntent(GoToIntent{kB, {kGoalB, std::nullopt}});
        local.runFor(4.0);
        const double localA = errorOf(session->truth(), kA, kGoalA), localB = errorOf(session->truth(), kB, kGoalB);

        // Over the protocol.
        // The listener first, on a port the system picks (no race with parallel tests).
        sim::SimProtocolServer *serverPtr = nullptr;
        auto clock = [&serverPtr] { return serverPtr ? serverPtr->unixEpoch_s() + serverPtr->time() : 0.0; };
        net::SslVisionReceiver::Options vo;
        vo.endpoint = {QHostAddress(QHostAddress::LocalHost), 0, {}};
        vo.clock = clock;
        auto vision = std::make_shared<net::SslVisionReceiver>(vo);
        QString error;
        QVERIFY2(vision->open(&error), qPrintable(error));
        sim::SimProtocolServer::Options so;
        so.vision = {QHostAddress(QHostAddress::LocalHost), vision->localPort(), {}};
        so.controlPort = so.bluePort = so.yellowPort = 0;
        so.wallClock = false;
        sim::SimProtocolServer server(scenario(), so);
        serverPtr = &server;
        QVERIFY2(server.start(&error), qPrintable(error));
        // The sink as `run --sink sim-protocol:127.0.0.1@PORT --team blue` builds it.
        const auto built = PortFactory::createSink(QStringLiteral("sim-protocol:127.0.0.1@%1").arg(server.bluePort()),
                                                   nullptr, &error, Team::Blue);
        QVERIFY2(built && built->simProtocol, qPrintable(error));
        EngineConfig config;
        config.ourTeam = Team::Blue;
        Engine station(config);
        station.setSource(vision);
        station.setSink(built->sink);
        station.setClock(clock);
        station.setCycleHook([vision](Engine &e) {
            if (const auto g = vision->geometry())
                e.setField(*g);
        });
        net::SimProtocolSink::Options yo;
        yo.team = Team::Yellow;
        yo.robotPort = server.yellowPort();
        net::SimProtocolSink yellow(yo);

        auto frame = [&](bool yellowDrives) {
            if (yellowDrives) {
                RobotCommand y = RobotCommand::stop(kY);
                y.vx_mps = 0.5; // forward = +y (it faces +y)
                yellow.sendCommands({y});
            }
            for (int k = 0; k < 4; ++k)
                server.pump(kFrame_s / 4);
            station.cycle();
        };
        for (int i = 0; i < 12; ++i)
            frame(false);
        QVERIFY(station.snapshot() && station.snapshot()->robot(kA) && station.snapshot()->robot(kA)->tracked);
        station.setIntent(GoToIntent{kA, {kGoalA, 0.5 * M_PI}});
        station.setIntent(GoToIntent{kB, {kGoalB, std::nullopt}});
        const double yStart = truthOf(server.truth(), kY)->position_m.y();
        for (int i = 0; i < 60; ++i) // 1 s of yellow driving at 0.5 m/s
            frame(true);
        const double yMoved = truthOf(server.truth(), kY)->position_m.y() - yStart;
        for (int i = 0; i < 180; ++i)
            frame(false);
        const sim::WorldTruth t = server.truth();
        const double remoteA = errorOf(t, kA, kGoalA), remoteB = errorOf(t, kB, kGoalB);
        qInfo("final error in-process: blue0 %.1f mm, blue1 %.1f mm; over the protocol: blue0 %.1f mm, blue1 %.1f mm; "
              "yellow0 moved %.3f m",
              localA * 1e3, localB * 1e3, remoteA * 1e3, remoteB * 1e3, yMoved);
        QVERIFY(localA < kTolerance_m && localB < kTolerance_m);
        QVERIFY2(remoteA < kTolerance_m && remoteB < kTolerance_m, qPrintable(QStringLiteral("%1 %2").arg(remoteA).arg(remoteB)));
        QVERIFY(std::abs(std::remainder(truthOf(t, kA)->orientation_rad - 0.5 * M_PI, 2 * M_PI)) < 2.0 * M_PI / 180);
        // Arrival (the tasks' own verdict, with its hysteresis): the packets
        // take their time on a loaded machine, so give it frames, not seconds.
        const auto bothArrived = [&] {
            const WorldSnapshotPtr s = station.snapshot();
            return s->robot(kA)->arrived && s->robot(kB)->arrived;
        };
        for (int i = 0; i < 120 && !bothArrived(); ++i)
            frame(false);
        QVERIFY(bothArrived());
        const WorldSnapshotPtr snap = station.snapshot();
        // Ball contact is reported (neither touches the ball: false) and nothing was refused.
        QVERIFY(snap->sinkFeedback && snap->sinkFeedback->responses > 100);
        QCOMPARE(snap->sinkFeedback->simulatorErrors, std::uint64_t{0});
        QVERIFY(snap->robot(kA)->ballContact.has_value() && !*snap->robot(kA)->ballContact);
        // Yellow: 0.5 m/s for 1 s from rest moves it 0.4–0.5 m; the station never commanded it.
        QVERIFY2(yMoved > 0.35 && yMoved < 0.55, qPrintable(QString::number(yMoved)));
        QCOMPARE(server.stats().robotControls[1], std::uint64_t{60});
        QVERIFY(server.stats().robotControls[0] > 200);
        QCOMPARE(server.stats().errorsSent, std::uint64_t{0});

        // HALT reaches the simulator as zero velocities at once.
        server.pump(0.0); // the last cycle's commands
        const std::uint64_t before = server.stats().robotControls[0];
        station.setIntent(HaltIntent{});
        server.pump(0.0);
        QCOMPARE(server.stats().robotControls[0], before + 1);
    }
};

QTEST_GUILESS_MAIN(TestSimProtocol)
#include "tst_sim_protocol.moc"
