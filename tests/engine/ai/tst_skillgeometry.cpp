// The skills' geometry against hand calculations: the ball's rolling path,
// kick and chip speeds, the time to reach a point, the earliest intercept
// on a rolling ball's path (against a brute-force search with a fine step),
// the widest open part of the goal, the goalie's block point; a rolling
// ball's rollout off the walls, positions kept off it, approach directions
// that keep the robot's body out of a defense area.
#include "ai/plays/PlayGeometry.h"
#include "ai/skills/BallContact.h"
#include "ai/skills/BallFilter.h"
#include "ai/skills/BallRollout.h"
#include "ai/skills/GetBall.h"
#include "ai/skills/BallPath.h"
#include "ai/skills/GoalWindow.h"
#include "ai/skills/GoalieSkill.h"
#include "ai/skills/Intercept.h"
#include "ai/skills/KickSkill.h"
#include "ai/skills/ReachTime.h"
#include "motion/Trajectory2D.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace ssl;
using namespace ssl::ai;

namespace {
struct View
{
    FieldGeometry field = FieldGeometry::divisionB();
    tracking::TrackedWorld world;
    MatchView view() const
    {
        MatchView v;
        v.world = &world;
        v.field = &field;
        return v;
    }
    void addRobot(Team t, int id, const Eigen::Vector2d &p)
    {
        tracking::TrackedRobot r;
        r.robot = {t, id};
        r.position_m = p;
        world.robots.push_back(r);
    }
};
} // namespace

class TestSkillGeometry : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void ballPathRollsToAStop()
    {
        // 2 m/s at 0.5 m/s²: stops after 4 s, 4 m on (v²/2a).
        const BallPath p({1.0, 0.0}, {0.0, 2.0}, 0.5);
        QCOMPARE(p.stopTime(), 4.0);
        QVERIFY((p.stopPosition() - Eigen::Vector2d(1.0, 4.0)).norm() < 1e-12);
        QVERIFY((p.position(2.0) - Eigen::Vector2d(1.0, 3.0)).norm() < 1e-12); // 2·2 − 0.25·4
        QVERIFY((p.velocity(1.0) - Eigen::Vector2d(0.0, 1.5)).norm() < 1e-12);
        QVERIFY((p.position(10.0) - p.stopPosition()).norm() < 1e-12);
        // The kick slides first (3 m/s², until 5/7 of v0), then rolls: for 3 m at
        // 1.5 m/s, (1 − 25/49) v0² / 6 + ((25/49) v0² − 1.5²) / 1 = 3, so v0² = 5.25 · 49 / 29.
        QCOMPARE(BallPath::kickSpeedFor(3.0, 1.5, 0.5), std::sqrt(5.25 * 49.0 / 29.0));
        // Short and fast: it still slides on arrival, v0² = 3² + 2 · 3 · 0.5.
        QCOMPARE(BallPath::kickSpeedFor(0.5, 3.0, 0.5), std::sqrt(12.0));
    }

    void ballRolloutBouncesOffTheWall()
    {
        const FieldGeometry f = FieldGeometry::divisionB(); // walls at x ±4.8, y ±3.3
        const double r = BallRollout::kBallRadius_m, e = 0.6, a = 0.5;
        // Straight at the side wall: 2 m/s from y = 2 reaches the wall's face
        // (3.3 − r) with v² = 4 − 2a·1.2785, comes back at e·v and rests v'²/2a further.
        {
            const auto path = BallRollout::path({0.0, 2.0}, {0.0, 2.0}, f, a, e);
            QCOMPARE(path.size(), size_t(2));
            const double face = 3.3 - r, d = face - 2.0;
            const double back = e * std::sqrt(4.0 - 2.0 * a * d);
            QVERIFY((path[0] - Eigen::Vector2d(0.0, face)).norm() < 1e-9);
            QVERIFY((path[1] - Eigen::Vector2d(0.0, face - back * back / (2.0 * a))).norm() < 1e-9);
        }
        // Diagonally into the goal-line wall: reflected in x only.
        {
            const auto path = BallRollout::path({4.0, 0.0}, {1.0, 1.0}, f, a, e);
            QCOMPARE(path.size(), size_t(2));
            const double face = 4.8 - r, d = (face - 4.0) * std::sqrt(2.0); // along the 45° line
            QVERIFY((path[0] - Eigen::Vector2d(face, face - 4.0)).norm() < 1e-9);
            const double v = std::sqrt(2.0 - 2.0 * a * d) / std::sqrt(2.0); // each component
            const Eigen::Vector2d after(-e * v, v);
            const Eigen::Vector2d rest = path[0] + after.normalized() * (after.squaredNorm() / (2.0 * a));
            QVERIFY((path[1] - rest).norm() < 1e-9);
        }
        // A slow ball stops before any wall; a resting one has no path.
        QCOMPARE(BallRollout::path({0.0, 0.0}, {0.5, 0.0}, f, a, e).size(), size_t(1));
        QVERIFY(BallRollout::path({0.0, 0.0}, {0.0, 0.0}, f, a, e).empty());
    }

    void positionsKeepClearOfTheWholeRollout()
    {
        View s;
        tracking::TrackedBall b;
        b.position_m = {0.0, 2.0};
        s.world.ball = b;
        const MatchView v = s.view();
        PlayGeometry g(v);
        PlayGeometry::Constraints c;
        c.ball = b.position_m;
        c.path = {{0.0, 3.0}, {2.0, 3.0}}; // up to the wall, then along it
        const double R = v.robot.radius_m;
        // 0.3 m below the second leg, far from the ball itself: illegal, and moved off it.
        const Eigen::Vector2d p(1.5, 2.7);
        PlayGeometry::Constraints ballOnly;
        ballOnly.ball = c.ball;
        QVERIFY(g.legal(p, ballOnly));
        QVERIFY(!g.legal(p, c));
        const Eigen::Vector2d q = g.legalise(p, c);
        QVERIFY(g.legal(q, c));
        QVERIFY(std::abs(q.y() - 3.0) >= 0.5 + R - 1e-3 || q.x() > 2.0 + 0.5 + R - 1e-3);
    }

    void approachKeepsTheBodyOutOfTheirDefenseArea()
    {
        // A ball just outside the corner of their defense area (x ≥ 3.5, |y| ≤ 1),
        // to be pushed towards (4.3, −2.8): coming from the target's far side
        // would put the robot's body over the area's edge.
        View s;
        MatchView v = s.view();
        const Eigen::Vector2d ball(3.62, -1.20);
        const Eigen::Vector2d wanted = (Eigen::Vector2d(4.3, -2.8) - ball).normalized();
        const Eigen::Vector2d dir = GetBall::feasibleDirection(v, ball, wanted, false);
        const auto toArea = [&](const Eigen::Vector2d &p) { // distance from the painted rectangle
            const double dx = std::max(0.0, 3.5 - p.x()), dy = std::max(0.0, std::abs(p.y()) - 1.0);
            return std::hypot(dx, dy);
        };
        const double contact = BallContact::contactDistance(v.robot);
        const Eigen::Vector2d behind = ball - wanted * (contact + GetBall::kApproachGap_m);
        QVERIFY(toArea(behind) < v.robot.radius_m + 0.05); // the wanted one is not drivable (the planner keeps 0.05 m)
        for (const double d : {contact, contact + GetBall::kApproachGap_m})
            QVERIFY2(toArea(ball - dir * d) >= v.robot.radius_m + 0.05, qPrintable(QString::number(toArea(ball - dir * d))));
        QVERIFY(dir.dot(wanted) > 0.0); // still pushes roughly towards the target
    }

    // The ball placer may enter the defense areas, never a goal: a ball just
    // off our post (goal |y| ≤ 0.5 m, walls 0.02 m), to be carried up the
    // field, is not come at from inside the goal.
    void placerApproachStaysOutOfTheGoal()
    {
        View s;
        MatchView v = s.view();
        const Eigen::Vector2d ball(-4.44, 0.56);
        const Eigen::Vector2d wanted = (Eigen::Vector2d(1.0, 2.0) - ball).normalized();
        const double contact = BallContact::contactDistance(v.robot), R = v.robot.radius_m;
        const auto inGoal = [&](const Eigen::Vector2d &p) { return std::abs(p.x()) > 4.5 - R && std::abs(p.y()) < 0.52 + R; };
        QVERIFY(inGoal(ball - wanted * (contact + GetBall::kApproachGap_m))); // the wanted one is in it
        const Eigen::Vector2d dir = GetBall::feasibleDirection(v, ball, wanted, false, true);
        for (const double d : {contact, contact + GetBall::kApproachGap_m})
            QVERIFY2(!inGoal(ball - dir * d), qPrintable(QStringLiteral("(%1, %2)").arg((ball - dir * d).x()).arg((ball - dir * d).y())));
        QVERIFY(dir.dot(wanted) > 0.0);
    }

    // b3 of the matches: the ball at rest against the front face of our goal's
    // post (x = −4.5 m, y from −0.5 to −0.52 m), 2 cm in front of the line.
    // Taken straight on (facing the goal line) the body is 0.0245 m from the
    // post: the goalie may clear it that way; before, every way was refused
    // and it stood beside the ball for 100 s.
    void ballAgainstThePostIsTakenStraightOn()
    {
        View s;
        MatchView v = s.view();
        const Eigen::Vector2d ball(-4.48, -0.51);
        const double contact = BallContact::contactDistance(v.robot), R = v.robot.radius_m;
        const Eigen::Vector2d dir = GetBall::feasibleDirection(v, ball, Eigen::Vector2d(1.0, 0.3).normalized(), true);
        for (const double d : {contact, contact + GetBall::kApproachGap_m}) {
            const Eigen::Vector2d p = ball - dir * d;
            // Body to the post box x ≤ −4.5, −0.52 ≤ y ≤ −0.5, by hand: at least the planner's 0.02 m.
            const double dx = std::max(0.0, p.x() + 4.5), dy = std::max({0.0, -0.52 - p.y(), p.y() + 0.5});
            QVERIFY2(std::hypot(dx, dy) - R >= 0.02, qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
            QVERIFY(p.x() > -4.5 + R); // not over the goal line
        }
    }

    // The smoothed velocity of a ball rolling at 2.5 m/s seen with 2 mm of
    // noise at 60 Hz: within 0.1 m/s and 2° once the window has filled
    // (a line through 12 points; the deceleration biases it by a·window/2 =
    // 0.05 m/s); after a kick to another direction it follows within 5 frames.
    void ballFilterSmoothsAndFollowsAKick()
    {
        std::mt19937 rng(3);
        std::normal_distribution<double> n(0.0, 0.002);
        BallFilter f;
        const double dt = 1.0 / 60.0;
        const BallPath a({-2.0, 0.0}, {2.5, 0.0});
        double worstSpeed = 0.0, worstAngle = 0.0;
        for (int k = 0; k < 60; ++k) {
            const double t = k * dt;
            f.update(t, a.position(t) + Eigen::Vector2d(n(rng), n(rng)), a.velocity(t) + Eigen::Vector2d(0.3, -0.3));
            if (k >= 12) {
                worstSpeed = std::max(worstSpeed, std::abs(f.velocity().norm() - a.velocity(t).norm()));
                worstAngle = std::max(worstAngle, std::abs(std::atan2(f.velocity().y(), f.velocity().x())));
            }
        }
        QVERIFY2(worstSpeed < 0.1, qPrintable(QString::number(worstSpeed)));
        QVERIFY2(worstAngle < 2.0 * M_PI / 180.0, qPrintable(QString::number(worstAngle)));
        // Kicked at 60 × dt towards +y at 4 m/s.
        const double tk = 60 * dt;
        const BallPath b(a.position(tk), {0.0, 4.0});
        for (int k = 1; k <= 5; ++k)
            f.update(tk + k * dt, b.position(k * dt), b.velocity(k * dt));
        QVERIFY2((f.velocity() - b.velocity(5 * dt)).norm() < 0.1, qPrintable(QString::number(f.velocity().y())));
    }

    void shotsAtANarrowWindowAimInsideIt()
    {
        // A keeper in the middle of a 1 m goal leaves ~0.37 m on one side; from 3.95 m
        // the ball (radius 0.0215) and a 2 cm margin must stay in its half: atan(0.1435 / 3.95).
        QVERIFY(std::abs(KickSkill::windowTolerance(0.37, 3.95) - std::atan(0.1435 / 3.95)) < 1e-12);
        QCOMPARE(KickSkill::windowTolerance(1.0, 1.0), KickSkill::kAimTolerance_rad);      // wide open: the usual
        QCOMPARE(KickSkill::windowTolerance(0.05, 4.0), KickSkill::kMinAimTolerance_rad); // a slit: the floor
    }

    // The ball leaves with the kick plus the robot's velocity (the
    // simulator's kick): the limited kick keeps that at 6 m/s in 3-D.
    void kickSpeedLimitKeepsTheBallUnderTheRule()
    {
        QCOMPARE(KickSkill::speedLimit({0.0, 0.0}, 0.3, false), KickSkill::kMaxKick_mps);
        QVERIFY(std::abs(KickSkill::speedLimit({1.0, 0.0}, 0.0, false) - 5.0) < 1e-12); // running forward at 1 m/s
        QVERIFY(std::abs(KickSkill::speedLimit({-1.0, 0.0}, 0.0, false) - 7.0) < 1e-12); // backing off
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> speed(0.0, 3.0), angle(-M_PI, M_PI);
        for (int i = 0; i < 1000; ++i) {
            const double a = angle(rng), heading = angle(rng);
            const Eigen::Vector2d v = speed(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
            const Eigen::Vector2d h(std::cos(heading), std::sin(heading));
            for (const bool chip : {false, true}) {
                const double s = KickSkill::speedLimit(v, heading, chip);
                const Eigen::Vector3d ball = chip ? Eigen::Vector3d((h * s * M_SQRT1_2 + v).x(), (h * s * M_SQRT1_2 + v).y(), s * M_SQRT1_2)
                                                  : Eigen::Vector3d((h * s + v).x(), (h * s + v).y(), 0.0);
                QVERIFY2(std::abs(ball.norm() - KickSkill::kMaxKick_mps) < 1e-9,
                         qPrintable(QStringLiteral("v (%1, %2) heading %3 chip %4: ball %5 m/s")
                                        .arg(v.x()).arg(v.y()).arg(heading).arg(chip).arg(ball.norm())));
            }
        }
    }

    void chipRangeIsVSquaredOverG()
    {
        // A 45° launch lands v²/g away: 3 m needs √(3·9.81).
        QCOMPARE(KickSkill::chipSpeedFor(3.0), std::sqrt(3.0 * 9.81));
    }

    // The straight-line estimate is the 1-D bang-bang time, equal to
    // Trajectory2D's from rest (its own tests show it is time-optimal).
    void reachTimeEstimateMatchesTrajectoryFromRest()
    {
        motion::TrajectoryLimits l; // 3 m/s, 4 up, 5 down
        for (const double d : {0.1, 0.5, 1.0, 2.0, 5.0}) {
            const Eigen::Vector2d to(d * 0.6, d * 0.8);
            const double est = ReachTime::estimate({0, 0}, to, l);
            const double exact = ReachTime::exact({0, 0}, {0, 0}, to, l);
            QVERIFY2(std::abs(est - exact) < 2e-3, qPrintable(QStringLiteral("d %1: %2 vs %3").arg(d).arg(est).arg(exact)));
        }
        // By hand: 5 m, cruise: 3/4 + 3/5 + (5 − 9/8 − 9/10)/3.
        QVERIFY(std::abs(ReachTime::estimate({0, 0}, {5, 0}, l) - (0.75 + 0.6 + (5.0 - 1.125 - 0.9) / 3.0)) < 1e-12);
    }

    // A ball rolling past a robot standing off its path: the intercept is
    // the earliest sample the robot reaches first — checked by a search at a
    // 1 ms step with the same trajectory times.
    void interceptIsTheEarliestReachablePoint()
    {
        View s;
        const MatchView v = s.view();
        tracking::TrackedRobot me;
        me.robot = {Team::Blue, 1};
        me.position_m = {0.0, -1.0};
        const BallPath path({-2.0, 0.0}, {3.0, 0.0});
        const Intercept::Solution sol = Intercept::solve(v, me, path);
        QVERIFY(sol.reachable);
        // Brute force: the first t at which robot time + slack ≤ t.
        const double contact = 0.073 + 0.0215;
        double first = -1.0;
        for (double t = 0.0; t < path.stopTime(); t += 0.001) {
            const Eigen::Vector2d robotAt = path.position(t) + path.direction() * contact;
            const double need = motion::Trajectory2D(me.position_m, me.velocity_mps, robotAt, v.limits).totalTime();
            if (need + Intercept::kSlack_s <= t) {
                first = t;
                break;
            }
        }
        QVERIFY(first > 0.0);
        // The solution is on the sampled grid: no earlier than the exact first time, at most one step later.
        QVERIFY2(sol.ballTime_s >= first - 1e-9 && sol.ballTime_s <= first + Intercept::kStep_s + 1e-9,
                 qPrintable(QStringLiteral("%1 vs %2").arg(sol.ballTime_s).arg(first)));
        QVERIFY((sol.ballPoint_m - path.position(sol.ballTime_s)).norm() < 1e-9);
        // The robot stands beyond the ball on its path, its front on it.
        QVERIFY((sol.robotPoint_m - sol.ballPoint_m - Eigen::Vector2d(contact, 0.0)).norm() < 1e-9);
    }

    // A ball leaving the field before anyone can get there: the last point inside, unreachable.
    void interceptOfABallLeavingTheField()
    {
        View s;
        const MatchView v = s.view();
        tracking::TrackedRobot me;
        me.robot = {Team::Blue, 1};
        me.position_m = {-4.0, -2.5};
        const BallPath path({3.0, 0.0}, {6.0, 0.0});
        const Intercept::Solution sol = Intercept::solve(v, me, path);
        QVERIFY(!sol.reachable);
        QVERIFY(s.field.insideWalls(sol.ballPoint_m));
        QVERIFY(sol.ballPoint_m.x() > s.field.wallX() - 0.4); // within one 50 ms sample of the wall
    }

    void openGoalWithoutRobotsIsTheWholeMouth()
    {
        View s;
        const GoalWindow w = GoalWindow::largest(s.view(), {2.0, 0.3}, true, {Team::Blue, 9});
        QVERIFY(std::abs(w.width_m - (1.0 - 2 * 0.0215)) < 1e-9);
        QVERIFY((w.target_m - Eigen::Vector2d(4.5, 0.0)).norm() < 1e-9);
    }

    // One robot right in front of the goal's lower half, seen straight on:
    // its shadow on the goal line is known by hand; the window is the rest above it.
    void robotShadowLeavesTheUpperPart()
    {
        View s;
        // Shooter at (2.5, 0); a robot at (3.5, −0.2): 1 m out, the goal line 2 m out.
        s.addRobot(Team::Yellow, 0, {3.5, -0.2});
        const Eigen::Vector2d from(2.5, 0.0);
        const GoalWindow w = GoalWindow::largest(s.view(), from, true, {Team::Blue, 9});
        // Shadow edges: tangents from `from` to the circle of radius r = 0.09 + 0.0215.
        const double r = 0.09 + 0.0215;
        const Eigen::Vector2d d(1.0, -0.2);
        const double c = std::atan2(d.y(), d.x()), h = std::asin(r / d.norm());
        const double hi = std::tan(c + h) * 2.0; // y on the goal line of the upper edge
        const double top = 0.5 - 0.0215;
        QVERIFY(hi > -top && hi < top);
        QVERIFY2(std::abs(w.width_m - (top - hi)) < 1e-9, qPrintable(QStringLiteral("%1 vs %2").arg(w.width_m).arg(top - hi)));
        QVERIFY(std::abs(w.target_m.y() - 0.5 * (top + hi)) < 1e-9);
        // A robot on the shooter's line covering the whole mouth closes it.
        View closed;
        closed.addRobot(Team::Yellow, 0, {2.7, 0.0});
        QCOMPARE(GoalWindow::largest(closed.view(), from, true, {Team::Blue, 9}).width_m, 0.0);
    }

    // The goalie on the line from the ball to the goal centre, at its depth,
    // within the posts; a ball rolling at the goal: where its path crosses.
    void goalieBlocksTheShotLine()
    {
        View s;
        tracking::TrackedBall b;
        b.position_m = {-2.5, 1.0};
        s.world.ball = b;
        MatchView v = s.view();
        const Eigen::Vector2d p = GoalieSkill::blockPoint(v, 0.12);
        // Ball → (−4.5, 0): at x = −4.38, y = 1 · 0.12 / 2.0 = 0.06.
        QVERIFY((p - Eigen::Vector2d(-4.38, 0.06)).norm() < 1e-9);
        s.world.ball->velocity_mps = {-2.0, -0.5};
        v = s.view();
        // Crosses x = −4.38 after 0.94 s at y = 1 − 0.47 = 0.53 → clamped to the post (0.5 − 0.045).
        const Eigen::Vector2d q = GoalieSkill::blockPoint(v, 0.12);
        QVERIFY(std::abs(q.y() - (0.5 - 0.045)) < 1e-9);
        s.world.ball->velocity_mps = {-2.0, -0.8};
        v = s.view();
        // y = 1 − 0.8 · 0.94 = 0.248.
        QVERIFY(std::abs(GoalieSkill::blockPoint(v, 0.12).y() - 0.248) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestSkillGeometry)
#include "tst_skillgeometry.moc"
