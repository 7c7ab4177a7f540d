// 1-D bang-bang profiles: closed forms worked out by hand for each kind of
// start, and an independent check of time-optimality against a fine-step
// simulation of "accelerate until the braking curve, then brake" control.
#include "motion/BangBang1D.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl::motion;

namespace {
constexpr double kTol = 1e-9;

// Last time the simulated robot is farther than 1 mm from the target, under
// the policy: brake when moving away or when the stopping distance reaches
// the remaining distance, brake down to vMax when faster, else speed up.
double simulatedTime(double x, double v, double target, double vMax, double aAcc, double aDec)
{
    const double dt = 1e-5;
    double last = 0.0;
    for (int k = 0; k < 3000000; ++k) {
        const double e = target - x;
        const double dir = e >= 0.0 ? 1.0 : -1.0;
        const double toward = v * dir; // speed towards the target
        double a;
        if (toward < 0.0)
            a = dir * aDec;
        else if (toward * toward / (2.0 * aDec) >= std::abs(e))
            a = -dir * aDec;
        else if (toward > vMax)
            a = -dir * aDec;
        else if (toward + aAcc * dt > vMax)
            a = dir * (vMax - toward) / dt;
        else
            a = dir * aAcc;
        if (std::abs(e) > 1e-3)
            last = k * dt;
        if (std::abs(e) < 1e-4 && std::abs(v) < 0.05)
            break;
        x += v * dt + 0.5 * a * dt * dt;
        v += a * dt;
    }
    return last;
}

double profileSettleTime(const BangBang1D &p)
{
    double last = 0.0;
    for (double t = 0.0; t <= p.totalTime(); t += 1e-5)
        if (std::abs(p.position(t) - p.target()) > 1e-3)
            last = t;
    return last;
}
} // namespace

class TestBangBang1D : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void trapezoidFromRest()
    {
        // vMax 2, aAcc 2, aDec 4, 4 m: up to 2 m/s in 1 s (1 m), down in 0.5 s
        // (0.5 m), cruise 2.5 m at 2 m/s = 1.25 s: 2.75 s.
        const BangBang1D p(0.0, 0.0, 4.0, 2.0, 2.0, 4.0);
        QVERIFY(std::abs(p.totalTime() - 2.75) < kTol);
        QVERIFY(std::abs(p.position(1.0) - 1.0) < kTol);
        QVERIFY(std::abs(p.velocity(0.5) - 1.0) < kTol);
        QVERIFY(std::abs(p.acceleration(0.5) - 2.0) < kTol);
        QVERIFY(std::abs(p.position(2.25) - 3.5) < kTol);
        QVERIFY(std::abs(p.acceleration(1.5)) < kTol);
        // 0.25 s into braking: v = 2 − 4·0.25 = 1, x = 3.5 + 0.5 − 0.125.
        QVERIFY(std::abs(p.velocity(2.5) - 1.0) < kTol);
        QVERIFY(std::abs(p.position(2.5) - 3.875) < kTol);
        QVERIFY(std::abs(p.acceleration(2.5) + 4.0) < kTol);
        QVERIFY(std::abs(p.position(10.0) - 4.0) < kTol && p.velocity(10.0) == 0.0);
        // Mirrored: the same move backwards.
        const BangBang1D m(0.0, 0.0, -4.0, 2.0, 2.0, 4.0);
        QVERIFY(std::abs(m.totalTime() - 2.75) < kTol);
        QVERIFY(std::abs(m.position(1.0) + 1.0) < kTol);
    }

    void triangleFromRest()
    {
        // 0.75 m: vp²/(2·2) + vp²/(2·4) = 0.75 → vp = √2, times √2/2 + √2/4.
        const BangBang1D p(1.0, 0.0, 1.75, 2.0, 2.0, 4.0);
        QCOMPARE(p.phaseCount(), 2);
        QVERIFY(std::abs(p.totalTime() - 0.75 * std::sqrt(2.0)) < kTol);
        QVERIFY(std::abs(p.velocity(std::sqrt(2.0) / 2.0) - std::sqrt(2.0)) < 1e-9);
        QVERIFY(std::abs(p.position(std::sqrt(2.0) / 2.0) - 1.5) < 1e-9);
    }

    void movingAway()
    {
        // v0 = −2 with the target 1 m ahead: brake 0.5 s to x = −0.5, then
        // 1.5 m from rest: vp² = 2·2·4·1.5/6 = 4 → vp = 2 (just vMax), 1 s + 0.5 s.
        const BangBang1D p(0.0, -2.0, 1.0, 2.0, 2.0, 4.0);
        QVERIFY(std::abs(p.totalTime() - 2.0) < kTol);
        QVERIFY(std::abs(p.position(0.5) + 0.5) < kTol);
        QVERIFY(std::abs(p.velocity(0.5)) < kTol);
        QVERIFY(std::abs(p.acceleration(0.25) - 4.0) < kTol); // braking, not the drive's 2
        QVERIFY(std::abs(p.position(1.5) - 0.5) < kTol);
        QVERIFY(std::abs(p.velocity(1.5) - 2.0) < kTol);
        QVERIFY(std::abs(p.position(2.0) - 1.0) < kTol);
    }

    void overspeedStart()
    {
        // v0 = 3 > vMax = 2, 10 m: brake 0.25 s ((9 − 4)/8 = 0.625 m), cruise
        // 10 − 9/8 = 8.875 m (4.4375 s), brake 0.5 s: 5.1875 s.
        const BangBang1D p(0.0, 3.0, 10.0, 2.0, 2.0, 4.0);
        QVERIFY(std::abs(p.totalTime() - 5.1875) < kTol);
        QVERIFY(std::abs(p.position(0.25) - 0.625) < kTol);
        QVERIFY(std::abs(p.velocity(0.25) - 2.0) < kTol);
        QVERIFY(std::abs(p.velocity(3.0) - 2.0) < kTol);
        QVERIFY(std::abs(p.position(4.6875) - 9.5) < kTol);
    }

    void tooFastToStopOvershootsAndComesBack()
    {
        // v0 = 2, 0.25 m: stopping takes 0.5 m, so brake 0.5 s to x = 0.5 and
        // come back 0.25 m from rest: vp = √(2/3), 0.75·vp.
        const BangBang1D p(0.0, 2.0, 0.25, 2.0, 2.0, 4.0);
        const double vp = std::sqrt(2.0 / 3.0);
        QVERIFY(std::abs(p.totalTime() - (0.5 + 0.75 * vp)) < kTol);
        QVERIFY(std::abs(p.position(0.5) - 0.5) < kTol);
        QVERIFY(std::abs(p.velocity(0.5 + 0.5 * vp) + vp) < kTol);
        QVERIFY(std::abs(p.position(5.0) - 0.25) < kTol);
    }

    void zeroDistance()
    {
        const BangBang1D rest(3.0, 0.0, 3.0, 2.0, 2.0, 4.0);
        QCOMPARE(rest.totalTime(), 0.0);
        QCOMPARE(rest.position(0.0), 3.0);
        QCOMPARE(rest.position(1.0), 3.0);
        QCOMPARE(rest.velocity(0.0), 0.0);
        // Moving at 1 m/s over the target: stop 1/8 m past (0.25 s), back from
        // rest: vp² = 2·2·4·0.125/6 = 1/3, 0.75·vp.
        const BangBang1D moving(0.0, 1.0, 0.0, 2.0, 2.0, 4.0);
        QVERIFY(std::abs(moving.totalTime() - (0.25 + 0.75 * std::sqrt(1.0 / 3.0))) < kTol);
        QVERIFY(std::abs(moving.position(0.25) - 0.125) < kTol);
    }

    void durationMatchesProfile()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 500; ++i) {
            const double x0 = 3 * u(rng), v0 = 4 * u(rng), x1 = 3 * u(rng);
            const BangBang1D p(x0, v0, x1, 3.0, 4.0, 5.0);
            QVERIFY(std::abs(BangBang1D::duration(x0, v0, x1, 3.0, 4.0, 5.0) - p.totalTime()) < 1e-12);
        }
    }

    void randomStartsAreFeasibleContinuousAndOptimal()
    {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 40; ++i) {
            const double vMax = 1.0 + 2.0 * std::abs(u(rng)), aAcc = 1.0 + 3.0 * std::abs(u(rng));
            const double aDec = aAcc * (1.0 + std::abs(u(rng)));
            const double x0 = 2 * u(rng), v0 = 1.3 * vMax * u(rng), x1 = 3 * u(rng);
            const BangBang1D p(x0, v0, x1, vMax, aAcc, aDec);
            // Integrate the acceleration (a second computation of v and x).
            double x = x0, v = v0;
            const double dt = 1e-4;
            for (double t = 0.0; t < p.totalTime(); t += dt) {
                const double a = p.acceleration(t + 0.5 * dt);
                QVERIFY(std::abs(p.velocity(t)) <= std::max(vMax, std::abs(v0)) + 1e-9);
                QVERIFY(std::abs(a) <= aDec + 1e-9);
                if (a * p.velocity(t + 0.5 * dt) > 0.0) // speeding up
                    QVERIFY(std::abs(a) <= aAcc + 1e-9);
                x += v * dt + 0.5 * a * dt * dt;
                v += a * dt;
            }
            QVERIFY2(std::abs(x - x1) < 2e-3 && std::abs(v) < 2e-2, qPrintable(QString("case %1").arg(i)));
            QVERIFY(std::abs(p.position(p.totalTime()) - x1) < 1e-12);
            // No faster control settles within 1 mm.
            const double simulated = simulatedTime(x0, v0, x1, vMax, aAcc, aDec);
            const double profile = profileSettleTime(p);
            QVERIFY2(std::abs(simulated - profile) < 3e-3,
                     qPrintable(QString("case %1: simulated %2 s, profile %3 s").arg(i).arg(simulated).arg(profile)));
        }
    }
};

QTEST_APPLESS_MAIN(TestBangBang1D)
#include "tst_bangbang1d.moc"
