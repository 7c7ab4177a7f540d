// Synchronised 2-D trajectories and the heading profile: from rest the move
// is the straight line in the 1-D optimal time (by hand), random moves never
// exceed the limits in the plane, the axes arrive together, braking stops on
// v²/2a, the heading turns the short way round.
#include "motion/AngleTrajectory.h"
#include "motion/Trajectory2D.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl::motion;

namespace {
// 1-D time from rest over d (trapezoid or triangle), by hand.
double restTime(double d, double v, double aAcc, double aDec)
{
    const double vp = std::sqrt(2.0 * aAcc * aDec * d / (aAcc + aDec));
    if (vp <= v)
        return vp / aAcc + vp / aDec;
    return v / aAcc + v / aDec + (d - v * v / (2.0 * aAcc) - v * v / (2.0 * aDec)) / v;
}
} // namespace

class TestTrajectory2D : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void fromRestIsTheStraightLineInTheOneDimensionalTime()
    {
        const TrajectoryLimits L; // 3 m/s, 4 up, 5 down
        // 3-4-5: 5 m. Trapezoid: 0.75 + 0.6 s and 5 − 1.125 − 0.9 = 2.975 m at 3 m/s.
        const Trajectory2D t({0, 0}, {0, 0}, {3, 4}, L);
        QVERIFY(std::abs(t.totalTime() - (0.75 + 0.6 + 2.975 / 3.0)) < 1e-9);
        QVERIFY(std::abs(t.x().totalTime() - t.y().totalTime()) < 1e-9);
        for (double s = 0.0; s < t.totalTime(); s += 0.01) {
            const Eigen::Vector2d p = t.position(s);
            QVERIFY(std::abs(p.x() * 4.0 - p.y() * 3.0) < 1e-9); // on the line
            QVERIFY(t.velocity(s).norm() <= 3.0 + 1e-9);
        }
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-4.0, 4.0);
        for (int i = 0; i < 200; ++i) {
            const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
            const Trajectory2D k(a, {0, 0}, b, L);
            QVERIFY(std::abs(k.totalTime() - restTime((b - a).norm(), 3.0, 4.0, 5.0)) < 1e-6);
            QVERIFY((k.position(k.totalTime()) - b).norm() < 1e-12);
        }
    }

    void randomMovesNeverExceedTheLimitsInThePlane()
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        int synchronised = 0;
        const int cases = 400;
        for (int i = 0; i < cases; ++i) {
            TrajectoryLimits L;
            L.maxSpeed_mps = 1.0 + 2.5 * std::abs(u(rng));
            L.maxAcceleration_mps2 = 1.0 + 4.0 * std::abs(u(rng));
            L.maxDeceleration_mps2 = L.maxAcceleration_mps2 * (1.0 + std::abs(u(rng)));
            Eigen::Vector2d v0(u(rng), u(rng));
            v0 *= L.maxSpeed_mps * std::abs(u(rng)) / std::max(v0.norm(), 1e-9); // within the limit
            const Eigen::Vector2d p0(4 * u(rng), 3 * u(rng)), goal(4 * u(rng), 3 * u(rng));
            const Trajectory2D t(p0, v0, goal, L);
            // Finite differences of the positions (a second computation).
            const double dt = 1e-3;
            for (double s = 0.0; s < t.totalTime(); s += dt) {
                const Eigen::Vector2d v = t.velocity(s), a = t.acceleration(s + 0.5 * dt);
                QVERIFY2(v.norm() <= L.maxSpeed_mps + 1e-9, qPrintable(QString("case %1 t %2 |v| %3").arg(i).arg(s).arg(v.norm())));
                QVERIFY(a.norm() <= L.maxDeceleration_mps2 + 1e-9);
                const Eigen::Vector2d vm = t.velocity(s + 0.5 * dt);
                if (vm.norm() > 1e-6) // speeding up at most at the drive's acceleration
                    QVERIFY(a.dot(vm) / vm.norm() <= L.maxAcceleration_mps2 + 1e-9);
                const Eigen::Vector2d fd = (t.position(s + dt) - t.position(s)) / dt;
                QVERIFY((fd - t.velocity(s + 0.5 * dt)).norm() < 1e-2);
            }
            QVERIFY((t.position(t.totalTime()) - goal).norm() < 1e-9);
            QVERIFY(t.velocity(t.totalTime()).norm() < 1e-12);
            if (std::abs(t.x().totalTime() - t.y().totalTime()) <= 2 * Trajectory2D::kSyncTolerance_s) {
                ++synchronised;
                continue;
            }
            // Not synchronised: then no split does better (one axis needs its
            // time whatever it gets, e.g. to brake a start velocity). Brute force
            // over a fine grid of splits, the speed split as documented
            // (each axis's cap at least its start speed).
            const double betaLo = std::asin(std::min(1.0, std::abs(v0.y()) / L.maxSpeed_mps));
            const double betaHi = std::acos(std::min(1.0, std::abs(v0.x()) / L.maxSpeed_mps));
            double best = 1e9;
            for (int k = 1; k < 2000; ++k) {
                const double alpha = 1.5707963 * k / 2000.0, beta = std::clamp(alpha, betaLo, betaHi);
                const double c = std::cos(alpha), s = std::sin(alpha);
                best = std::min(best, std::max(BangBang1D::duration(p0.x(), v0.x(), goal.x(), L.maxSpeed_mps * std::cos(beta),
                                                                    L.maxAcceleration_mps2 * c, L.maxDeceleration_mps2 * c),
                                               BangBang1D::duration(p0.y(), v0.y(), goal.y(), L.maxSpeed_mps * std::sin(beta),
                                                                    L.maxAcceleration_mps2 * s, L.maxDeceleration_mps2 * s)));
            }
            QVERIFY2(t.totalTime() <= best + 1e-3, qPrintable(QString("case %1: %2 s, grid %3 s").arg(i).arg(t.totalTime()).arg(best)));
        }
        // From rest the split is exact; with moving starts most moves still synchronise.
        QVERIFY2(synchronised >= cases * 3 / 4, qPrintable(QString("%1 of %2 synchronised").arg(synchronised).arg(cases)));
    }

    void synchronisedArrivalBeatsAnyFixedSplit()
    {
        // A sideways start: the searched split must be at least as fast as
        // every split on a fine grid (a second, brute-force method).
        TrajectoryLimits L;
        const Eigen::Vector2d p0(0, 0), v0(0, 2.0), goal(3.0, -1.0);
        const Trajectory2D t(p0, v0, goal, L);
        QVERIFY(std::abs(t.x().totalTime() - t.y().totalTime()) <= 2 * Trajectory2D::kSyncTolerance_s);
        double bestGrid = 1e9;
        for (int k = 1; k < 2000; ++k) {
            const double alpha = 1.5707963 * k / 2000.0;
            // Speed split as the class keeps it: each cap ≥ the start speed on its axis.
            const double betaLo = std::asin(2.0 / 3.0);
            const double beta = std::max(alpha, betaLo);
            const double tx = BangBang1D::duration(0, 0, 3.0, 3.0 * std::cos(beta), 4.0 * std::cos(alpha), 5.0 * std::cos(alpha));
            const double ty = BangBang1D::duration(0, 2.0, -1.0, 3.0 * std::sin(beta), 4.0 * std::sin(alpha), 5.0 * std::sin(alpha));
            bestGrid = std::min(bestGrid, std::max(tx, ty));
        }
        QVERIFY2(t.totalTime() <= bestGrid + 2e-3, qPrintable(QString("%1 vs grid %2").arg(t.totalTime()).arg(bestGrid)));
    }

    void overspeedStartOnlySlowsDown()
    {
        TrajectoryLimits L;
        L.maxSpeed_mps = 1.3; // STOP came in while driving at 2.5 m/s
        const Eigen::Vector2d v0(2.0, -1.5);
        const Trajectory2D t({0, 0}, v0, {-1.0, 2.0}, L);
        double previous = v0.norm();
        bool capped = false;
        for (double s = 0.0; s < t.totalTime(); s += 1e-3) {
            const double v = t.velocity(s).norm();
            QVERIFY(v <= v0.norm() + 1e-9);
            if (!capped)
                QVERIFY(v <= previous + 1e-9);
            capped = capped || v <= L.maxSpeed_mps;
            if (capped)
                QVERIFY(v <= L.maxSpeed_mps + 1e-9);
            previous = v;
        }
        QVERIFY((t.position(t.totalTime()) - Eigen::Vector2d(-1.0, 2.0)).norm() < 1e-9);
    }

    void brakingStopsOnTheStoppingPoint()
    {
        TrajectoryLimits L; // brake at 5 m/s²
        const Eigen::Vector2d p0(1, 1), v0(1.8, -2.4); // 3 m/s
        const Trajectory2D b = Trajectory2D::braking(p0, v0, L);
        QVERIFY(std::abs(b.totalTime() - 3.0 / 5.0) < 1e-9);
        const Eigen::Vector2d stop = p0 + v0.normalized() * (9.0 / 10.0);
        QVERIFY((b.position(b.totalTime()) - stop).norm() < 1e-9);
        QVERIFY((b.velocity(0.3) - v0 * 0.5).norm() < 1e-9);
        QVERIFY(std::abs(b.acceleration(0.1).norm() - 5.0) < 1e-9);
        const Trajectory2D still = Trajectory2D::braking(p0, {0, 0}, L);
        QCOMPARE(still.totalTime(), 0.0);
        QVERIFY((still.position(1.0) - p0).norm() < 1e-12);
    }

    void stopLimitIsOnePointThree()
    {
        const TrajectoryLimits stop = TrajectoryLimits{}.forStop();
        QVERIFY(std::abs(stop.maxSpeed_mps - 1.3) < 1e-12);
        const Trajectory2D t({-3, -2}, {0, 0}, {3, 2}, stop);
        double vMax = 0.0;
        for (double s = 0.0; s < t.totalTime(); s += 0.01)
            vMax = std::max(vMax, t.velocity(s).norm());
        QVERIFY(vMax <= 1.3 + 1e-9 && vMax > 1.29);
    }

    void headingTurnsTheShortWayRound()
    {
        TrajectoryLimits L; // 10 rad/s, 30 rad/s²
        const double from = 170.0 * M_PI / 180.0, to = -170.0 * M_PI / 180.0;
        const AngleTrajectory a(from, 0.0, to, L);
        // 20° = 0.349 rad: triangle with ω_peak = √(30·0.349) < 10, T = 2·ω_peak/30.
        const double d = 20.0 * M_PI / 180.0;
        QVERIFY(std::abs(a.totalTime() - 2.0 * std::sqrt(30.0 * d) / 30.0) < 1e-9);
        QVERIFY(a.angularVelocity(0.05) > 0.0); // counter-clockwise through 180°
        QVERIFY(std::abs(AngleTrajectory::wrap(a.angle(a.totalTime()) - to)) < 1e-12);
        QVERIFY(std::abs(a.angle(a.totalTime()) - to) < 1e-12);
        // Spinning the wrong way at 5 rad/s: brakes first (5/30 s), then turns back.
        const AngleTrajectory b(0.0, -5.0, 0.5, L);
        QVERIFY(std::abs(b.angularVelocity(5.0 / 30.0)) < 1e-9);
        QVERIFY(std::abs(AngleTrajectory::wrap(M_PI + 0.1) - (-M_PI + 0.1)) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestTrajectory2D)
#include "tst_trajectory2d.moc"
