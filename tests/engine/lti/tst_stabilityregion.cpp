#include "lti/ControllerDesign.h"
#include "lti/LinearStabilityRegion.h"
#include "lti/StabilityMap.h"

#include <QtTest>

#include <cmath>

using namespace ssl::lti;

namespace {

TransferFunction firstOrderZ(double b, double p, double ts)
{
    return TransferFunction::discrete(Polynomial::constant(b), Polynomial::fromDescending({1.0, -p}), ts);
}

// Largest distance of a root from the stability boundary (0 for s, 1 for z).
double boundaryMargin(const Polynomial &p, Domain domain)
{
    double m = INFINITY;
    for (const auto &r : p.roots())
        m = std::min(m, domain == Domain::Continuous ? std::abs(r.real()) : std::abs(std::abs(r) - 1.0));
    return m;
}

void requireSweepsAgree(const AffineCharacteristic &loop, const GainAxis &x, const GainAxis &y)
{
    const StabilityMap analytic = sweepStability(loop, x, y, StabilityMethod::Analytic);
    const StabilityMap poles = sweepStability(loop, x, y, StabilityMethod::PoleMagnitude);
    int disagreements = 0, stable = 0;
    for (int iy = 0; iy < y.steps; ++iy) {
        for (int ix = 0; ix < x.steps; ++ix) {
            stable += analytic.at(ix, iy) ? 1 : 0;
            if (analytic.at(ix, iy) == poles.at(ix, iy))
                continue;
            // Only a point on the boundary itself may differ (a root exactly on it).
            const Polynomial p = loop.at(x.value(ix), y.value(iy));
            QVERIFY2(boundaryMargin(p, loop.domain) < 1e-7,
                     qPrintable(QString("disagree at %1, %2").arg(x.value(ix)).arg(y.value(iy))));
            ++disagreements;
        }
    }
    QVERIFY(stable > 0);
    QVERIFY(stable < x.steps * y.steps);
    QVERIFY(disagreements <= x.steps + y.steps);
}

} // namespace

class TestStabilityRegion : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void juryRegionOfFirstOrderPlantInClosedForm()
    {
        // Loop (z−1)(z−p) + (b/Ts)((Ts Kp + Kd) z − Kd), derived by hand:
        //   P(1) = b Kp > 0                       → Kp > 0
        //   |a0| < 1, a0 = p − (b/Ts) Kd          → Kd > (p − 1) Ts / b
        //   P(−1) = 2(1 + p) − (b/Ts)(Ts Kp + 2Kd) → Kd < (1 + p) Ts / b − (Ts/2) Kp
        for (const auto &[b, p] : {std::pair{0.036, 0.96}, std::pair{0.9 * (1 - std::exp(-0.002 / 0.0465)), std::exp(-0.002 / 0.0465)}}) {
            const double ts = 0.002;
            const auto loop = AffineCharacteristic::ofLoop(GainParametrizedController::incrementalPd(ts), firstOrderZ(b, p, ts));
            const auto cond = linearStabilityConditions(loop);
            QVERIFY(cond.has_value());
            const RegionEdges e = regionEdges(*cond);
            QVERIFY(std::abs(e.g1Min - 0.0) < 1e-12);
            QVERIFY(std::abs(e.g2Min - (p - 1.0) * ts / b) < 1e-12);
            QVERIFY(std::abs(e.g2MaxAtG1Zero - (1.0 + p) * ts / b) < 1e-12);
            QVERIFY(std::abs(e.g2MaxSlope - (-ts / 2.0)) < 1e-12);
            // Right corner: upper line meets Kd_min.
            QVERIFY(std::abs(e.g1Max - ((1.0 + p) * ts / b - (p - 1.0) * ts / b) / (ts / 2.0)) < 1e-9);
        }
    }

    void thesisEq347Corrected()
    {
        // With the thesis's G(z) = 0.036/(z − 0.96): Kd_min = −0.04/18 = −0.00222, not −0.04.
        const auto loop = AffineCharacteristic::ofLoop(GainParametrizedController::incrementalPd(0.002),
                                                       firstOrderZ(0.036, 0.96, 0.002));
        const RegionEdges e = regionEdges(*linearStabilityConditions(loop));
        QVERIFY(std::abs(e.g2Min - (-0.04 / 18.0)) < 1e-12);
        QVERIFY(std::abs(e.g2MaxAtG1Zero - 3.92 / 36.0) < 1e-12); // 0.10889, as the thesis has it
        QVERIFY(std::abs(e.g2MaxSlope - (-0.001)) < 1e-12);
        // A point the thesis's region admits but the true one does not:
        QVERIFY(!isStable(loop.at(10.0, -0.02), Domain::Discrete));
        QVERIFY(!isStable(loop.at(10.0, -0.02), Domain::Discrete, StabilityMethod::PoleMagnitude));
    }

    void routhRegionWithActuator()
    {
        // s(s + 4000)(s + b) + K (Kp s + Ki): a3 = 1, a2 = 4000 + b, a1 = 4000 b + K Kp, a0 = K Ki.
        // Routh: Ki > 0 and a2 a1 > a0 → Ki < a2 (4000 b + K Kp) / K.
        const double b = 21.35, k = 76800.0; // the thesis's own numbers (eq. 3.23)
        const auto plant = TransferFunction::continuous(Polynomial::constant(k),
                                                        Polynomial::fromDescending({1.0, 4000.0 + b, 4000.0 * b}));
        const auto loop = AffineCharacteristic::ofLoop(GainParametrizedController::continuousPi(), plant);
        const RegionEdges e = regionEdges(*linearStabilityConditions(loop));
        const double a2 = 4000.0 + b;
        QVERIFY(std::abs(e.g2Min) < 1e-12);
        QVERIFY(std::abs(e.g2MaxAtG1Zero - a2 * 4000.0 * b / k) < 1e-6); // 4471.6 (thesis: 4471)
        QVERIFY(std::abs(e.g2MaxSlope - a2) < 1e-9);                      // 4021.35 (thesis: 4020)
        QVERIFY(std::abs(e.g1Min - (-4000.0 * b / k)) < 1e-9);            // −1.112
    }

    void routhRegionIdealCase()
    {
        // s² + (a Kp + b) s + a Ki: Kp > −b/a, Ki > 0 (eq. 3.13 with b = 1/0.0465).
        const double a = 0.9 / 0.0465, b = 1.0 / 0.0465;
        const auto plant = TransferFunction::continuous(Polynomial::constant(a), Polynomial::fromDescending({1.0, b}));
        const auto loop = AffineCharacteristic::ofLoop(GainParametrizedController::continuousPi(), plant);
        const RegionEdges e = regionEdges(*linearStabilityConditions(loop));
        QVERIFY(std::abs(e.g1Min - (-b / a)) < 1e-12); // −1.111
        QVERIFY(std::abs(e.g2Min) < 1e-12);
        QVERIFY(std::isnan(e.g2MaxAtG1Zero)); // unbounded above
    }

    void analyticAndPoleSweepsAgree()
    {
        const WheelMotorConfig c;
        requireSweepsAgree(ControllerDesign::continuousLoop(c), ControllerDesign::defaultKpAxis(90),
                           ControllerDesign::defaultKiAxis(c, 90));
        requireSweepsAgree(ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, false),
                           ControllerDesign::defaultKpDisAxis(c, 90), ControllerDesign::defaultKdDisAxis(c, 90));
        requireSweepsAgree(ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::FirstOrder, false),
                           ControllerDesign::defaultKpDisAxis(c, 90), ControllerDesign::defaultKdDisAxis(c, 90));
        // With the 25 ms delay: a degree-16 characteristic polynomial.
        requireSweepsAgree(ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, true),
                           GainAxis{0.0, 0.5, 60}, GainAxis{-0.01, 0.03, 60});
    }

    void sweepMatchesClosedFormOnFirstOrderPlant()
    {
        const WheelMotorConfig c;
        const auto loop = ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::FirstOrder, false);
        const auto cond = *linearStabilityConditions(loop);
        const GainAxis x = ControllerDesign::defaultKpDisAxis(c, 120), y = ControllerDesign::defaultKdDisAxis(c, 120);
        const StabilityMap map = sweepStability(loop, x, y);
        for (int iy = 0; iy < y.steps; ++iy) {
            for (int ix = 0; ix < x.steps; ++ix) {
                bool inside = true;
                for (const auto &h : cond)
                    inside = inside && h.contains(x.value(ix), y.value(iy));
                if (inside != map.at(ix, iy))
                    QVERIFY(boundaryMargin(loop.at(x.value(ix), y.value(iy)), Domain::Discrete) < 1e-7);
            }
        }
    }

    void delayShrinksTheRegion()
    {
        // The 25 ms response delay (Fig. 3.6) is 12.5 samples. On a window around the design
        // point the stable set shrinks, and the thesis's gains (Kp = 2, Ki = 105, i.e.
        // Kp_dis = 0.21, Kd_dis = 0.004) leave it: both tests say so.
        const WheelMotorConfig c;
        const GainAxis x{0.0, 0.5, 101}, y{-0.003, 0.012, 101};
        const auto delayed = ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, true);
        const double without = sweepStability(ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, false), x, y).stableFraction();
        const double with = sweepStability(delayed, x, y).stableFraction();
        QVERIFY2(with < 0.6 * without, qPrintable(QString("%1 vs %2").arg(with).arg(without)));
        QVERIFY(with > 0.05);
        QCOMPARE(delayed.degree(), 16); // 2 plant + 13 delay states + 1 controller
        QVERIFY(!isStable(delayed.at(c.kpDis, c.kdDis), Domain::Discrete));
        QVERIFY(!isStable(delayed.at(c.kpDis, c.kdDis), Domain::Discrete, StabilityMethod::PoleMagnitude));
        QVERIFY(isStable(delayed.at(0.05, 0.002), Domain::Discrete));
        QVERIFY(isStable(delayed.at(0.05, 0.002), Domain::Discrete, StabilityMethod::PoleMagnitude));
    }

    void framingZoomsOntoTheStableSet()
    {
        // On the default window the delayed loop's stable set is smaller than one cell of an
        // 80-point probe; the framed window shows it filling a good share and keeps the
        // design point in view.
        const WheelMotorConfig c;
        const auto loop = ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, true);
        const auto [x, y] = ControllerDesign::frameStableRegion(loop, ControllerDesign::defaultKpDisAxis(c),
                                                                ControllerDesign::defaultKdDisAxis(c), c.kpDis, c.kdDis, 100);
        QCOMPARE(x.steps, 100);
        QVERIFY(x.min <= c.kpDis && c.kpDis <= x.max);
        QVERIFY(y.min <= c.kdDis && c.kdDis <= y.max);
        QVERIFY(x.max - x.min < 1.0); // zoomed from a 130-wide window
        const double fraction = sweepStability(loop, x, y).stableFraction();
        QVERIFY2(fraction > 0.15, qPrintable(QString::number(fraction)));
        // A region that already fills the window is left alone.
        const auto [x2, y2] = ControllerDesign::frameStableRegion(ControllerDesign::continuousLoop(c),
                                                                  ControllerDesign::defaultKpAxis(), ControllerDesign::defaultKiAxis(c), 2.0, 105.0, 50);
        QCOMPARE(x2.min, ControllerDesign::defaultKpAxis().min);
        QCOMPARE(y2.max, ControllerDesign::defaultKiAxis(c).max);
    }
};

QTEST_APPLESS_MAIN(TestStabilityRegion)
#include "tst_stabilityregion.moc"
