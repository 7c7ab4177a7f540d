// The STOP keep-out circle around the ball: goal projection, the way around,
// escape from inside, the velocity limit. Numbers derived by hand with the
// default radius R = 0.5 + 0.09 + 0.05 = 0.64 m and the ball at the origin
// unless a test says otherwise.
#include "motion/BallKeepOut.h"

#include <QtTest>

#include <cmath>

using namespace ssl::motion;

namespace {
constexpr double kR = 0.64;

bool near(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double tol = 1e-4)
{
    return (a - b).norm() < tol;
}

QByteArray show(const Eigen::Vector2d &v)
{
    return QByteArray::number(v.x(), 'f', 5) + ", " + QByteArray::number(v.y(), 'f', 5);
}
} // namespace

class TestBallKeepOut : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void radiusIsRuleDistancePlusRobotPlusMargin()
    {
        QCOMPARE(BallKeepOut({0.0, 0.0}).radius(), 0.64);
        BallKeepOut::Params p;
        p.distance_m = 1.0;
        p.margin_m = 0.0;
        QCOMPARE(BallKeepOut({0.0, 0.0}, p).radius(), 1.09);
    }

    void goalInsideIsProjectedRadially()
    {
        const BallKeepOut k({0.0, 0.0});
        // (0.3, 0.4) is 0.5 m out on the 3-4-5 direction: 0.64·(0.6, 0.8).
        QVERIFY2(near(k.goal({0.3, 0.4}, {-2.0, 0.0}), {0.384, 0.512}), show(k.goal({0.3, 0.4}, {-2.0, 0.0})));
        // Outside or exactly on the circle: unchanged.
        QVERIFY(near(k.goal({1.0, -1.0}, {-2.0, 0.0}), {1.0, -1.0}, 1e-12));
        QVERIFY(near(k.goal({0.0, -0.64}, {-2.0, 0.0}), {0.0, -0.64}, 1e-12));
        // A ball elsewhere: (1, 1) + 0.64·(−1, 0) for a goal 0.1 m left of it.
        const BallKeepOut off({1.0, 1.0});
        QVERIFY(near(off.goal({0.9, 1.0}, {3.0, 3.0}), {0.36, 1.0}));
    }

    void aProjectedGoalIsAFixedPoint()
    {
        // steer() projects what goal() already projected: the second
        // projection must return the point bit for bit, for every direction
        // and depth, or "arrived" (via == goal) never comes.
        const BallKeepOut k({0.137, -0.291});
        for (int a = 0; a < 360; ++a)
            for (double depth : {0.07, 0.2, 0.33, 0.5, 0.6399}) {
                const double phi = a * 3.14159265358979323846 / 180.0;
                const Eigen::Vector2d g = k.ball() + depth * Eigen::Vector2d(std::cos(phi), std::sin(phi));
                const Eigen::Vector2d once = k.goal(g, {3.0, 2.0});
                QVERIFY2(k.goal(once, {3.0, 2.0}) == once, show(once));
                // A robot standing there is not sent anywhere else.
                QVERIFY2(k.steer(once, once) == once, show(once));
            }
    }

    void goalOnTheBallGoesToTheRobotsSide()
    {
        const BallKeepOut k({0.0, 0.0});
        QVERIFY(near(k.goal({0.0, 0.0}, {-2.0, 0.0}), {-0.64, 0.0}));
        QVERIFY(near(k.goal({0.0, 0.0}, {0.0, 3.0}), {0.0, 0.64}));
        // (3, −4)/5 · 0.64 = (0.384, −0.512).
        QVERIFY(near(k.goal({0.0, 0.0}, {3.0, -4.0}), {0.384, -0.512}));
        // A few mm off the ball (tracking noise) still counts as on it:
        // (0.002, −0.001) + (0.05 − 0.002236)·(−1, 0) = (−0.045764, −0.001), 1.25°
        // below −x: 0.64·(−0.999761, −0.021846) = (−0.63985, −0.01398).
        QVERIFY2(near(k.goal({0.002, -0.001}, {-2.0, 0.0}), {-0.63985, -0.01398}), show(k.goal({0.002, -0.001}, {-2.0, 0.0})));
        // From 5 cm out the goal's own direction alone: 0.64·(0, 1).
        QVERIFY(near(k.goal({0.0, 0.05}, {-2.0, 0.0}), {0.0, 0.64}));
        // Robot on the ball as well: the fixed fallback −x.
        QVERIFY(near(k.goal({0.0, 0.0}, {0.0, 0.0}), {-0.64, 0.0}));
    }

    void robotInsideDrivesStraightOut()
    {
        const BallKeepOut k({0.0, 0.0});
        QVERIFY(k.inside({0.1, 0.0}));
        QVERIFY(!k.inside({0.635, 0.0})); // within the 1 cm tolerance band: on the circle
        // Out along its own radius whatever the goal.
        QVERIFY(near(k.steer({0.1, 0.0}, {-3.0, 0.0}), {0.64, 0.0}));
        QVERIFY(near(k.steer({-0.3, -0.4}, {2.0, 2.0}), {-0.384, -0.512}));
        // On the ball: towards the goal.
        QVERIFY(near(k.steer({0.0, 0.0}, {0.0, -2.0}), {0.0, -0.64}));
    }

    void clearPathGoesStraight()
    {
        const BallKeepOut k({0.0, 0.0});
        QVERIFY(near(k.steer({-2.0, 1.0}, {2.0, 1.0}), {2.0, 1.0}, 1e-12));
        // Radially away from the ball.
        QVERIFY(near(k.steer({0.7, 0.0}, {2.0, 0.0}), {2.0, 0.0}, 1e-12));
        QCOMPARE(k.clearance({-2.0, 1.0}, {2.0, 1.0}), 1.0);
        QCOMPARE(k.clearance({1.0, 0.0}, {3.0, 0.0}), 1.0); // the nearest point is an end point
    }

    void crossingPathGoesAroundOnTheTangent()
    {
        const BallKeepOut k({0.0, 0.0});
        // Robot and goal 2R from the ball on opposite sides (goal straight
        // behind: counter-clockwise, i.e. below the ball when coming from −x).
        // The tangents touch 60° from the axis (cos α = R/2R), the arc left
        // between the two touch points is 180° − 2·60° = 60°, each tangent is
        // R√3 long. Touch point at 240°: (−0.32, −0.554256); travel direction
        // there (0.866025, −0.5); waypoint as far along it as arc + second
        // tangent: R·π/3 + R√3 = 0.670206 + 1.108513 = 1.778719 m
        // → (−0.32 + 1.540416, −0.554256 − 0.889360) = (1.220416, −1.443616).
        const Eigen::Vector2d w = k.steer({-1.28, 0.0}, {1.28, 0.0});
        QVERIFY2(near(w, {1.220416, -1.443616}), show(w));
        // The waypoint lies on the robot's tangent: that line stays ≥ R from the ball.
        QVERIFY(k.clearance({-1.28, 0.0}, w) > kR - 1e-9);
        // A goal a little above the axis: the shorter way is over the top,
        // the mirror image.
        const Eigen::Vector2d up = k.steer({-1.28, 0.0}, {1.28, 0.1});
        QVERIFY2(up.y() > 1.0, show(up));
        QVERIFY(k.clearance({-1.28, 0.0}, up) > kR - 1e-9);
    }

    void aGoalInsideOnTheFarSideIsReachedAroundTheCircle()
    {
        // Robot at (−2, 0), goal (0.3, 0) inside: projected to (0.64, 0),
        // which sits on the circle, so the second tangent has length 0 and
        // the arc is 180° − acos(0.32) = 180° − 71.337° = 1.896526 rad.
        // Touch point at 180° + 71.34°: 0.64·(−0.32, −0.947418) =
        // (−0.2048, −0.606347); direction (0.947418, −0.32); distance
        // 0.64 · 1.896526 = 1.213777 → (0.945153, −0.994756).
        const BallKeepOut k({0.0, 0.0});
        const Eigen::Vector2d w = k.steer({-2.0, 0.0}, {0.3, 0.0});
        QVERIFY2(near(w, {0.945153, -0.994756}), show(w));
    }

    void velocityTowardsTheBallIsLimited()
    {
        const BallKeepOut k({0.0, 0.0});
        // 0.36 m outside the circle at 2 m/s²: √(2·2·0.36) = 1.2 m/s inwards allowed.
        QVERIFY(near(k.limitVelocity({1.0, 0.0}, {-2.0, 0.5}, 2.0), {-1.2, 0.5}, 1e-12));
        QVERIFY(near(k.limitVelocity({1.0, 0.0}, {-1.0, 0.5}, 2.0), {-1.0, 0.5}, 1e-12));
        // Inside: no inward component at all; outward and sideways stay.
        QVERIFY(near(k.limitVelocity({0.3, 0.0}, {-1.0, 1.0}, 2.0), {0.0, 1.0}, 1e-12));
        QVERIFY(near(k.limitVelocity({0.3, 0.0}, {1.0, 1.0}, 2.0), {1.0, 1.0}, 1e-12));
        // (0, −0.5) from (0, 0.5) is straight at the ball: all of it removed.
        QVERIFY(near(k.limitVelocity({0.0, 0.5}, {0.0, -0.5}, 2.0), {0.0, 0.0}, 1e-12));
    }

    void aPointFollowingSteerNeverEntersAndArrives()
    {
        // Second method: integrate a point that moves at 1.5 m/s towards
        // steer() every 1/60 s (no acceleration limit) from robot positions
        // all around, goals on the far side and on the ball. It must never be
        // closer than R − 1 cm and end on the projected goal.
        const BallKeepOut k({0.2, -0.1});
        const double dt = 1.0 / 60.0, v = 1.5;
        for (int i = 0; i < 12; ++i) {
            const double a = 2.0 * M_PI * i / 12.0;
            const Eigen::Vector2d start = k.ball() + 1.5 * Eigen::Vector2d(std::cos(a), std::sin(a));
            for (const Eigen::Vector2d &goal : {Eigen::Vector2d(k.ball() - (start - k.ball())),
                                                Eigen::Vector2d(k.ball()),
                                                Eigen::Vector2d(k.ball() - 0.3 * (start - k.ball()))}) {
                const Eigen::Vector2d target = k.goal(goal, start);
                Eigen::Vector2d p = start;
                double closest = 10.0;
                for (int n = 0; n < 600; ++n) {
                    const Eigen::Vector2d d = k.steer(p, goal) - p;
                    const double step = std::min(v * dt, d.norm());
                    if (step > 0.0)
                        p += step * d / d.norm();
                    closest = std::min(closest, (p - k.ball()).norm());
                }
                QVERIFY2(closest > kR - 0.01, QByteArray::number(closest));
                QVERIFY2((p - target).norm() < 0.01, show(p) + " vs " + show(target));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestBallKeepOut)
#include "tst_ballkeepout.moc"
