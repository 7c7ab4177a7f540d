// The planner and its obstacles: clearances by hand, a robot on the straight
// path forces a detour that is free against the obstacle's predicted motion
// (checked every millisecond, independently of the planner's time steps),
// defense areas, our earlier-planned robots, the braking fallback when boxed
// in, back to direct once free, determinism for a seed.
#include "motion/TrajectoryPlanner.h"

#include "core/Angle.h"
#include "core/FieldGeometry.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace ssl::motion;

namespace {
using Planner = TrajectoryPlanner;

// Smallest distance between the robot's centre and the obstacle's predicted
// centre over the whole trajectory, every millisecond.
double closestApproach(const PlannedTrajectory &t, const ObstacleSet::MovingCircle &o, double until_s)
{
    double best = 1e9;
    for (double s = 0.0; s <= until_s; s += 1e-3)
        best = std::min(best, (t.position(s) - (o.position_m + o.velocity_mps * s)).norm() - o.radiusGrowth_mps * s);
    return best;
}

Planner::Config wideHorizon()
{
    Planner::Config c;
    c.horizon_s = 4.0;
    return c;
}
} // namespace

class TestTrajectoryPlanner : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void clearancesByHand()
    {
        ObstacleSet o;
        o.addCircle({{1.0, 0.0}, 0.5, std::nullopt});
        QVERIFY(std::abs(o.clearance({3.0, 0.0}, 0.0, 0.1) - 1.4) < 1e-12);
        o.clear();
        o.addMovingCircle({{0.0, 0.0}, {1.0, 0.0}, 0.2, 0.1, 0.0, 0.0});
        // At t = 2: centre (2, 0), radius 0.4; from (2, 1) with r = 0.1: 1 − 0.4 − 0.1.
        QVERIFY(std::abs(o.clearance({2.0, 1.0}, 2.0, 0.1) - 0.5) < 1e-12);
        o.clear();
        o.addRectangle({{0.0, 0.0}, {1.0, 2.0}});
        QVERIFY(std::abs(o.clearance({4.0, 6.0}, 0.0, 0.0) - 5.0) < 1e-12); // corner (1, 2): 3-4-5
        QVERIFY(std::abs(o.clearance({0.5, 0.3}, 0.0, 0.0) + 0.3) < 1e-12); // inside, 0.3 from the edge
        o.clear();
        o.setBoundary({{-2.0, -1.0}, {2.0, 1.0}});
        QVERIFY(std::abs(o.clearance({1.5, 0.0}, 0.0, 0.1) - 0.4) < 1e-12);
        QVERIFY(o.clearance({2.5, 0.0}, 0.0, 0.0) < 0.0);
    }

    void trajectoryObstacleOffsetAndGrowthByHand()
    {
        // A teammate's plan made 0.5 s ago: from rest at (0, 0) to (4, 0),
        // 1 m/s², 1 m/s max: at its own time 0.5 s it is at ½·1·0.5² = 0.125.
        TrajectoryLimits l;
        l.maxSpeed_mps = 1.0;
        l.maxAcceleration_mps2 = 1.0;
        l.maxDeceleration_mps2 = 1.0;
        const PlannedTrajectory t(Trajectory2D({0.0, 0.0}, {0.0, 0.0}, {4.0, 0.0}, l));
        ObstacleSet o;
        o.addTrajectory({t, 0.1, 0.2, 0.5});
        // Planning time 0 = its 0.5 s: centre (0.125, 0), radius 0.1.
        QVERIFY(std::abs(o.clearance({0.125, 1.0}, 0.0, 0.05) - (1.0 - 0.1 - 0.05)) < 1e-9);
        // Planning time 0.5 = its 1.0 s: centre (0.5, 0) (at v_max just then), radius 0.1 + 0.2·0.5.
        QVERIFY(std::abs(o.clearance({0.5, 1.0}, 0.5, 0.05) - (1.0 - 0.2 - 0.05)) < 1e-9);
        // A robot standing at (0.5, 0.3): the centre passes under it at
        // planning time 0.5 with radius 0.2 (and moves away faster than the
        // radius grows): clearance 0.3 − 0.2 − 0.05 = 0.05 > 0 for a robot of
        // radius 0.05; one of radius 0.12 is hit (0.3 < 0.2 + 0.12).
        const PlannedTrajectory stand(Trajectory2D({0.5, 0.3}, {0.0, 0.0}, {0.5, 0.3}, l));
        QVERIFY(!o.firstCollision(stand, 0.05, 2.0, 0.01, true));
        const auto hit = o.firstCollision(stand, 0.12, 2.0, 0.01, true);
        QVERIFY(hit);
        QCOMPARE(hit->kind, ObstacleSet::Kind::Trajectory);
    }

    void relativeSpeedMarginByHand()
    {
        // Two robots passing side by side, 0.25 m between centres, at 2 m/s
        // against each other (relative 4 m/s): radii 0.09 + 0.09 + 0.02 = 0.2
        // leave 0.05 m; a margin of 0.01 s per m/s asks 0.04 more (free), of
        // 0.02 s per m/s 0.08 more (hit once the ramp is full, 0.1 s in).
        TrajectoryLimits l;
        l.maxSpeed_mps = 2.0; // cruising from the start, braking only from x = 1.6
        const PlannedTrajectory mine(Trajectory2D({-2.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, l));
        ObstacleSet o;
        o.addMovingCircle({{2.0, 0.25}, {-2.0, 0.0}, 0.09, 0.0, 0.0, 0.0});
        QVERIFY(!o.firstCollision(mine, 0.11, 1.5, 0.005));
        o.setRelativeSpeedMargin(0.01);
        QVERIFY(!o.firstCollision(mine, 0.11, 1.5, 0.005));
        o.setRelativeSpeedMargin(0.02);
        const auto hit = o.firstCollision(mine, 0.11, 1.5, 0.005);
        QVERIFY(hit);
        // They pass at t = 1 s (4 m apart closing at 4 m/s); the margin is
        // hit where √(x² + 0.25²) < 0.2 + 0.08 → |x| < 0.126 m: ~31 ms before.
        QVERIFY2(hit->time_s > 0.95 && hit->time_s < 1.0, qPrintable(QString::number(hit->time_s)));
    }

    void sweptCircleAndNearTermReachByHand()
    {
        // A circle of 0.5 m swept from (0, 0) to (1, 0) (a rolling ball's path): from (0.5, 1)
        // the segment is 1 m away, from (2, 0) its end is, from (−0.3, 0.4) its start (0.5 m).
        ObstacleSet o;
        o.addCircle({{0.0, 0.0}, 0.5, Eigen::Vector2d(1.0, 0.0)});
        QVERIFY(std::abs(o.clearance({0.5, 1.0}, 0.0, 0.1) - 0.4) < 1e-12);
        QVERIFY(std::abs(o.clearance({2.0, 0.0}, 0.0, 0.1) - 0.4) < 1e-12);
        QVERIFY(std::abs(o.clearance({-0.3, 0.4}, 0.0, 0.1) + 0.1) < 1e-12);
        // A trajectory from (0.7, 2) straight down crosses the path, but
        // passes the circle at its start 0.7 m from its centre (> 0.5 + 0.1).
        const PlannedTrajectory down(Trajectory2D({0.7, 2.0}, {0.0, 0.0}, {0.7, -2.0}, TrajectoryLimits{}));
        QVERIFY(o.firstCollision(down, 0.1, 5.0, 0.01));
        ObstacleSet start;
        start.addCircle({{0.0, 0.0}, 0.5, std::nullopt});
        QVERIFY(!start.firstCollision(down, 0.1, 5.0, 0.01));
    }

    void nearTermReachGrowsThenStops()
    {
        // r0 0.09, growth 0.1 m/s, reach ½·2·t² for t < 0.3 s.
        const ObstacleSet::MovingCircle c{{0.0, 0.0}, {1.0, 0.0}, 0.09, 0.1, 2.0, 0.3};
        QVERIFY(std::abs(c.radius(0.0) - 0.09) < 1e-12);
        QVERIFY(std::abs(c.radius(0.2) - (0.09 + 0.02 + 0.04)) < 1e-12);
        QVERIFY(std::abs(c.radius(0.5) - (0.09 + 0.05)) < 1e-12); // past 0.3 s the prediction alone
        QVERIFY(std::abs(c.maxRadius(0.5) - (0.09 + 0.03 + 0.09)) < 1e-12); // its largest, just before 0.3 s
        QVERIFY(std::abs(c.maxRadius(3.0) - (0.09 + 0.3)) < 1e-12);
        // A robot standing 0.25 m beside its path (centres) is clear of the
        // prediction alone (0.09 + 0.1·t + 0.11 < 0.25 while t < 0.5 s) but
        // not of the near-term reach: at 0.2 s 0.09 + 0.02 + 0.04 + 0.11 = 0.26.
        ObstacleSet o;
        o.addMovingCircle({{-0.2, -0.25}, {1.0, 0.0}, 0.09, 0.1, 2.0, 0.3});
        const PlannedTrajectory stand(Trajectory2D({0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, TrajectoryLimits{}));
        const auto hit = o.firstCollision(stand, 0.11, 0.45, 0.005, true);
        QVERIFY(hit);
        QVERIFY(hit->time_s > 0.1 && hit->time_s < 0.3);
        ObstacleSet noReach;
        noReach.addMovingCircle({{-0.2, -0.25}, {1.0, 0.0}, 0.09, 0.1, 0.0, 0.0});
        QVERIFY(!noReach.firstCollision(stand, 0.11, 0.45, 0.005, true));
    }

    void fieldObstaclesFollowTheGeometry()
    {
        const ssl::FieldGeometry f = ssl::FieldGeometry::divisionB(); // 9 × 6, defense 1 × 2, run-off 0.3
        ObstacleSet o;
        ObstacleSet::FieldOptions opt;
        opt.goalWalls = false;
        o.addField(f, opt);
        QCOMPARE(int(o.rectangles().size()), 2);
        // Own (x < 0) defense area grown by 0.2: x ∈ [−4.7, −3.3], y ∈ [−1.2, 1.2].
        const auto &own = o.rectangles()[0];
        QVERIFY(std::abs(own.min_m.x() + 4.7) < 1e-12 && std::abs(own.max_m.x() + 3.3) < 1e-12);
        QVERIFY(std::abs(own.min_m.y() + 1.2) < 1e-12 && std::abs(own.max_m.y() - 1.2) < 1e-12);
        QVERIFY(std::abs(o.boundary()->max_m.x() - 4.8) < 1e-12 && std::abs(o.boundary()->min_m.y() + 3.3) < 1e-12);
        ObstacleSet walls;
        ObstacleSet::FieldOptions onlyWalls;
        onlyWalls.ownDefenseArea = onlyWalls.opponentDefenseArea = onlyWalls.boundary = false;
        walls.addField(f, onlyWalls);
        QCOMPARE(int(walls.rectangles().size()), 6);
        QVERIFY(walls.clearance({4.5 + 0.19, 0.0}, 0.0, 0.0) < 0.0);  // back wall at 4.68–4.70
        QVERIFY(walls.clearance({4.6, 0.0}, 0.0, 0.0) > 0.0);         // inside the goal
    }

    void emptyFieldIsDirectAndCommandsTheVelocityAtTheLatency()
    {
        Planner p(1);
        Planner::Request r;
        r.position_m = {-2.0, 0.0};
        r.goal_m = {2.0, 1.0};
        r.latency_s = 0.1;
        const auto plan = p.plan(r, ObstacleSet{});
        QCOMPARE(plan.state, Planner::State::Direct);
        QVERIFY(!plan.subDestination_m);
        const Trajectory2D direct(r.position_m, r.velocity_mps, r.goal_m, r.limits);
        QVERIFY(std::abs(plan.timeToTarget_s - direct.totalTime()) < 1e-12);
        // 0.1 s from rest at 4 m/s² along the line: 0.4 m/s towards the goal.
        const Eigen::Vector2d expected = Eigen::Vector2d(4.0, 1.0).normalized() * 0.4;
        QVERIFY((plan.commandVelocity_mps - expected).norm() < 1e-9);
        QCOMPARE(plan.candidatesChecked, 1);
    }

    void opponentOnTheStraightPathForcesAFreeDetour()
    {
        Planner p(42, wideHorizon());
        Planner::Request r;
        r.position_m = {-2.0, 0.0};
        r.goal_m = {2.0, 0.0};
        // An opponent crossing the line: at t ≈ 1.3 s (when we would pass x = 0) it is there.
        const ObstacleSet::MovingCircle opp{{0.0, -0.65}, {0.0, 0.5}, 0.09, 0.05, 0.0, 0.0};
        ObstacleSet o;
        o.addMovingCircle(opp);
        const double need = 0.09 + p.config().robotRadius_m; // touching distance
        QVERIFY(closestApproach(PlannedTrajectory(Trajectory2D(r.position_m, {0, 0}, r.goal_m, r.limits)), opp, 3.0) < need);
        const auto plan = p.plan(r, o);
        QCOMPARE(plan.state, Planner::State::Detour);
        QVERIFY(plan.directHit && plan.directHit->time_s > 0.5 && plan.directHit->time_s < 2.0);
        QVERIFY(plan.directHit->kind == ObstacleSet::Kind::MovingCircle && plan.directHit->index == 0);
        QVERIFY(plan.subDestination_m);
        QVERIFY((plan.trajectory.finalPosition() - r.goal_m).norm() < 1e-9);
        QVERIFY(closestApproach(plan.trajectory, opp, plan.trajectory.totalTime()) >= need);
        QVERIFY(plan.timeToTarget_s >= Trajectory2D(r.position_m, {0, 0}, r.goal_m, r.limits).totalTime());
        QVERIFY(plan.timeToTarget_s < 4.0);
        // The detour keeps the limits, and its velocity is continuous at the switch.
        for (double s = 0.0; s <= plan.trajectory.totalTime(); s += 1e-3)
            QVERIFY(plan.trajectory.velocity(s).norm() <= r.limits.maxSpeed_mps + 1e-9);
        const double ts = plan.trajectory.switchTime_s();
        QVERIFY((plan.trajectory.velocity(ts - 1e-9) - plan.trajectory.velocity(ts)).norm() < 1e-6);
        // Next frame the opponent has gone: straight back to direct.
        const auto free = p.plan(r, ObstacleSet{});
        QCOMPARE(free.state, Planner::State::Direct);
    }

    void ourEarlierPlannedRobotIsAvoided()
    {
        // Robot A crosses first (planned first); B's direct path meets A's trajectory.
        Planner a(1, wideHorizon()), b(2, wideHorizon());
        Planner::Request ra;
        ra.position_m = {0.0, -2.0};
        ra.goal_m = {0.0, 2.0};
        const auto planA = a.plan(ra, ObstacleSet{});
        Planner::Request rb;
        rb.position_m = {-2.0, 0.0};
        rb.goal_m = {2.0, 0.0};
        ObstacleSet o;
        o.addTrajectory({planA.trajectory, 0.09});
        const auto planB = b.plan(rb, o);
        QVERIFY(planB.state != Planner::State::Direct);
        QCOMPARE(planB.state, Planner::State::Detour);
        double closest = 1e9;
        for (double s = 0.0; s <= planB.trajectory.totalTime(); s += 1e-3)
            closest = std::min(closest, (planB.trajectory.position(s) - planA.trajectory.position(s)).norm());
        QVERIFY(closest >= 0.09 + 0.09);
    }

    void defenseAreasAreRespected()
    {
        const ssl::FieldGeometry f = ssl::FieldGeometry::divisionB();
        ObstacleSet::FieldOptions opt; // own goal at x < 0, margin 0.2
        ObstacleSet o;
        o.addField(f, opt);
        Planner p(3, wideHorizon());
        Planner::Request r;
        r.position_m = {-3.25, 1.6};
        r.goal_m = {-3.25, -1.6}; // straight down passes 0.05 m beside the grown area: the robot (0.09 + 0.02) would touch it
        const auto plan = p.plan(r, o);
        QCOMPARE(plan.state, Planner::State::Detour);
        const auto &area = o.rectangles()[0];
        for (double s = 0.0; s <= plan.trajectory.totalTime(); s += 1e-3) {
            const Eigen::Vector2d q = plan.trajectory.position(s);
            // Distance to the grown area by hand: it lies at x ≤ −3.3.
            const bool besideArea = q.y() > area.min_m.y() && q.y() < area.max_m.y();
            if (besideArea)
                QVERIFY2(q.x() - area.max_m.x() >= 0.09, qPrintable(QString("t %1 x %2").arg(s).arg(q.x())));
        }
        // Our goalie may go in: direct.
        ObstacleSet goalie;
        opt.ownDefenseArea = false;
        goalie.addField(f, opt);
        Planner g(3, wideHorizon());
        QCOMPARE(g.plan(r, goalie).state, Planner::State::Direct);
    }

    void boxedInBrakesAndStopsBeforeAnyCollision()
    {
        // 16 robots on a 0.5 m ring: gaps of 0.016 m, nothing gets out.
        ObstacleSet o;
        for (int i = 0; i < 16; ++i) {
            const double a = 2.0 * M_PI * i / 16.0;
            o.addCircle({{0.5 * std::cos(a), 0.5 * std::sin(a)}, 0.09, std::nullopt});
        }
        Planner p(4);
        Planner::Request r;
        r.velocity_mps = {1.0, 0.0};
        r.goal_m = {3.0, 0.0};
        r.latency_s = 0.05;
        const auto plan = p.plan(r, o);
        QCOMPARE(plan.state, Planner::State::Braking);
        // The direct trajectory, every sample (along the path and round the
        // robot), then braking and waiting.
        QCOMPARE(plan.candidatesChecked, 2 + p.config().samples + p.config().aroundSamples);
        // Full braking at 5 m/s²: stops after 0.2 s on (0.1, 0); the ring is 0.3 m away.
        QVERIFY(std::abs(plan.trajectory.totalTime() - 0.2) < 1e-9);
        QVERIFY((plan.trajectory.finalPosition() - Eigen::Vector2d(0.1, 0.0)).norm() < 1e-9);
        QVERIFY((plan.commandVelocity_mps - Eigen::Vector2d(0.75, 0.0)).norm() < 1e-9);
        QVERIFY(!o.firstCollision(plan.trajectory, 0.11, 2.0, 1e-3));
    }

    void standingInAnOpponentsWayEvadesInsteadOfWaiting()
    {
        // Our robot at rest at the centre of a closed ring of static circles
        // (radius 1.5 m, 40 circles: 0.056 m gaps, no way out, no candidate
        // is free); its goal outside. An opponent comes straight down −y at
        // 1 m/s from 0.7 m away. Braking and waiting at the centre is hit
        // when the gap closes, (0.7 − 0.09 − 0.11) / 1 = 0.5 s; a candidate
        // towards the goal is off the opponent's line by then (0.5 m at
        // 4 m/s²) and reaches the ring only after √(2·1.3/4) = 0.81 s.
        const auto ring = [](ObstacleSet &o) {
            for (int i = 0; i < 40; ++i) {
                const double a = 2.0 * M_PI * i / 40.0;
                o.addCircle({{1.5 * std::cos(a), 1.5 * std::sin(a)}, 0.09, std::nullopt});
            }
        };
        ObstacleSet o;
        ring(o);
        o.addMovingCircle({{0.0, 0.7}, {0.0, -1.0}, 0.09, 0.0, 0.0, 0.0});
        Planner p(5);
        Planner::Request r;
        r.goal_m = {3.0, 0.0};
        r.latency_s = 0.05;
        const auto plan = p.plan(r, o);
        const auto waiting = o.firstCollision(PlannedTrajectory(Trajectory2D::braking(r.position_m, r.velocity_mps, r.limits)),
                                              0.11, 2.0, 1e-3, true);
        QVERIFY(waiting);
        QVERIFY(std::abs(waiting->time_s - 0.5) < 2e-3);
        QCOMPARE(plan.state, Planner::State::Detour);
        const auto hit = o.firstCollision(plan.trajectory, 0.11, 2.0, 1e-3);
        // Free (a stop off the opponent's line), or at least hit later.
        QVERIFY2(!hit || hit->time_s > waiting->time_s + 0.1, qPrintable(QString("hit at %1 s").arg(hit->time_s)));
        QVERIFY(plan.commandVelocity_mps.norm() > 0.0); // it moves now

        // Without the opponent the same robot waits: braking is free.
        ObstacleSet still;
        ring(still);
        Planner q(5);
        QCOMPARE(q.plan(r, still).state, Planner::State::Braking);
    }

    void boxedInWithAnOpponentComingEscapesOutOfItsWay()
    {
        // The closed ring of standing robots again (radius 1.5 m, 40 circles,
        // 0.056 m gaps), our robot at rest at its centre, the goal outside
        // straight ahead at (0, 3): every trajectory to the goal crosses the
        // ring, so nothing to the goal is free. An opponent comes down the
        // robot's line from the goal's side, (0, 0.8) at 1 m/s along −y:
        // braking and waiting is hit when the gap closes, (0.8 − 0.09 − 0.11)
        // / 1 = 0.6 s. Out of its line is free for good: standing 0.3 m to
        // the side keeps 0.3 − 0.2 = 0.1 m from the opponent's path and
        // 1.2 − 0.2 m from the ring. So the plan must be a stop inside the
        // ring, clear of both over the whole horizon and after, checked every
        // millisecond against the opponent's own motion.
        ObstacleSet o;
        std::vector<Eigen::Vector2d> ring;
        for (int i = 0; i < 40; ++i) {
            const double a = 2.0 * M_PI * i / 40.0;
            ring.push_back({1.5 * std::cos(a), 1.5 * std::sin(a)});
            o.addCircle({ring.back(), 0.09, std::nullopt});
        }
        const ObstacleSet::MovingCircle opponent{{0.0, 0.8}, {0.0, -1.0}, 0.09, 0.0, 0.0, 0.0};
        o.addMovingCircle(opponent);
        Planner::Request r;
        r.goal_m = {0.0, 3.0};
        r.latency_s = 0.05;
        const double radius = 0.09 + 0.02; // the planner's robot radius plus margin
        const auto waiting = o.firstCollision(
            PlannedTrajectory(Trajectory2D::braking(r.position_m, r.velocity_mps, r.limits)), radius, 2.0, 1e-3, true);
        QVERIFY(waiting);
        // (over a 2 s horizon the checks are 5 ms apart: kMaxSteps)
        QVERIFY2(std::abs(waiting->time_s - 0.6) < 6e-3, qPrintable(QString("hit at %1 s").arg(waiting->time_s)));

        Planner::Config escapes;
        escapes.escapeDirections = 8;
        Planner p(5, escapes);
        const auto plan = p.plan(r, o);
        QCOMPARE(plan.state, Planner::State::Detour);
        QVERIFY(plan.subDestination_m);
        const Eigen::Vector2d end = plan.trajectory.finalPosition();
        QVERIFY2(end.norm() < 1.5 - 0.09 - radius, qPrintable(QString("ends at %1 m").arg(end.norm()))); // it stops inside
        double closestOpponent = 1e9, closestRing = 1e9;
        for (double t = 0.0; t <= 3.0; t += 1e-3) {
            const Eigen::Vector2d q = plan.trajectory.position(t);
            closestOpponent = std::min(closestOpponent, (q - (opponent.position_m + opponent.velocity_mps * t)).norm());
            for (const auto &c : ring)
                closestRing = std::min(closestRing, (q - c).norm());
        }
        QVERIFY2(closestOpponent >= 0.09 + radius, qPrintable(QString("opponent %1 m").arg(closestOpponent)));
        QVERIFY2(closestRing >= 0.09 + radius, qPrintable(QString("ring %1 m").arg(closestRing)));
        QVERIFY(std::abs(plan.commandVelocity_mps.x()) > 0.0); // it moves off the line now

        // Without the stops round the robot (the default) the planner can
        // only choose among ways to the goal: all of them run into the ring
        // or the opponent within the horizon.
        Planner q(5);
        const auto old = q.plan(r, o);
        QVERIFY(o.firstCollision(old.trajectory, radius, 2.0, 1e-3, true));
    }

    void withinTheMarginNeverIntoTouching()
    {
        // The cause of most teammate contacts on the crowd crossing: a robot
        // within the safety margin of another (not touching) was allowed
        // 2 cm deeper while getting away — as deep as touching. Here an
        // opponent 0.195 m away (touching: < 0.18) comes at 0.3 m/s; our
        // robot, at rest, is sent to goals all round. Replanned every frame,
        // following its plan exactly, checked every millisecond: with the
        // contact margin set, never touching; without it, some goal touches.
        const auto closest = [](double contactMargin, double goalAngle) {
            Planner planner(3);
            Planner::Request r;
            r.goal_m = 1.5 * Eigen::Vector2d(std::cos(goalAngle), std::sin(goalAngle));
            ObstacleSet::MovingCircle opponent{{0.195, 0.0}, {-0.3, 0.0}, 0.09, 0.0, 0.0, 0.0};
            double best = 1e9;
            constexpr double dt = 1.0 / 60.0;
            for (int frame = 0; frame < 60; ++frame) {
                ObstacleSet o;
                o.setContactMargin(contactMargin);
                o.addMovingCircle(opponent);
                const auto plan = planner.plan(r, o);
                for (double s = 0.0; s < dt; s += 1e-3)
                    best = std::min(best, (plan.trajectory.position(s) - (opponent.position_m + opponent.velocity_mps * s)).norm());
                r.position_m = plan.trajectory.position(dt);
                r.velocity_mps = plan.trajectory.velocity(dt);
                opponent.position_m += opponent.velocity_mps * dt;
            }
            return best;
        };
        const double margin = Planner::Config{}.safetyMargin_m;
        double guarded = 1e9, unguarded = 1e9;
        for (int k = 0; k < 16; ++k) {
            const double angle = 2.0 * ssl::kPi * k / 16;
            guarded = std::min(guarded, closest(margin, angle));
            unguarded = std::min(unguarded, closest(0.0, angle));
        }
        QVERIFY2(guarded >= 0.18, qPrintable(QString("closest centres %1 m").arg(guarded)));
        QVERIFY2(unguarded < 0.18, qPrintable(QString("without the guard: closest %1 m").arg(unguarded)));
        qInfo("within the margin: closest centres %.4f m guarded, %.4f m without", guarded, unguarded);
    }

    void startingInsideAnObstacleMayLeaveIt()
    {
        ObstacleSet o;
        o.addCircle({{0.0, 0.0}, 0.5, std::nullopt}); // the STOP circle around the ball; we are in it
        const PlannedTrajectory out(Trajectory2D({0.2, 0.0}, {0, 0}, {1.5, 0.0}, TrajectoryLimits{}));
        QVERIFY(!o.firstCollision(out, 0.1, 2.0, 0.01));
        const PlannedTrajectory in(Trajectory2D({0.2, 0.0}, {0, 0}, {-0.1, 0.0}, TrajectoryLimits{}));
        QVERIFY(o.firstCollision(in, 0.1, 2.0, 0.01));
        // Out, then back in: the second entry counts.
        const PlannedTrajectory back(Trajectory2D({0.2, 0.0}, {0, 0}, {1.5, 0.0}, TrajectoryLimits{}), 1.0,
                                     Trajectory2D({1.5, 0.0}, {0, 0}, {0.45, 0.0}, TrajectoryLimits{}));
        QVERIFY(o.firstCollision(back, 0.1, 4.0, 0.01));
        // The way out may pass round the ball up to 1 cm closer than it
        // started (a robot beside the ball, the way past it): 4 mm closer
        // is let through, 3.6 cm is not.
        const auto closest = [](const PlannedTrajectory &t) {
            double d = 1e9;
            for (double s = 0.0; s <= t.totalTime(); s += 1e-3)
                d = std::min(d, t.position(s).norm());
            return d;
        };
        const PlannedTrajectory round(Trajectory2D({0.2, 0.0}, {0, 0}, {-0.1, 1.5}, TrajectoryLimits{}));
        const PlannedTrajectory past(Trajectory2D({0.2, 0.0}, {0, 0}, {-0.5, 1.0}, TrajectoryLimits{}));
        QVERIFY2(closest(round) > 0.19 && closest(round) < 0.2 - 1e-3, qPrintable(QString::number(closest(round))));
        QVERIFY2(closest(past) < 0.18, qPrintable(QString::number(closest(past))));
        QVERIFY(!o.firstCollision(round, 0.1, 2.0, 0.01));
        QVERIFY(o.firstCollision(past, 0.1, 2.0, 0.01));
    }

    void pushedByAnOpponentGetsAway()
    {
        // An opponent touching us from behind (centres 0.2 m apart, radii
        // 0.1 and 0.11 with the margin: 1 cm in) keeps driving into us at
        // 0.8 m/s. Moving away at 1 m/s already, the escape is free.
        // From rest at 4 m/s² the gap first shrinks by 0.8t − 2t², and the
        // 2 cm of slack are used up at t = 0.0268 s: caught. Standing still
        // (braking and waiting) is hit once 0.8t > 0.02, at 0.025 s.
        ObstacleSet o;
        o.addMovingCircle({{-0.2, 0.0}, {0.8, 0.0}, 0.1, 0.0, 0.0, 0.0});
        const TrajectoryLimits lim;
        const PlannedTrajectory away(Trajectory2D({0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, lim));
        QVERIFY(!o.firstCollision(away, 0.11, 2.0, 0.005));
        const PlannedTrajectory standingStart(Trajectory2D({0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}, lim));
        const auto caught = o.firstCollision(standingStart, 0.11, 2.0, 0.005);
        QVERIFY(caught);
        // 2 cm deeper when 0.8t − 2t² = 0.02: t = 0.0276 s (the first check at or after it).
        QVERIFY(caught->time_s > 0.025 && caught->time_s < 0.035);
        const PlannedTrajectory waiting(Trajectory2D::braking({0.0, 0.0}, {0.0, 0.0}, lim));
        const auto hit = o.firstCollision(waiting, 0.11, 2.0, 0.005, true);
        QVERIFY(hit);
        QVERIFY(hit->time_s < 0.031); // the first check after 0.025 s
        // A slower pusher (0.3 m/s) lets a standing start get away: the gap
        // shrinks by at most 0.3t − 2t² at t = 0.075 s, 0.011 m < 2 cm.
        ObstacleSet slow;
        slow.addMovingCircle({{-0.2, 0.0}, {0.3, 0.0}, 0.1, 0.0, 0.0, 0.0});
        QVERIFY(!slow.firstCollision(standingStart, 0.11, 2.0, 0.005));
    }

    void badInputStopsWithTheFieldNamed()
    {
        Planner p(1);
        Planner::Request r;
        r.velocity_mps = {1.0, 0.0};
        r.goal_m = {std::nan(""), 0.0};
        auto plan = p.plan(r, ObstacleSet{});
        QCOMPARE(QString(plan.inputError), QString("goal_m"));
        QCOMPARE(plan.state, Planner::State::Braking);
        QVERIFY(plan.commandVelocity_mps.norm() <= 1.0); // braking, never speeding up
        r.goal_m = {1.0, 0.0};
        r.limits.maxSpeed_mps = 0.0;
        plan = p.plan(r, ObstacleSet{});
        QCOMPARE(QString(plan.inputError), QString("limits"));
        r.limits = {};
        r.position_m.x() = std::numeric_limits<double>::infinity();
        plan = p.plan(r, ObstacleSet{});
        QCOMPARE(QString(plan.inputError), QString("position_m"));
        QVERIFY(plan.commandVelocity_mps.isZero());
        r.position_m.x() = 0.0;
        QVERIFY(!p.plan(r, ObstacleSet{}).inputError);
    }

    void sixRobotsSwapSidesWithoutContact()
    {
        // Six of our robots cross through the centre to the opposite corners
        // of a 4 × 2.5 m box, planned every frame in priority order (earlier
        // robots as trajectories, later ones at constant velocity), each
        // following its plan exactly. Contact = centres closer than 2 × 0.09 m,
        // checked every millisecond.
        constexpr int n = 6;
        constexpr double dt = 1.0 / 60.0;
        std::vector<Planner> planners;
        std::vector<Planner::Request> robots(n);
        for (int i = 0; i < n; ++i) {
            planners.emplace_back(static_cast<std::uint32_t>(i + 1));
            robots[size_t(i)].position_m = {-2.0, -1.25 + 0.5 * i};
            robots[size_t(i)].goal_m = {2.0, 1.25 - 0.5 * i};
        }
        std::vector<Planner::Plan> plans(n);
        double closest = 1e9;
        int frame = 0;
        bool allArrived = false;
        for (; frame < 600 && !allArrived; ++frame) {
            for (size_t i = 0; i < n; ++i) {
                ObstacleSet o;
                for (size_t j = 0; j < n; ++j) {
                    if (j < i)
                        o.addTrajectory({plans[j].trajectory, 0.09});
                    else if (j > i)
                        o.addMovingCircle({robots[j].position_m, robots[j].velocity_mps, 0.09, 0.0, 0.0, 0.0});
                }
                plans[i] = planners[i].plan(robots[i], o);
            }
            for (double s = 0.0; s < dt; s += 1e-3)
                for (size_t i = 0; i < n; ++i)
                    for (size_t j = i + 1; j < n; ++j)
                        closest = std::min(closest, (plans[i].trajectory.position(s) - plans[j].trajectory.position(s)).norm());
            allArrived = true;
            for (size_t i = 0; i < n; ++i) {
                robots[i].position_m = plans[i].trajectory.position(dt);
                robots[i].velocity_mps = plans[i].trajectory.velocity(dt);
                allArrived = allArrived && (robots[i].position_m - robots[i].goal_m).norm() < 0.005;
            }
        }
        QVERIFY2(closest >= 0.18, qPrintable(QString("closest %1 m").arg(closest)));
        QVERIFY2(allArrived, qPrintable(QString("after %1 frames").arg(frame)));
        qInfo("six robots swapped sides in %.2f s, closest centres %.3f m", frame * dt, closest);
    }

    void sameSeedSamePlans()
    {
        auto run = [](std::uint32_t seed) {
            Planner p(seed);
            std::vector<Eigen::Vector2d> subs;
            Planner::Request r;
            r.position_m = {-3.0, 0.2};
            r.goal_m = {3.0, 0.0};
            for (int frame = 0; frame < 60; ++frame) {
                ObstacleSet o;
                for (int k = 0; k < 5; ++k)
                    o.addMovingCircle({{-1.0 + k, 0.8 * std::sin(0.1 * frame + k)}, {0.0, 0.3}, 0.09, 0.1, 0.0, 0.0});
                const auto plan = p.plan(r, o);
                subs.push_back(plan.subDestination_m.value_or(Eigen::Vector2d(1e9, 1e9)));
                r.position_m = plan.trajectory.position(1.0 / 60.0);
                r.velocity_mps = plan.trajectory.velocity(1.0 / 60.0);
            }
            return subs;
        };
        const auto a = run(9), b = run(9);
        QCOMPARE(a.size(), b.size());
        int detours = 0;
        for (size_t i = 0; i < a.size(); ++i) {
            QVERIFY(a[i] == b[i]); // bit for bit
            detours += a[i].x() < 1e8 ? 1 : 0;
        }
        QVERIFY(detours > 0); // the comparison covered sampled sub-destinations
    }
};

QTEST_APPLESS_MAIN(TestTrajectoryPlanner)
#include "tst_trajectoryplanner.moc"
