// The safety stage's avoidance over a short window (ReciprocalAvoidance):
// its prediction and gap by hand, and robots that want to drive straight
// into each other (or are run at by a blind one) kept the margin apart in a
// millisecond simulation of their own (velocity reaching the command at the
// braking limit, a different plant from the avoidance's first-order model).
#include "motion/ReciprocalAvoidance.h"

#include <QtTest>

#include <cmath>

using namespace ssl::motion;

namespace {

constexpr double kR = 0.09;       // SSL robot radius
constexpr double kMargin = 0.02;  // the avoidance's default margin
constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kPlantStep_s = 0.001;
constexpr double kAccel = 5.0;    // the plant's (and the avoidance's) acceleration limit

struct Robot
{
    Eigen::Vector2d p, v, goal;
    bool ours = true;
};

// Drive at `speed` towards the goal, slowing as √(2 a d) to stop on it —
// blind to the other robot, as a planner that planned them into each other.
Eigen::Vector2d wanted(const Robot &r, double speed)
{
    const Eigen::Vector2d d = r.goal - r.p;
    const double n = d.norm();
    if (n < 1e-6)
        return Eigen::Vector2d::Zero();
    return d / n * std::min(speed, std::sqrt(2.0 * kAccel * n));
}

// Runs the robots for `duration`: commands once per frame (through the
// avoidance when `avoid`), the plant every millisecond; returns the closest
// centre distance of any pair with one of ours in it, every millisecond.
double run(std::vector<Robot> &robots, double speed, double duration, bool avoid, const ReciprocalAvoidance::Params &params)
{
    const ReciprocalAvoidance avoidance(params);
    std::vector<Eigen::Vector2d> command(robots.size(), Eigen::Vector2d::Zero());
    double closest = 1e9;
    const int frames = static_cast<int>(std::lround(duration / kFrame_s));
    const int perFrame = static_cast<int>(std::lround(kFrame_s / kPlantStep_s));
    for (int f = 0; f < frames; ++f) {
        std::vector<ReciprocalAvoidance::Body> bodies;
        for (const Robot &r : robots) {
            ReciprocalAvoidance::Body b;
            b.position_m = r.p;
            b.velocity_mps = r.v;
            b.driven = r.ours;
            b.command_mps = r.ours ? wanted(r, speed) : r.v;
            bodies.push_back(b);
        }
        if (avoid)
            avoidance.apply(bodies);
        for (size_t i = 0; i < robots.size(); ++i)
            command[i] = robots[i].ours ? bodies[i].command_mps : robots[i].v;
        for (int s = 0; s < perFrame; ++s) {
            for (size_t i = 0; i < robots.size(); ++i) {
                Robot &r = robots[i];
                Eigen::Vector2d dv = command[i] - r.v;
                if (dv.norm() > kAccel * kPlantStep_s)
                    dv *= kAccel * kPlantStep_s / dv.norm();
                const Eigen::Vector2d next = r.v + dv;
                r.p += 0.5 * (r.v + next) * kPlantStep_s;
                r.v = next;
            }
            for (size_t i = 0; i < robots.size(); ++i)
                for (size_t j = i + 1; j < robots.size(); ++j)
                    if (robots[i].ours || robots[j].ours)
                        closest = std::min(closest, (robots[i].p - robots[j].p).norm());
        }
    }
    return closest;
}

} // namespace

class TestReciprocalAvoidance : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void predictionFromRestIsTheAccelerationLimit()
    {
        // From rest towards 1 m/s: the first-order step (1 − e^(−0.01/0.05))·1
        // = 0.18 m/s exceeds 5 m/s² · 0.01 s = 0.05 m/s, so it speeds up at
        // 5 m/s² while (1 − v)·0.181 > 0.05, i.e. v < 0.724: after 0.1 s
        // v = 0.5 m/s and x = ½·5·0.1² = 0.025 m.
        const ReciprocalAvoidance avoidance;
        ReciprocalAvoidance::Body b;
        b.driven = true;
        const auto path = avoidance.predict(b, {1.0, 0.0}, false);
        QCOMPARE(static_cast<int>(path.size()), 31); // 0.3 s in 0.01 s steps, and now
        QVERIFY(std::abs(path[10].x() - 0.025) < 1e-12);
        QVERIFY(std::abs(path[10].y()) < 1e-12);
        // Not ours: constant velocity, 0.8 m/s · 0.3 s = 0.24 m.
        ReciprocalAvoidance::Body o;
        o.velocity_mps = {0.0, 0.8};
        QVERIFY(std::abs(avoidance.predict(o, {}, false).back().y() - 0.24) < 1e-12);
    }

    void gapIsExactBetweenSteps()
    {
        // One step from (−1, 0) to (1, 0) past a robot standing at (0, 0.3):
        // the closest centre distance 0.3 m lies between the samples, gap
        // 0.3 − 2·0.09 = 0.12 m; the samples alone would say √(1 + 0.09) − 0.18.
        const std::vector<Eigen::Vector2d> a{{-1.0, 0.0}, {1.0, 0.0}}, b{{0.0, 0.3}};
        QVERIFY(std::abs(ReciprocalAvoidance::minimumGap(a, b, kR) - 0.12) < 1e-12);
    }

    void headOnPairNeverCloserThanTheMargin()
    {
        // Two of ours exactly head-on at 2 m/s, each driving for the other's
        // start: unchecked they touch after (3 − 0.18)/4 = 0.705 s. Resolved
        // reciprocally they keep centres ≥ 2R + margin = 0.20 m and swap.
        ReciprocalAvoidance::Params params;
        params.teammates = true;
        for (const bool avoid : {false, true}) {
            std::vector<Robot> r{{{-1.5, 0.0}, {2.0, 0.0}, {1.5, 0.0}}, {{1.5, 0.0}, {-2.0, 0.0}, {-1.5, 0.0}}};
            const double closest = run(r, 2.0, 3.0, avoid, params);
            if (!avoid) {
                QVERIFY2(closest < 2.0 * kR, qPrintable(QString::number(closest)));
                continue;
            }
            QVERIFY2(closest >= 2.0 * kR + kMargin - 1e-3, qPrintable(QString::number(closest, 'f', 4)));
            QVERIFY2((r[0].p - r[0].goal).norm() < 0.05 && (r[1].p - r[1].goal).norm() < 0.05,
                     qPrintable(QString("%1 %2").arg(r[0].p.x()).arg(r[1].p.x())));
        }
    }

    void crossingAtRightAnglesKeepsTheMargin()
    {
        // One from (−1.5, 0) to (1.5, 0), the other from (0, −1.5) to
        // (0, 1.5), both at 2.5 m/s: they would reach the centre together.
        ReciprocalAvoidance::Params params;
        for (const bool tail : {false, true}) {
            params.brakingTail = tail;
            std::vector<Robot> r{{{-1.5, 0.0}, {2.5, 0.0}, {1.5, 0.0}}, {{0.0, -1.5}, {0.0, 2.5}, {0.0, 1.5}}};
            const double closest = run(r, 2.5, 3.0, true, params);
            QVERIFY2(closest >= 2.0 * kR + kMargin - 1e-3, qPrintable(QString::number(closest, 'f', 4)));
            QVERIFY((r[0].p - r[0].goal).norm() < 0.05 && (r[1].p - r[1].goal).norm() < 0.05);
        }
    }

    void standingRobotGetsOutOfABlindOpponentsWay()
    {
        // An opponent at 0.8 m/s drives straight through where ours stands
        // (contact after (1 − 0.18)/0.8 = 1.025 s). Ours, against the others
        // with full responsibility, moves off and keeps 0.20 m; not avoiding
        // them, it is run into.
        ReciprocalAvoidance::Params params;
        params.teammates = false;
        for (const bool others : {false, true}) {
            params.others = others;
            std::vector<Robot> r{{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}}, {{-1.0, 0.0}, {0.8, 0.0}, {0.0, 0.0}, false}};
            const double closest = run(r, 2.0, 2.0, true, params);
            if (others)
                QVERIFY2(closest >= 2.0 * kR + kMargin - 1e-3, qPrintable(QString::number(closest, 'f', 4)));
            else
                QVERIFY2(closest < 2.0 * kR, qPrintable(QString::number(closest, 'f', 4)));
        }
    }
};

QTEST_APPLESS_MAIN(TestReciprocalAvoidance)
#include "tst_reciprocalavoidance.moc"
