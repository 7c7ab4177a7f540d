// The safety stage's avoidance over a short window (ReciprocalAvoidance):
// its prediction and gap by hand, and robots that want to drive straight
// into each other (or are run at by a blind one) kept the margin apart in a
// millisecond simulation of their own (velocity reaching the command at the
// braking limit, a different plant from the avoidance's first-order model).
#include "motion/ReciprocalAvoidance.h"

#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <optional>

using namespace ssl::motion;

namespace {

constexpr double kR = 0.09;       // SSL robot radius
constexpr double kMargin = 0.02;  // the avoidance's default margin
constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kPlantStep_s = 0.001;
constexpr double kAccel = 5.0;    // the plant's (and the avoidance's) acceleration limit

struct Robot
{
    Robot(const Eigen::Vector2d &p_, const Eigen::Vector2d &v_, const Eigen::Vector2d &goal_, bool ours_ = true,
          std::optional<Eigen::Vector2d> drive_ = std::nullopt, double turn_radps_ = 0.0)
        : p(p_), v(v_), goal(goal_), ours(ours_), drive(drive_), turn_radps(turn_radps_)
    {
    }
    Eigen::Vector2d p, v, goal;
    bool ours = true;
    // Not ours, blind: drives towards this velocity at kAccel (none: keeps v),
    // turned by turn_radps every second.
    std::optional<Eigen::Vector2d> drive;
    double turn_radps = 0.0;
    double turnAt_s = -1.0; // then drive turns by turnBy_rad at once (a blind robot's new heading)
    double turnBy_rad = 0.0;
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
double run(std::vector<Robot> &robots, double speed, double duration, bool avoid, const ReciprocalAvoidance::Params &params,
           int delayFrames = 0)
{
    std::vector<std::vector<Eigen::Vector2d>> sent; // the commands of the last frames, oldest first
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
        for (size_t i = 0; i < robots.size(); ++i) {
            Robot &r = robots[i];
            if (r.drive && r.turn_radps != 0.0)
                r.drive = Eigen::Rotation2Dd(r.turn_radps * kFrame_s) * *r.drive;
            if (r.drive && r.turnAt_s >= 0.0 && f * kFrame_s >= r.turnAt_s) {
                r.drive = Eigen::Rotation2Dd(r.turnBy_rad) * *r.drive;
                r.turnAt_s = -1.0;
            }
            command[i] = r.ours ? bodies[i].command_mps : r.drive ? *r.drive : r.v;
        }
        // Ours' commands take effect delayFrames later (the radio, the firmware).
        sent.push_back(command);
        if (static_cast<int>(sent.size()) > delayFrames) {
            const std::vector<Eigen::Vector2d> &due = sent.front();
            for (size_t i = 0; i < robots.size(); ++i)
                if (robots[i].ours)
                    command[i] = due[i];
            sent.erase(sent.begin());
        } else {
            for (size_t i = 0; i < robots.size(); ++i)
                if (robots[i].ours)
                    command[i] = robots[i].v;
        }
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
    void opponentTurningIntoOursAlongsideDoesNotTouch()
    {
        // Ours stands (braking in a crowd); a blind opponent passes at
        // 0.8 m/s, its straight path 0.03 m clear of ours, and right beside
        // it (after 0.75 s, x = −0.6 + 0.8·0.75 = 0) turns 90° into it. Ours'
        // commands take effect two frames (33 ms) late. From the turn the
        // opponent's speed towards ours grows at 5 m/s² to 0.8 m/s; ours, T
        // late (the delay plus the frame to see the turn, ≈ 0.05 s), matches
        // it about T later, having lost ≈ 0.8 m/s · T ≈ 0.04 m of gap: more
        // than the 0.03 m it had. Kept at 0.02 m growing by an eighth of the
        // opponent's travel (0.1 m/s: 0.05 m at 0.3 s), ours has stepped
        // further off while the opponent came, and is not touched; at a fixed
        // 0.02 m (before) it is.
        // Closest centre distance every millisecond in the plant (its own
        // model, not the avoidance's).
        for (const double growth : {ReciprocalAvoidance::Params{}.othersGrowth, 0.0}) {
            ReciprocalAvoidance::Params params;
            params.others = true;
            params.othersGrowth = growth;
            std::vector<Robot> r{{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}},
                                 {{-0.6, 2.0 * kR + 0.03}, {0.8, 0.0}, {0.0, 0.0}, false, Eigen::Vector2d(0.8, 0.0)}};
            r[1].turnAt_s = 0.75;
            r[1].turnBy_rad = -0.5 * M_PI;
            const double closest = run(r, 2.0, 2.0, true, params, 2);
            if (growth > 0.0)
                QVERIFY2(closest >= 2.0 * kR, qPrintable(QString::number(closest, 'f', 4)));
            else
                QVERIFY2(closest < 2.0 * kR, qPrintable(QString::number(closest, 'f', 4)));
        }
        QCOMPARE(ReciprocalAvoidance::Params{}.othersGrowth, 0.125);
    }

    void uncappedGrowthOpensTheGapAlongsideAMovingOpponent()
    {
        // Ours drives at 0.8 m/s alongside a blind opponent doing the same,
        // 0.03 m apart. With the growth capped at the gap the pair has now
        // (the default) ours keeps the 0.03 m it has — too little to answer
        // the opponent's turn into it (opponentTurningIntoOursAlongside…).
        // Uncapped (Params::othersGrowthCapped = false) the gap required at
        // the window's end is the margin plus an eighth of the opponent's
        // travel, 0.02 + 0.125·0.8·0.3 = 0.05 m, so ours opens it to that.
        for (const bool capped : {true, false}) {
            ReciprocalAvoidance::Params params;
            params.others = true;
            params.othersGrowthCapped = capped;
            std::vector<Robot> r{{{0.0, 0.0}, {0.8, 0.0}, {20.0, 0.0}},
                                 {{0.0, 2.0 * kR + 0.03}, {0.8, 0.0}, {0.0, 0.0}, false, Eigen::Vector2d(0.8, 0.0)}};
            const double closest = run(r, 0.8, 1.5, true, params);
            const double gap = (r[1].p - r[0].p).norm() - 2.0 * kR;
            if (capped) {
                QVERIFY2(std::abs(gap - 0.03) < 0.002, qPrintable(QString::number(gap, 'f', 4)));
            } else {
                QVERIFY2(gap > 0.05 - 0.002, qPrintable(QString::number(gap, 'f', 4)));
                QVERIFY2(closest >= 2.0 * kR + 0.03 - 0.002, qPrintable(QString::number(closest, 'f', 4)));
            }
        }
    }

    void gapGrowsWithThePrediction()
    {
        // Two paths 0.30 m apart (centres), parallel, 4 steps: the gap is
        // 0.30 − 0.18 = 0.12 m; required to grow 0.01 m per step, the last
        // step counts 0.04 m less: 0.08 m.
        const std::vector<Eigen::Vector2d> a{{0, 0}, {0.1, 0}, {0.2, 0}, {0.3, 0}, {0.4, 0}};
        const std::vector<Eigen::Vector2d> b{{0, 0.3}, {0.1, 0.3}, {0.2, 0.3}, {0.3, 0.3}, {0.4, 0.3}};
        QVERIFY(std::abs(ReciprocalAvoidance::minimumGap(a, b, kR) - 0.12) < 1e-12);
        QVERIFY(std::abs(ReciprocalAvoidance::minimumGap(a, b, kR, 0.01) - 0.08) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestReciprocalAvoidance)
#include "tst_reciprocalavoidance.moc"
