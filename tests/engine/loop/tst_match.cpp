// A simulated match: one session, one engine per team, the station's
// referee. Scripted situations (robots driven by intents, the ball put
// where a shot would take it) on the real physics and firmware; checked
// against what the rules say must follow.
#include "loop/Engine.h"
#include "loop/MatchRunner.h"
#include "sim/SimulationSession.h"

#include <QJsonArray>
#include <QtTest>

#include <algorithm>

using namespace ssl;
using namespace ssl::loop;
using Command = net::RefereeState::Command;

namespace {
MatchRunner::Setup scripted(std::uint64_t seed)
{
    MatchRunner::Setup s;
    s.blue = Playbook::Operator; // robots do only what the test tells them
    s.yellow = Playbook::Operator;
    s.duration_s = 60.0;
    s.seed = seed;
    s.teamsPlaceBall = false; // nobody would place it: the referee does
    return s;
}

// Blue 1 walks into the ball at the kickoff, then back; the same every run.
void script(MatchRunner &m)
{
    m.runFor(5.2); // STOP 2 s, PREPARE_KICKOFF_BLUE 3 s, NORMAL_START
    m.session().placeRobot({Team::Blue, 1}, {-0.3, 0.0}, 0.0);
    m.engine(Team::Blue).setIntent(GoToIntent{{Team::Blue, 1}, {{0.0, 0.0}, 0.0}});
    m.runFor(1.5);
    m.engine(Team::Blue).setIntent(GoToIntent{{Team::Blue, 1}, {{-1.0, 0.6}, 0.0}});
    m.runFor(1.0);
}
// A whole match of 20 s (two halves of 10 s, a 2 s break) with the real playbooks.
MatchRunner::Setup shortMatch(std::uint64_t seed)
{
    MatchRunner::Setup s;
    s.duration_s = 20.0;
    s.halfTimeBreak_s = 2.0;
    s.seed = seed;
    return s;
}

} // namespace

class TestMatch : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void eachTeamSeesItsOwnView()
    {
        MatchRunner m(scripted(2));
        m.runFor(1.0);
        for (Team t : {Team::Blue, Team::Yellow}) {
            const Engine &e = m.engine(t);
            QCOMPARE(e.config().ourTeam, t);
            // Every detection goes to both: 6 + 6 robots tracked by each.
            QCOMPARE(e.tracker().world(m.session().time()).robots.size(), size_t(12));
            // Telemetry only from its own robots, all six of them.
            const auto reporting = e.radio().reporting();
            QCOMPARE(reporting.size(), size_t(6));
            for (RobotId r : reporting)
                QCOMPARE(r.team, t);
            // Both engines hear the same referee.
            QVERIFY(e.referee());
            QCOMPARE(e.referee()->commandCounter, m.match().referee().state().commandCounter);
            QCOMPARE(e.referee()->command, Command::Stop);
        }
    }

    void kickoffGoalAndTheNextKickoff()
    {
        MatchRunner m(scripted(5));
        script(m);
        const sim::SimReferee &ref = m.match().referee();
        // The touch put the ball in play: the kickoff was taken, by blue.
        QVERIFY(ref.ballInPlay());
        QCOMPARE(ref.setPieces().size(), size_t(1));
        QCOMPARE(ref.setPieces()[0].team, Team::Blue);
        QVERIFY(ref.setPieces()[0].taken_s.has_value());
        QCOMPARE(ref.lastTouch()->team, Team::Blue);
        QCOMPARE(m.engine(Team::Yellow).referee()->command, Command::NormalStart);
        // A shot: the ball rolling at 2 m/s from 3 m towards yellow's goal (+x), the keeper stepped aside.
        // Yellow 5 stands on the path (0.7 of the half, y = 0): it steps aside too.
        m.session().placeRobot({Team::Yellow, 0}, {4.25, 1.5}, M_PI);
        m.session().placeRobot({Team::Yellow, 5}, {3.0, -2.0}, M_PI);
        m.session().placeBall({3.3, 0.1}, {2.0, 0.0});
        m.runFor(1.5); // 1.2 m at 2 m/s less 0.5 m/s²: over the line within 0.7 s
        QCOMPARE(ref.state().blue.score, 1);
        QCOMPARE(ref.state().yellow.score, 0);
        QCOMPARE(ref.state().command, Command::Stop);
        QCOMPARE(*ref.state().nextCommand, Command::PrepareKickoffYellow);
        QCOMPARE(m.engine(Team::Blue).referee()->blue.score, 1);
        // The referee puts the ball on the centre mark itself after 2 s of STOP ...
        m.runFor(2.5);
        const auto ball = m.session().truth().ball;
        QVERIFY(ball);
        QVERIFY2(ball->position_m.head<2>().norm() < 0.02, qPrintable(QString::number(ball->position_m.x())));
        // ... and calls yellow's kickoff 2 s later, NORMAL_START 3 s after that.
        m.runFor(2.2);
        QCOMPARE(ref.state().command, Command::PrepareKickoffYellow);
        m.runFor(3.0);
        QCOMPARE(ref.state().command, Command::NormalStart);
        const MatchResult r = m.result();
        QCOMPARE(r.blue.score, 1);
        QCOMPARE(r.blue.possession, 1.0); // only blue ever touched the ball in play
        QCOMPARE(r.blue.setPieces.at("kickoff").taken, 1);
        QCOMPARE(r.yellow.setPieces.at("kickoff").awarded, 1);
        QVERIFY(r.strategyP99_ms > 0.0);
        // The goal is listed: blue's, blue 1 touched the ball last, at the centre mark, under NORMAL_START.
        const auto goal = std::find_if(r.incidents.begin(), r.incidents.end(),
                                       [](const MatchIncident &i) { return i.kind == "goal"; });
        QVERIFY(goal != r.incidents.end());
        QCOMPARE(*goal->team, Team::Blue);
        QVERIFY(goal->robot && *goal->robot == (RobotId{Team::Blue, 1}));
        QVERIFY2(goal->position_m.norm() < 0.15, qPrintable(QString::number(goal->position_m.x())));
        QCOMPARE(goal->command, QStringLiteral("NORMAL_START"));
        QCOMPARE(std::count_if(r.incidents.begin(), r.incidents.end(), [](const MatchIncident &i) { return i.kind == "goal"; }),
                 std::ptrdiff_t(1));
    }

    void deterministicForASeed()
    {
        MatchRunner a(scripted(7)), b(scripted(7)), c(scripted(8));
        script(a);
        script(b);
        script(c);
        const sim::WorldTruth ta = a.session().truth(), tb = b.session().truth(), tc = c.session().truth();
        QCOMPARE(ta.robots.size(), tb.robots.size());
        bool differs = false;
        for (size_t i = 0; i < ta.robots.size(); ++i) {
            QCOMPARE(ta.robots[i].position_m.x(), tb.robots[i].position_m.x());
            QCOMPARE(ta.robots[i].position_m.y(), tb.robots[i].position_m.y());
            QCOMPARE(ta.robots[i].orientation_rad, tb.robots[i].orientation_rad);
            differs = differs || (ta.robots[i].position_m - tc.robots[i].position_m).norm() > 1e-9;
        }
        QCOMPARE(ta.ball->position_m.x(), tb.ball->position_m.x());
        QCOMPARE(a.session().world().eventCount(), b.session().world().eventCount());
        QCOMPARE(a.match().referee().state().commandCounter, b.match().referee().state().commandCounter);
        QVERIFY(differs); // another seed: other noise, another game
    }

    void aFailedPlacementIsListedAsAStallAndAFoul()
    {
        // Nobody places the ball (operator playbooks): once it is out over the
        // touch line, the placement runs its 30 s with the ball still — a stall
        // (> 20 s) under BALL_PLACEMENT, then the placing team's foul, with times.
        MatchRunner::Setup s = scripted(4);
        s.teamsPlaceBall = true;
        s.duration_s = 200.0; // the first half outlasts the placement
        MatchRunner m(s);
        m.runFor(5.2); // to NORMAL_START
        QCOMPARE(m.match().referee().state().command, Command::NormalStart);
        m.session().placeBall({1.0, 3.25}); // beyond the touch line (y = 3), inside the wall
        m.runFor(2.0 + 2.0 + 31.0);       // STOP hold, placement 30 s, the failure's STOP
        const MatchResult r = m.result();
        const MatchIncident *stall = nullptr, *failure = nullptr;
        for (const MatchIncident &i : r.incidents) {
            if (i.kind == "stall")
                stall = &i;
            if (i.kind == "ball_placement_failure")
                failure = &i;
        }
        QVERIFY(stall && failure);
        QVERIFY(stall->command.startsWith("BALL_PLACEMENT_"));
        QCOMPARE(failure->command, stall->command); // the foul happened under the placement
        QVERIFY(failure->team);
        QCOMPARE(stall->command, QStringLiteral("BALL_PLACEMENT_%1").arg(teamName(*failure->team).toUpper()));
        // The stall began when the placement did (STOP does not count) and
        // lasted until the failure's STOP: 30 s, a frame either way.
        QVERIFY2(std::abs(stall->duration_s - 30.0) < 0.05, qPrintable(QString::number(stall->duration_s)));
        QVERIFY(std::abs(stall->time_s + stall->duration_s - failure->time_s) < 0.05);
        QCOMPARE(r.stalls, 1);
        for (size_t k = 1; k < r.incidents.size(); ++k)
            QVERIFY(r.incidents[k - 1].time_s <= r.incidents[k].time_s);
        const auto json = r.toJson()["incidents"].toArray();
        QCOMPARE(json.size(), static_cast<int>(r.incidents.size()));
    }

    void shortMatchToTheEnd()
    {
        // A whole (short) match with the real playbooks: it ends, and the referee's
        // counts and the statistics agree with each other.
        MatchRunner m(shortMatch(3));
        const MatchResult r = m.run();
        QVERIFY(r.finished);
        QCOMPARE(m.match().referee().state().stage, net::RefereeState::Stage::PostGame);
        QCOMPARE(r.duration_s, 20.0);
        QVERIFY(r.simulated_s >= 22.0); // both halves and the break, at least
        QCOMPARE(r.blue.score, m.match().referee().state().blue.score);
        QVERIFY(std::abs(r.blue.possession + r.yellow.possession - 1.0) < 1e-9 ||
                r.blue.possession + r.yellow.possession == 0.0);
        QVERIFY(r.placementSuccesses <= r.placementAttempts);
        QCOMPARE(r.blue.playbook, Playbook::Station);
        QCOMPARE(r.yellow.playbook, Playbook::Baseline);
        // Both halves started with a kickoff: blue's, then yellow's.
        QVERIFY(r.blue.setPieces.at("kickoff").awarded >= 1);
        QVERIFY(r.yellow.setPieces.at("kickoff").awarded >= 1);
        QVERIFY(m.match().referee().state().blueTeamOnPositiveHalf.value()); // sides changed
    }

    void robotsChangeHalvesInTheBreak()
    {
        // The handlers carry every robot to the other half when the break
        // begins (mirrored through the centre spot, facing the other way), so
        // each goalie starts the second half in its own new defense area.
        MatchRunner m(shortMatch(2));
        using Stage = net::RefereeState::Stage;
        std::vector<sim::RobotTruth> before;
        double limit = 40.0;
        while (m.match().referee().state().stage != Stage::NormalHalfTime && limit > 0.0) {
            before = m.session().truth().robots;
            m.runFor(0.01);
            limit -= 0.01;
        }
        QCOMPARE(m.match().referee().state().stage, Stage::NormalHalfTime);
        const auto after = m.session().truth().robots;
        QCOMPARE(after.size(), before.size());
        QVERIFY(!before.empty());
        for (const auto &b : before) {
            const auto a = std::find_if(after.begin(), after.end(), [&](const sim::RobotTruth &r) { return r.robot == b.robot; });
            QVERIFY(a != after.end());
            // 10 ms at ≤ 3 m/s between the two looks, and a HALT stop.
            QVERIFY2((a->position_m + b.position_m).norm() < 0.05,
                     qPrintable(QStringLiteral("%1 (%2, %3) -> (%4, %5)").arg(b.robot.id).arg(b.position_m.x())
                                    .arg(b.position_m.y()).arg(a->position_m.x()).arg(a->position_m.y())));
            QVERIFY(std::abs(std::remainder(a->orientation_rad - b.orientation_rad - M_PI, 2.0 * M_PI)) < 0.1);
        }
        // The second half begins with each goalie in its own half.
        while (m.match().referee().state().stage == Stage::NormalHalfTime && limit > 0.0) {
            m.runFor(0.05);
            limit -= 0.05;
        }
        const auto &ref = m.match().referee();
        for (const auto &r : m.session().truth().robots)
            if (r.robot.id == ref.goalkeeper(r.robot.team))
                QVERIFY2(ref.goalSign(r.robot.team) * r.position_m.x() > 0.0, qPrintable(QString::number(r.position_m.x())));
    }
};

QTEST_GUILESS_MAIN(TestMatch)
#include "tst_match.moc"
