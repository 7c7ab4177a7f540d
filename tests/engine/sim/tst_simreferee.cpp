// The station's referee, rule by rule, on hand-made truths and events
// (division B: 9 × 6 m, defense areas 1 × 2 m, goal 1 m; blue defends −x).
// Every expected position is worked out by hand from the rules' figures.
#include "sim/SimReferee.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::sim;
using Command = net::RefereeState::Command;
using Stage = net::RefereeState::Stage;

namespace {

struct Scene
{
    WorldTruth truth;
    Scene &at(double t)
    {
        truth.time_s = t;
        return *this;
    }
    Scene &ball(double x, double y, double vx = 0.0, double vy = 0.0, double z = 0.0215)
    {
        BallTruth b;
        b.position_m = {x, y, z};
        b.velocity_mps = {vx, vy, 0.0};
        truth.ball = b;
        return *this;
    }
    Scene &robot(Team team, int id, double x, double y, double vx = 0.0, double vy = 0.0)
    {
        for (RobotTruth &r : truth.robots)
            if (r.robot == RobotId{team, id}) {
                r.position_m = {x, y};
                r.velocity_mps = {vx, vy};
                return *this;
            }
        RobotTruth r;
        r.robot = {team, id};
        r.position_m = {x, y};
        r.velocity_mps = {vx, vy};
        truth.robots.push_back(r); // radius 0.09 m
        return *this;
    }
};

SimEvent touch(Team team, int id, double rx, double ry, double bx, double by, bool kick = false,
               Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero())
{
    SimEvent e;
    e.kind = kick ? SimEvent::Kind::Kick : SimEvent::Kind::BallTouch;
    e.robot = {team, id};
    e.robotPosition_m = {rx, ry};
    e.position_m = {bx, by};
    e.ballVelocity_mps = ballVelocity;
    return e;
}

SimEvent contact(RobotId a, Eigen::Vector2d pa, Eigen::Vector2d va, RobotId b, Eigen::Vector2d pb, Eigen::Vector2d vb)
{
    SimEvent e;
    e.kind = SimEvent::Kind::RobotContact;
    e.robot = a;
    e.other = b;
    e.robotPosition_m = pa;
    e.otherPosition_m = pb;
    e.velocity_mps = va;
    e.otherVelocity_mps = vb;
    return e;
}

SimRefereeConfig config()
{
    SimRefereeConfig c = SimRefereeConfig::forDivision(false);
    c.halfDuration_s = 60.0;
    return c;
}

// Runs updates every 10 ms from `from` to `to` on the same scene.
void hold(SimReferee &ref, Scene &s, double from, double to)
{
    for (double t = from; t <= to + 1e-9; t += 0.01)
        ref.update(s.at(t).truth, {});
}

// Started, kickoff taken: the ball is in running play at t = 6 s, touched last by `last`.
SimReferee running(Scene &s, Team last = Team::Blue)
{
    SimReferee ref(config());
    s.ball(0, 0).robot(Team::Blue, 1, -1.0, 0.0).robot(Team::Yellow, 1, 1.0, 0.0);
    ref.start(0.0);
    hold(ref, s, 0.0, 5.2); // STOP 2 s, PREPARE_KICKOFF 3 s, NORMAL_START
    Q_ASSERT(ref.state().command == Command::NormalStart);
    s.ball(0.1, 0.0, 1.0, 0.0);
    ref.update(s.at(5.3).truth, {touch(last, 1, -0.1, 0.0, 0.0, 0.0, true, {1.0, 0.0})});
    Q_ASSERT(ref.ballInPlay());
    return ref;
}
} // namespace

class TestSimReferee : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void kickoffSequence()
    {
        SimReferee ref(config());
        Scene s;
        s.ball(0, 0);
        QCOMPARE(ref.state().command, Command::Halt);
        ref.start(0.0);
        QCOMPARE(ref.state().command, Command::Stop);
        QCOMPARE(ref.state().commandCounter, 1u);
        QCOMPARE(*ref.state().nextCommand, Command::PrepareKickoffBlue);
        hold(ref, s, 0.0, 1.95);
        QCOMPARE(ref.state().command, Command::Stop); // 2 s of STOP first
        hold(ref, s, 2.0, 2.05);
        QCOMPARE(ref.state().command, Command::PrepareKickoffBlue); // the ball is on the mark: no placement
        QCOMPARE(ref.state().commandCounter, 2u);
        QCOMPARE(*ref.state().nextCommand, Command::NormalStart);
        QCOMPARE(ref.state().stage, Stage::NormalFirstHalfPre);
        hold(ref, s, 2.1, 5.1);
        QCOMPARE(ref.state().command, Command::NormalStart);
        QCOMPARE(ref.state().commandCounter, 3u);
        QCOMPARE(ref.state().stage, Stage::NormalFirstHalf);
        QVERIFY(!ref.ballInPlay()); // until the ball moves 5 cm
        s.ball(0.04, 0);
        ref.update(s.at(5.2).truth, {});
        QVERIFY(!ref.ballInPlay());
        s.ball(0.06, 0);
        ref.update(s.at(5.3).truth, {});
        QVERIFY(ref.ballInPlay());
        QCOMPARE(ref.setPieces().size(), size_t(1));
        QVERIFY(ref.setPieces()[0].taken_s.has_value());
        QCOMPARE(*ref.state().blue.maxAllowedBots, 6);
        QCOMPARE(ref.state().blueTeamOnPositiveHalf, std::optional<bool>(false));
    }

    void kickoffNotTakenIsForced()
    {
        SimReferee ref(config());
        Scene s;
        s.ball(0, 0);
        ref.start(0.0);
        hold(ref, s, 0.0, 5.1);
        QCOMPARE(ref.state().command, Command::NormalStart);
        hold(ref, s, 5.2, 14.9); // not yet 10 s without the kick
        QCOMPARE(ref.state().command, Command::NormalStart);
        hold(ref, s, 14.95, 15.3);
        QCOMPARE(ref.state().command, Command::ForceStart);
        QVERIFY(ref.setPieces()[0].timedOut);
        QVERIFY(ref.ballInPlay());
    }

    void goalBetweenThePosts()
    {
        Scene s;
        SimReferee ref = running(s);
        // +x is yellow's goal (blue defends −x): fully over the line (4.5 + 0.0215), |y| < 0.5.
        s.ball(4.52, 0.45);
        ref.update(s.at(6.0).truth, {});
        QCOMPARE(ref.state().blue.score, 0); // not fully over yet
        s.ball(4.53, 0.45);
        ref.update(s.at(6.01).truth, {});
        QCOMPARE(ref.state().blue.score, 1);
        QCOMPARE(ref.state().yellow.score, 0);
        QCOMPARE(ref.state().command, Command::Stop);
        QCOMPARE(*ref.state().nextCommand, Command::PrepareKickoffYellow); // the team that conceded
        QCOMPARE(*ref.state().designatedPosition_m, Eigen::Vector2d(0.0, 0.0));
        // The ball is in the goal: yellow places it on the centre mark, then the kickoff.
        hold(ref, s, 6.02, 8.1);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        s.ball(0.1, -0.1).robot(Team::Yellow, 1, 0.5, 0.0);
        ref.update(s.at(12.0).truth, {});
        QCOMPARE(ref.state().command, Command::PrepareKickoffYellow); // 0.14 m from the mark: placed
        QCOMPARE(ref.placements().size(), size_t(1));
        // Issued 2 s after the goal (at the first update from 8.01 s on), done at 12 s.
        QVERIFY(ref.placements()[0].issued_s >= 8.01 - 1e-9 && ref.placements()[0].issued_s <= 8.04);
        QCOMPARE(*ref.placements()[0].succeeded_s, 12.0);
    }

    void overTheBarOrWideIsNoGoal()
    {
        Scene s;
        SimReferee ref = running(s);
        s.ball(4.53, 0.6); // outside the 0.5 m half width
        ref.update(s.at(6.0).truth, {});
        QCOMPARE(ref.state().blue.score, 0);
        QCOMPARE(ref.state().command, Command::Stop);
        Scene s2;
        SimReferee high = running(s2);
        s2.ball(4.53, 0.0, 0.0, 0.0, 0.2); // above the 0.155 m crossbar
        high.update(s2.at(6.0).truth, {});
        QCOMPARE(high.state().blue.score, 0);
        QCOMPARE(high.state().command, Command::Stop);
    }

    void touchLineFreeKickForTheOtherTeam()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03); // over the touch line (3 + 0.0215)
        ref.update(s.at(6.0).truth, {});
        QCOMPARE(ref.state().command, Command::Stop);
        QCOMPARE(*ref.state().nextCommand, Command::DirectFreeYellow);
        // Where it left, 0.2 m inside the touch line.
        QVERIFY((*ref.state().designatedPosition_m - Eigen::Vector2d(1.2, 2.8)).norm() < 1e-12);
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        QCOMPARE(*ref.state().nextCommand, Command::DirectFreeYellow);
        QVERIFY(ref.state().currentActionTimeLeft_s && *ref.state().currentActionTimeLeft_s > 29.0);
        // 0.16 m off: not yet; 0.10 m off, at rest, robots clear: done.
        s.ball(1.2, 2.64);
        ref.update(s.at(9.0).truth, {});
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        s.ball(1.2, 2.7).robot(Team::Yellow, 1, 1.2, 2.45); // 0.25 − 0.09 − 0.0215 = 0.14 m clear
        ref.update(s.at(9.5).truth, {});
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
    }

    void placementStillMovingOrRobotTooCloseIsNotDone()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03);
        ref.update(s.at(6.0).truth, {});
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        s.ball(1.2, 2.8, 0.3, 0.0); // rolling
        ref.update(s.at(9.0).truth, {});
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        s.ball(1.2, 2.8).robot(Team::Yellow, 1, 1.2, 2.66); // 0.14 − 0.09 − 0.0215 = 0.03 m < 0.05
        ref.update(s.at(9.1).truth, {});
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
    }

    void placementFailureIsAFoulAndTheRefereePlaces()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03);
        ref.update(s.at(6.0).truth, {});
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        const double issued = ref.placements().back().issued_s;
        hold(ref, s, 8.1, issued + 29.9);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallPlacementFailure), 0);
        hold(ref, s, issued + 30.0, issued + 30.05);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallPlacementFailure), 1);
        QCOMPARE(ref.state().command, Command::Stop);
        const auto where = ref.takeBallRelocation();
        QVERIFY(where);
        QVERIFY((*where - Eigen::Vector2d(1.2, 2.8)).norm() < 1e-12);
        QVERIFY(!ref.takeBallRelocation()); // once
        s.ball(1.2, 2.8);                   // the simulator did it
        hold(ref, s, issued + 30.1, issued + 32.2);
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
        QVERIFY(ref.placements().back().failed);
        QCOMPARE(*ref.state().yellow.fouls, 1);
    }

    // A ball behind a goal, in the 0.10 m slot between its back wall's outer
    // face (x = 4.5 + 0.18 + 0.02 = 4.70) and the field wall (4.80): no robot
    // (0.18 m) reaches it, so no team is told to place it — the referee puts
    // it on the free kick's spot itself, as a human referee would (b6 of
    // the matches: a 30 s placement nobody could do, then a foul).
    void aBallNoRobotReachesIsPlacedByTheReferee()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(4.6, 0.8); // out over the goal line beside the goal
        ref.update(s.at(6.0).truth, {});
        QCOMPARE(ref.state().command, Command::Stop);
        s.ball(4.75, 0.28); // rolled round into the slot behind the goal
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::Stop); // no BALL_PLACEMENT
        QVERIFY(ref.placements().empty());
        const auto where = ref.takeBallRelocation();
        QVERIFY(where);
        QVERIFY(std::abs(where->x()) < 4.5 && std::abs(where->y()) < 3.0); // in the field
        s.ball(where->x(), where->y()); // the simulator did it
        hold(ref, s, 8.06, 10.2);
        QVERIFY(ref.state().command == Command::DirectFreeBlue || ref.state().command == Command::DirectFreeYellow);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::BallPlacementFailure) + ref.foulCount(Team::Yellow, FoulKind::BallPlacementFailure), 0);

        // The ball goes out at `out` and comes to rest at `rest`: the
        // command 2 s later, and whether the referee moved the ball itself.
        struct After
        {
            Command command;
            bool teamPlacements, relocated;
        };
        const auto after = [](const Eigen::Vector2d &out, const Eigen::Vector2d &rest) {
            Scene scene;
            SimReferee r = running(scene, Team::Blue);
            scene.ball(out.x(), out.y());
            r.update(scene.at(6.0).truth, {});
            scene.ball(rest.x(), rest.y());
            hold(r, scene, 6.01, 8.05);
            return After{r.state().command, !r.placements().empty(), r.takeBallRelocation().has_value()};
        };
        // The same ball beside the slot's end (|y| 0.6: the side wall's outer face is at 0.52):
        // a robot reaches it from the side, so the team places it.
        const After side = after({4.6, 0.8}, {4.75, 0.6});
        QVERIFY(side.command == Command::BallPlacementBlue || side.command == Command::BallPlacementYellow);
        // In the pocket between the goal's side wall (outer face y = 0.52)
        // and the field wall, 1.4 cm and 2.5 cm off them (b9 of the
        // matches: a 30 s placement nobody could do): every way round puts a
        // robot with its front at the ball into one of the walls. In a
        // corner of the field wall the same.
        for (const After &a : {after({4.6, 0.8}, {4.775, 0.534}), after({4.6, 2.9}, {4.78, 3.28})}) {
            QCOMPARE(a.command, Command::Stop);
            QVERIFY(!a.teamPlacements);
            QVERIFY(a.relocated);
        }
    }

    // SSL rules: no placement for a ball at rest in the field within 1 m of
    // the position and 0.7 m clear of the defense areas (a ball back off the wall).
    void noPlacementForABallRestingNearItsSpot()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03); // out: yellow's free kick from (1.2, 2.8)
        ref.update(s.at(6.0).truth, {});
        s.ball(1.5, 2.1); // rebounded: 0.76 m from the spot, at rest
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
        QVERIFY(ref.placements().empty());

        Scene far;
        SimReferee ref2 = running(far, Team::Blue);
        far.ball(1.2, 3.03);
        ref2.update(far.at(6.0).truth, {});
        far.ball(1.2, 1.75); // 1.05 m away
        hold(ref2, far, 6.01, 8.05);
        QCOMPARE(ref2.state().command, Command::BallPlacementYellow);

        Scene rolling;
        SimReferee ref3 = running(rolling, Team::Blue);
        rolling.ball(1.2, 3.03);
        ref3.update(rolling.at(6.0).truth, {});
        rolling.ball(1.5, 2.1, 0.0, -0.3); // near, but rolling
        hold(ref3, rolling, 6.01, 8.05);
        QCOMPARE(ref3.state().command, Command::BallPlacementYellow);
    }

    void opponentInThePlacementsWayForMoreThanTwoSeconds()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03); // yellow places it to (1.2, 2.8)
        ref.update(s.at(6.0).truth, {});
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow);
        // Blue 0.6 m (body) beside the segment: allowed however long.
        s.robot(Team::Blue, 1, 1.2 + 0.6 + 0.09 + 0.001, 2.9);
        hold(ref, s, 8.1, 11.0);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::PlacementInterference), 0);
        // Yellow, the placing team, on the segment: its own placement.
        s.robot(Team::Yellow, 1, 1.2, 2.9);
        hold(ref, s, 11.01, 14.0);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::PlacementInterference), 0);
        // Blue 0.3 m from the segment (0.21 m body): 2 s of grace, then a foul and 10 s more.
        const double issued = ref.placements().back().issued_s;
        s.robot(Team::Yellow, 1, 1.0, 0.0).robot(Team::Blue, 1, 1.5, 2.9);
        hold(ref, s, 14.01, 15.95);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::PlacementInterference), 0);
        QVERIFY(std::abs(*ref.state().currentActionTimeLeft_s - (30.0 - (15.95 - issued))) < 0.02);
        hold(ref, s, 15.96, 18.0);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::PlacementInterference), 1);
        QVERIFY(std::abs(*ref.state().currentActionTimeLeft_s - (40.0 - (18.0 - issued))) < 0.02);
        // Out and in again: 10 s more after its own 2 s, but one foul per placement.
        s.robot(Team::Blue, 1, -1.0, 0.0);
        hold(ref, s, 18.01, 18.5);
        s.robot(Team::Blue, 1, 1.5, 2.9);
        hold(ref, s, 18.51, 21.0);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::PlacementInterference), 1);
        QCOMPARE(ref.placements().back().interferences, 2);
        QVERIFY(std::abs(*ref.state().currentActionTimeLeft_s - (50.0 - (21.0 - issued))) < 0.02);
        QCOMPARE(ref.state().command, Command::BallPlacementYellow); // the placement goes on
        // Not placed within 30 + 20 s: failed.
        hold(ref, s, 21.01, issued + 49.9);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallPlacementFailure), 0);
        hold(ref, s, issued + 49.95, issued + 50.1);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallPlacementFailure), 1);
    }

    void goalLineCornerOrGoalKick()
    {
        // Yellow (defending +x) touched last: corner kick for blue; blue did: goal kick for yellow.
        for (Team last : {Team::Yellow, Team::Blue}) {
            Scene s;
            SimReferee ref = running(s, last);
            s.ball(4.53, -1.5);
            ref.update(s.at(6.0).truth, {});
            QCOMPARE(*ref.state().nextCommand, last == Team::Yellow ? Command::DirectFreeBlue : Command::DirectFreeYellow);
            // The corner it left by, 0.2 m in from both lines: (4.3, −2.8), 1.8 m beside the defense area's 1 m band.
            QVERIFY((*ref.state().designatedPosition_m - Eigen::Vector2d(4.3, -2.8)).norm() < 1e-12);
        }
    }

    void freeKickPositionsKeepClearOfTheDefenseAreas()
    {
        SimReferee ref(config());
        // The band: x ≥ 4.5 − 1 − 1 = 2.5, |y| ≤ 1 + 1 = 2 (either end).
        QVERIFY((ref.legalFreeKickPosition({4.0, 0.5}) - Eigen::Vector2d(2.5, 0.5)).norm() < 1e-12); // 1.5 in along both: out along x
        QVERIFY((ref.legalFreeKickPosition({3.0, 1.8}) - Eigen::Vector2d(3.0, 2.0)).norm() < 1e-12); // 0.2 in along y
        QVERIFY((ref.legalFreeKickPosition({-3.0, -1.8}) - Eigen::Vector2d(-3.0, -2.0)).norm() < 1e-12);
        QVERIFY((ref.legalFreeKickPosition({0.0, 3.5}) - Eigen::Vector2d(0.0, 2.8)).norm() < 1e-12); // 0.2 m from the line
        QVERIFY((ref.legalFreeKickPosition({1.0, 1.0}) - Eigen::Vector2d(1.0, 1.0)).norm() < 1e-12);  // already legal
    }

    void defenderTouchingInItsOwnDefenseArea()
    {
        // Blue's area: x ≤ −3.5, |y| ≤ 1. A body (r 0.09) reaching in counts; the keeper (id 0) may.
        struct Case
        {
            int id;
            double x;
            bool foul;
        };
        for (const Case &c : {Case{3, -4.2, true}, Case{3, -3.45, true}, Case{3, -3.35, false}, Case{0, -4.2, false}}) {
            Scene s;
            SimReferee ref = running(s);
            s.robot(Team::Blue, c.id, c.x, 0.3);
            ref.update(s.at(6.0).truth, {touch(Team::Blue, c.id, c.x, 0.3, c.x + 0.1, 0.3)});
            QCOMPARE(ref.foulCount(Team::Blue, FoulKind::DefenderInDefenseArea), c.foul ? 1 : 0);
            QVERIFY2(ref.state().command == (c.foul ? Command::Stop : Command::NormalStart),
                     qPrintable(QStringLiteral("id %1 x %2: %3").arg(c.id).arg(c.x).arg(net::RefereeState::commandName(ref.state().command))));
            if (c.foul)
                QCOMPARE(*ref.state().nextCommand, Command::DirectFreeYellow);
        }
    }

    void attackerTouchingInTheOpponentsDefenseArea()
    {
        Scene s;
        SimReferee ref = running(s);
        ref.update(s.at(6.0).truth, {touch(Team::Blue, 2, 3.9, 0.2, 4.0, 0.2)}); // ball in yellow's area
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerInDefenseArea), 1);
        QCOMPARE(*ref.state().nextCommand, Command::DirectFreeYellow);
        QVERIFY((*ref.state().designatedPosition_m - Eigen::Vector2d(2.5, 0.2)).norm() < 1e-12);
    }

    void stopSpeedAndDistanceAfterTheGrace()
    {
        Scene s;
        SimReferee ref = running(s);
        ref.command(Command::Stop, std::nullopt, 6.0); // the operator's STOP: it lasts
        ref.update(s.at(6.0).truth, {});
        QCOMPARE(ref.state().command, Command::Stop);
        s.ball(4.3, 2.8).robot(Team::Blue, 1, 0.0, 0.0, 1.6, 0.0).robot(Team::Yellow, 1, 4.3, 2.8 - 0.55);
        ref.update(s.at(7.0).truth, {}); // within the 2 s grace
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::StopSpeed), 0);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::StopDistance), 0);
        hold(ref, s, 8.01, 8.03); // grace over: 1.6 > 1.5 m/s; body 0.55 − 0.09 = 0.46 m < 0.5 from the ball
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::StopSpeed), 1); // once while it lasts
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::StopDistance), 1);
        s.robot(Team::Blue, 1, 0.0, 0.0, 1.4, 0.0).robot(Team::Yellow, 1, 4.3, 2.8 - 0.6); // 0.51 m: fine
        ref.update(s.at(8.05).truth, {});
        s.robot(Team::Blue, 1, 0.0, 0.0, 1.6, 0.0);
        ref.update(s.at(8.06).truth, {});
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::StopSpeed), 2); // a new violation
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::StopDistance), 1);
    }

    // ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA: division B's defense area is 1 m deep
    // and 2 m wide (its front at 3.5 m, corners at |y| = 1 m); bodies of 0.09 m.
    void attackersKeepTwentyCentimetresFromTheDefenseArea()
    {
        Scene s;
        SimReferee ref = running(s);
        const double theirs = ref.state().blueTeamOnPositiveHalf.value_or(false) ? -1.0 : 1.0; // blue attacks this way
        ref.command(Command::Stop, std::nullopt, 6.0);
        s.ball(0.0, 0.0)
            .robot(Team::Blue, 1, theirs * (3.5 - 0.09 - 0.15), 0.3) // body 0.15 m in front of the area
            .robot(Team::Yellow, 1, theirs * 4.2, 0.0);              // in its own area: not an attacker
        ref.update(s.at(7.0).truth, {});
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerNearDefenseArea), 0); // grace
        hold(ref, s, 8.01, 8.03);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerNearDefenseArea), 1); // once while it lasts
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::AttackerNearDefenseArea), 0);
        // Off the corner (3.5, 1.0) diagonally: centre 0.21·√2 = 0.297 m away, body 0.207 m: fine,
        // although both 0.21 m offsets lie inside a square 0.2 + 0.09 m band.
        s.robot(Team::Blue, 1, theirs * (3.5 - 0.21), 1.0 + 0.21);
        hold(ref, s, 8.04, 8.1);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerNearDefenseArea), 1);
        s.robot(Team::Blue, 1, theirs * (3.5 - 0.17), 1.0 + 0.17); // 0.240 − 0.09 = 0.150 m
        ref.update(s.at(8.11).truth, {});
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerNearDefenseArea), 2);
        // Behind the goal line, beside the goal: 0.1 m past the line at y = 0.5.
        s.robot(Team::Blue, 1, 0.0, 2.0).robot(Team::Yellow, 1, -theirs * (4.5 + 0.1), 0.5);
        ref.update(s.at(8.12).truth, {});
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::AttackerNearDefenseArea), 1);
    }

    void attackerNearTheDefenseAreaAtAFreeKick()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        const double yellowAttacks = ref.state().blueTeamOnPositiveHalf.value_or(false) ? 1.0 : -1.0;
        s.ball(1.2, 3.03);
        ref.update(s.at(6.0).truth, {});
        s.ball(1.2, 2.8);
        hold(ref, s, 6.01, 8.05);
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
        const double issued = ref.state().commandTime_s;
        s.robot(Team::Yellow, 1, yellowAttacks * (3.5 - 0.09 - 0.1), -0.5); // body 0.1 m from blue's area
        hold(ref, s, issued + 1.0, issued + 1.9);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::AttackerNearDefenseArea), 0); // grace
        hold(ref, s, issued + 2.01, issued + 2.05);
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::AttackerNearDefenseArea), 1);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::AttackerNearDefenseArea), 0);
    }

    void collisionsAboveOnePointFiveAlongTheLine()
    {
        const RobotId b{Team::Blue, 1}, y{Team::Yellow, 1};
        const Eigen::Vector2d pa(0, 0), pb(0.18, 0);
        struct Case
        {
            Eigen::Vector2d va, vb;
            int blue, yellow;
        };
        const Case cases[] = {
            {{2.0, 0.0}, {0.0, 0.0}, 1, 0},  // 2 m/s along the line: blue, the faster
            {{1.0, 0.0}, {-0.9, 0.0}, 1, 1}, // 1.9 m/s; speeds 1.0 and 0.9 within 0.3: both
            {{1.4, 0.0}, {0.0, 0.0}, 0, 0},  // 1.4 m/s: no crash
            {{0.0, 2.0}, {0.0, 0.0}, 0, 0},  // sideways: nothing along the line
            {{0.2, 0.0}, {-1.6, 0.0}, 0, 1}, // 1.8 m/s, yellow the faster
        };
        for (const Case &c : cases) {
            Scene s;
            SimReferee ref = running(s);
            ref.update(s.at(6.0).truth, {contact(b, pa, c.va, y, pb, c.vb)});
            QCOMPARE(ref.foulCount(Team::Blue, FoulKind::Collision), c.blue);
            QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::Collision), c.yellow);
        }
        Scene s;
        SimReferee ref = running(s);
        ref.update(s.at(6.0).truth, {contact(b, pa, {3.0, 0.0}, {Team::Blue, 2}, pb, {0.0, 0.0})});
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::Collision), 0); // teammates: not a foul
    }

    void tooManyRobots()
    {
        Scene s;
        SimReferee ref = running(s);
        for (int i = 0; i < 7; ++i)
            s.robot(Team::Blue, i, -1.0, -2.0 + 0.5 * i);
        hold(ref, s, 6.0, 6.1);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::TooManyRobots), 1); // 7 > 6, counted once
        s.robot(Team::Blue, 6, -10.0, 0.0); // taken off the field
        ref.update(s.at(6.2).truth, {});
        s.robot(Team::Blue, 6, -1.0, 1.0);
        ref.update(s.at(6.3).truth, {});
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::TooManyRobots), 2);
    }

    void freeKickDistanceAndTimeout()
    {
        Scene s;
        SimReferee ref = running(s, Team::Blue);
        s.ball(1.2, 3.03);
        ref.update(s.at(6.0).truth, {});
        s.ball(1.2, 2.8);
        hold(ref, s, 6.01, 8.05); // the ball is already there: straight to the free kick
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
        const double issued = ref.state().commandTime_s;
        s.robot(Team::Blue, 1, 1.2, 2.8 - 0.3); // a defender 0.21 m from the ball
        hold(ref, s, issued + 1.0, issued + 1.5);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::FreeKickDistance), 0); // grace
        hold(ref, s, issued + 2.01, issued + 2.1);
        QCOMPARE(ref.foulCount(Team::Blue, FoulKind::FreeKickDistance), 1);
        hold(ref, s, issued + 2.2, issued + 9.9);
        QCOMPARE(ref.state().command, Command::DirectFreeYellow);
        hold(ref, s, issued + 10.0, issued + 10.05); // 10 s in division B
        QCOMPARE(ref.state().command, Command::ForceStart);
        QVERIFY(ref.setPieces().back().timedOut);
    }

    void noProgressForcesAStart()
    {
        Scene s;
        SimReferee ref = running(s);
        s.ball(1.0, 1.0);
        hold(ref, s, 5.4, 15.3);
        QCOMPARE(ref.state().command, Command::NormalStart);
        hold(ref, s, 15.4, 15.5); // 10 s without moving 5 cm
        QCOMPARE(ref.state().command, Command::Stop);
        hold(ref, s, 15.6, 17.6);
        QCOMPARE(ref.state().command, Command::ForceStart);
        QVERIFY(!ref.takeBallRelocation()); // a ball in open field stays where it is

        // Stuck 9 mm in front of a defense area (x = 3.5 in division B; b4 of
        // the matches): no team may take it there, so the referee puts it
        // 1 m off the area itself before the forced start — no team is told
        // to place it.
        s.ball(-3.491, 0.62);
        hold(ref, s, 17.7, 27.8);
        QCOMPARE(ref.state().command, Command::Stop);
        hold(ref, s, 27.9, 30.0);
        QCOMPARE(ref.state().command, Command::Stop); // no BALL_PLACEMENT
        const auto where = ref.takeBallRelocation();
        QVERIFY(where);
        // 1 m off the area (x ∈ [−4.5, −3.5], |y| ≤ 1), at least as a box grown by 1 m.
        const double off = std::max(where->x() + 3.5, std::abs(where->y()) - 1.0);
        QVERIFY2(off >= 1.0 - 1e-9, qPrintable(QStringLiteral("(%1, %2)").arg(where->x()).arg(where->y())));
        s.ball(where->x(), where->y()); // the simulator did it
        hold(ref, s, 30.01, 32.2);
        QCOMPARE(ref.state().command, Command::ForceStart);
        QVERIFY(ref.placements().empty());
    }

    void ballSpeed()
    {
        Scene s;
        SimReferee ref = running(s);
        ref.update(s.at(6.0).truth, {touch(Team::Yellow, 1, 1.0, 0, 0.9, 0, true, {-6.6, 0.0})});
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallSpeed), 1);
        ref.update(s.at(6.1).truth, {touch(Team::Yellow, 1, 1.0, 0, 0.9, 0, true, {-6.4, 0.0})});
        QCOMPARE(ref.foulCount(Team::Yellow, FoulKind::BallSpeed), 1);
    }

    void halvesHalfTimeAndSides()
    {
        Scene s;
        SimReferee ref = running(s); // 0.2 s of the 60 s half gone (from NORMAL_START at 5.1 s)
        s.ball(0.0, 0.5);
        // Keep the ball moving so nothing else happens.
        for (double t = 5.4; t < 65.5; t += 0.01) {
            s.ball(std::fmod(t, 2.0) - 1.0, 0.5);
            ref.update(s.at(t).truth, {});
        }
        QCOMPARE(ref.state().stage, Stage::NormalHalfTime);
        QCOMPARE(ref.state().command, Command::Halt);
        // The handlers' swap is asked for once, at the break.
        QVERIFY(ref.takeHalfTimeSwap());
        QVERIFY(!ref.takeHalfTimeSwap());
        hold(ref, s, 65.5, 71.0); // the 5 s break
        QVERIFY(!ref.takeHalfTimeSwap());
        QCOMPARE(ref.state().stage, Stage::NormalSecondHalfPre);
        QCOMPARE(ref.state().blueTeamOnPositiveHalf, std::optional<bool>(true));
        QCOMPARE(*ref.state().nextCommand, Command::PrepareKickoffYellow); // the other team kicks off
        QCOMPARE(ref.goalSign(Team::Blue), 1.0);
    }

    void operatorCommands()
    {
        SimReferee ref(config());
        ref.setAutomatic(false);
        QVERIFY(!ref.command(Command::BallPlacementBlue, std::nullopt, 1.0).isEmpty());
        QVERIFY(ref.command(Command::BallPlacementBlue, Eigen::Vector2d(1.0, -1.0), 1.0).isEmpty());
        QCOMPARE(ref.state().command, Command::BallPlacementBlue);
        QCOMPARE(*ref.state().designatedPosition_m, Eigen::Vector2d(1.0, -1.0));
        ref.command(Command::Halt, std::nullopt, 2.0);
        ref.command(Command::PreparePenaltyYellow, std::nullopt, 3.0);
        QCOMPARE(ref.state().command, Command::PreparePenaltyYellow);
        ref.command(Command::NormalStart, std::nullopt, 4.0);
        QCOMPARE(ref.state().commandCounter, 4u);
        ref.goal(Team::Yellow, 5.0);
        QCOMPARE(ref.state().yellow.score, 1);
        // Off: nothing automatic happens.
        Scene s;
        s.ball(4.6, 0.0);
        hold(ref, s, 5.0, 20.0);
        QCOMPARE(ref.state().command, Command::NormalStart);
        QCOMPARE(ref.state().yellow.score, 1);
        ref.setStage(Stage::NormalHalfTime, 21.0);
        QCOMPARE(ref.state().command, Command::Halt);
        QVERIFY(!ref.takeHalfTimeSwap()); // the operator's own match: nobody is carried
    }
};

QTEST_GUILESS_MAIN(TestSimReferee)
#include "tst_simreferee.moc"
