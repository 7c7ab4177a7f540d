// Both teams on the field, the station playing one of them: only our robots
// get tasks and commands — through the simulator's radio, the grSim sink and
// the XBee radio sink — while the other team is tracked (and avoided).
// Virtual time, loopback sockets and a pseudo-terminal only.
#include "loop/Engine.h"
#include "net/GrSimSink.h"
#include "net/XBeeSerialLink.h"
#include "sim/ScenarioFile.h"
#include "sim/PseudoTerminal.h"
#include "sim/SimulationSession.h"
#include "sim/WorldSimulator.h"

#include "../../common/LoopbackPort.h"

#include "grSim_Packet.pb.h"

#include <QSignalSpy>
#include <QUdpSocket>
#include <QtTest>

#include <set>


using namespace ssl;
using namespace ssl::loop;

namespace {

const RobotId kBlue0{Team::Blue, 0}, kBlue1{Team::Blue, 1};
const RobotId kYellow0{Team::Yellow, 0}, kYellow1{Team::Yellow, 1};

// The thesis test bed with two robots of each team, well apart.
sim::Scenario bothTeams()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    sim::Scenario s = *load.scenario;
    s.robots = {{kBlue0, {-1.0, -0.5}, 0.0}, {kBlue1, {-1.0, 0.5}, 0.0},
                {kYellow0, {1.0, -0.5}, 3.14159}, {kYellow1, {1.0, 0.5}, 3.14159}};
    return s;
}

const sim::RobotTruth *truthOf(const sim::WorldTruth &w, RobotId id)
{
    for (const auto &r : w.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}

// Forwards to the simulator's radio and remembers every command it was given.
class RecordingSink : public CommandSink
{
public:
    explicit RecordingSink(std::shared_ptr<CommandSink> inner) : m_inner(std::move(inner)) {}
    QString sinkName() const override { return QStringLiteral("recording"); }
    void sendCommands(const std::vector<RobotCommand> &commands) override
    {
        sent.insert(sent.end(), commands.begin(), commands.end());
        m_inner->sendCommands(commands);
    }
    std::vector<RobotTelemetry> takeTelemetry() override { return m_inner->takeTelemetry(); }
    std::vector<RobotCommand> sent;

private:
    std::shared_ptr<CommandSink> m_inner;
};

} // namespace

class TestOurTeam : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void onlyOurRobotsAreCommandedAndShown()
    {
        auto session = std::make_shared<sim::SimulationSession>(bothTeams());
        EngineConfig config;
        config.ourTeam = Team::Yellow;
        Engine engine(config);
        engine.useSimulation(session);
        auto recorder = std::make_shared<RecordingSink>(session);
        engine.setSink(recorder);
        QSignalSpy messages(&engine, &Engine::message);
        engine.runFor(0.2);

        const auto blueStart = *truthOf(session->truth(), kBlue0);
        engine.setIntent(GoToIntent{kYellow0, {{0.5, -1.0}, std::nullopt}});
        // The other team's robots take no task: refused with a message.
        engine.setIntent(GoToIntent{kBlue0, {{0.0, 0.0}, std::nullopt}});
        QCOMPARE(messages.count(), 1);
        QVERIFY(messages.first().first().toString().contains(QStringLiteral("not ours")));
        engine.runFor(3.0);

        // Ours drove; theirs stood still.
        QVERIFY((truthOf(session->truth(), kYellow0)->position_m - Eigen::Vector2d(0.5, -1.0)).norm() < 0.02);
        QVERIFY((truthOf(session->truth(), kBlue0)->position_m - blueStart.position_m).norm() < 0.005);
        // Every command that reached the sink is for a yellow robot, and both ours got theirs.
        QVERIFY(!recorder->sent.empty());
        bool y0 = false, y1 = false;
        for (const RobotCommand &c : recorder->sent) {
            QCOMPARE(c.robot.team, Team::Yellow);
            y0 = y0 || c.robot == kYellow0;
            y1 = y1 || c.robot == kYellow1;
        }
        QVERIFY(y0 && y1);
        // The blue robots' firmware never heard a command: its failsafe never released.
        QVERIFY(session->world().robot(kBlue0)->firmware().firmware().failsafeEngaged());
        QVERIFY(session->world().robot(kBlue1)->firmware().firmware().failsafeEngaged());
        QVERIFY(!session->world().robot(kYellow0)->firmware().firmware().failsafeEngaged());

        // The snapshot: rows for our robots only, both teams tracked.
        const auto snap = engine.snapshot();
        QCOMPARE(snap->ourTeam, Team::Yellow);
        for (const RobotStatus &r : snap->robots)
            QCOMPARE(r.robot.team, Team::Yellow);
        QVERIFY(snap->robot(kYellow0) && snap->robot(kYellow0)->arrived);
        QVERIFY(snap->tracked.robot(kBlue0) && snap->tracked.robot(kBlue1));
    }

    void switchingTeamsMovesTheCommands()
    {
        auto session = std::make_shared<sim::SimulationSession>(bothTeams());
        Engine engine; // blue by default
        engine.useSimulation(session);
        auto recorder = std::make_shared<RecordingSink>(session);
        engine.setSink(recorder);
        engine.runFor(0.2);
        for (const RobotCommand &c : recorder->sent)
            QCOMPARE(c.robot.team, Team::Blue);
        EngineConfig yellow = engine.config();
        yellow.ourTeam = Team::Yellow;
        engine.setConfig(yellow);
        recorder->sent.clear();
        engine.runFor(0.2);
        QVERIFY(!recorder->sent.empty());
        for (const RobotCommand &c : recorder->sent)
            QCOMPARE(c.robot.team, Team::Yellow);
    }

    void ourSideFollowsTheReferee()
    {
        EngineConfig config;
        config.ourTeam = Team::Yellow;
        config.ourSide = FieldSide::Negative;
        std::optional<net::RefereeState> referee;
        QCOMPARE(WorldStage::ourSide(config, referee), FieldSide::Negative);
        referee.emplace();
        QCOMPARE(WorldStage::ourSide(config, referee), FieldSide::Negative); // the referee has not said
        referee->blueTeamOnPositiveHalf = true;                               // blue +x: yellow −x
        QCOMPARE(WorldStage::ourSide(config, referee), FieldSide::Negative);
        referee->blueTeamOnPositiveHalf = false;
        QCOMPARE(WorldStage::ourSide(config, referee), FieldSide::Positive);
        config.ourTeam = Team::Blue;
        QCOMPARE(WorldStage::ourSide(config, referee), FieldSide::Negative);

        // …and reaches every stage through the World the engine builds.
        auto session = std::make_shared<sim::SimulationSession>(bothTeams());
        EngineConfig yellow;
        yellow.ourTeam = Team::Yellow;
        Engine engine(yellow);
        engine.useSimulation(session);
        engine.applyReferee(*referee); // blue on the negative half: yellow defends +x
        engine.runFor(0.1);
        QCOMPARE(engine.snapshot()->ourSide, FieldSide::Positive);
    }

    void grSimSinkGetsOnlyOurTeam()
    {
        auto session = std::make_shared<sim::SimulationSession>(bothTeams());
        EngineConfig config;
        config.ourTeam = Team::Yellow;
        Engine engine(config);
        engine.useSimulation(session); // detections from the simulator…
        QUdpSocket grSim;               // …commands to a grSim on loopback
        QVERIFY(grSim.bind(QHostAddress::LocalHost, freeLoopbackPort()));
        net::GrSimSink::Options o;
        o.target = net::UdpEndpoint{QHostAddress::LocalHost, grSim.localPort(), {}};
        auto sink = std::make_shared<net::GrSimSink>(o);
        engine.setSink(sink);
        engine.setIntent(GoToIntent{kYellow0, {{0.5, -1.0}, std::nullopt}});
        int packets = 0;
        std::set<int> ids;
        for (int i = 0; i < 60; ++i) {
            engine.runFor(1.0 / 60.0);
            QCoreApplication::processEvents();
            while (grSim.hasPendingDatagrams()) {
                QByteArray d(static_cast<int>(grSim.pendingDatagramSize()), '\0');
                grSim.readDatagram(d.data(), d.size());
                grSim_Packet p;
                QVERIFY(p.ParseFromArray(d.constData(), d.size()));
                QVERIFY(p.has_commands());
                QVERIFY(p.commands().isteamyellow()); // never a packet for blue
                for (const auto &c : p.commands().robot_commands())
                    ids.insert(static_cast<int>(c.id()));
                ++packets;
            }
        }
        QVERIFY2(packets > 10, qPrintable(QString::number(packets)));
        QCOMPARE(ids, (std::set<int>{0, 1}));
    }

    void radioSinkGetsOnlyOurTeam()
    {
        // Detections from one simulator; commands over a pseudo-terminal to a
        // second world with both teams' firmware, as a real XBee would carry them.
        auto session = std::make_shared<sim::SimulationSession>(bothTeams());
        EngineConfig config;
        config.ourTeam = Team::Yellow;
        Engine engine(config);
        engine.useSimulation(session);
        sim::PseudoTerminal pty; // the project's own pty pair (the field emulator's radio line)
        QString ptyError;
        QVERIFY2(pty.open(&ptyError), qPrintable(ptyError));
        sim::WorldSimulator far;
        for (RobotId id : {kBlue0, kBlue1, kYellow0, kYellow1})
            far.addRobot(id, {0.0, 0.0}, 0.0);
        net::XBeeSerialLink::Options o;
        o.portName = pty.slavePath();
        o.baud = 230400;
        auto link = std::make_shared<net::XBeeSerialLink>(o, [&] { return session->time(); });
        QString error;
        QVERIFY2(link->start(&error), qPrintable(error));
        engine.setSink(link);
        engine.setIntent(GoToIntent{kYellow0, {{0.5, -1.0}, std::nullopt}});
        for (int i = 0; i < 60; ++i) {
            engine.runFor(1.0 / 60.0);
            for (int k = 0; k < 3; ++k)
                QCoreApplication::processEvents();
            const std::vector<std::uint8_t> bytes = pty.read();
            far.stationTransmit(bytes.data(), bytes.size());
            far.advance(1.0 / 60.0);
            (void)far.stationReceive();
        }
        // Yellow's firmware is being driven; blue's never heard a command.
        QVERIFY(!far.robot(kYellow0)->firmware().firmware().failsafeEngaged());
        QVERIFY(!far.robot(kYellow1)->firmware().firmware().failsafeEngaged());
        QVERIFY(far.robot(kBlue0)->firmware().firmware().failsafeEngaged());
        QVERIFY(far.robot(kBlue1)->firmware().firmware().failsafeEngaged());
        link->stop();
    }
};

QTEST_GUILESS_MAIN(TestOurTeam)
#include "tst_ourteam.moc"
