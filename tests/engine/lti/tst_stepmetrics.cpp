#include "lti/StepMetrics.h"
#include "lti/StepResponse.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace ssl::lti;

namespace {

// First t in [lo, hi] where f crosses `level` upward, by bisection.
double bisect(const std::function<double(double)> &f, double level, double lo, double hi)
{
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < level ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

class TestStepMetrics : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void firstOrder()
    {
        // 10–90 % rise = τ ln 9; 2 % settling = τ ln 50; no overshoot.
        const double tau = 0.0465;
        const auto r = stepResponse(TransferFunction::firstOrderLag(0.9, tau), 200.0, 0.5, 1e-5);
        StepMetricsOptions o;
        o.reference = 200.0;
        o.finalValue = 180.0;
        const StepMetrics m = measureStep(r, o);
        QVERIFY(std::abs(m.riseTime_s - tau * std::log(9.0)) < 2e-5);
        QVERIFY(std::abs(m.settlingTime_s - tau * std::log(50.0)) < 2e-5);
        QCOMPARE(m.overshoot_pct, 0.0);
        QVERIFY(std::isnan(m.peakTime_s));
        QCOMPARE(m.steadyState, 180.0);
        QCOMPARE(m.steadyStateError, 20.0); // the 10 % error of thesis Fig. 3.12
        QVERIFY(m.settled);
    }

    void underdampedSecondOrder()
    {
        // H = ωn² / (s² + 2ζωn s + ωn²): overshoot e^{−πζ/√(1−ζ²)}, peak π/ωd.
        const double zeta = 0.5, wn = 10.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
        const auto h = TransferFunction::continuous(Polynomial::constant(wn * wn),
                                                    Polynomial::fromDescending({1.0, 2.0 * zeta * wn, wn * wn}));
        const auto r = stepResponse(h, 1.0, 3.0, 1e-5);
        const StepMetrics m = measureStep(r, {});
        QVERIFY(std::abs(m.overshoot_pct - 100.0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta))) < 1e-3);
        QVERIFY(std::abs(m.peakTime_s - M_PI / wd) < 2e-5);

        const double phi = std::acos(zeta);
        const auto y = [&](double t) { return 1.0 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi); };
        const double t10 = bisect(y, 0.1, 0.0, M_PI / wd), t90 = bisect(y, 0.9, 0.0, M_PI / wd);
        QVERIFY(std::abs(m.riseTime_s - (t90 - t10)) < 2e-5);
        // 2 % settling: the last time |y − 1| = 0.02, found on the analytic response.
        double last = 0.0;
        for (double t = 0.0; t < 3.0; t += 1e-5)
            if (std::abs(y(t) - 1.0) > 0.02)
                last = t;
        QVERIFY2(std::abs(m.settlingTime_s - last) < 3e-5, qPrintable(QString::number(m.settlingTime_s - last)));
    }

    void neverSettlesAndEmpty()
    {
        TimeSeries ramp;
        for (int i = 0; i < 100; ++i)
            ramp.append(i * 0.01, std::sin(i * 0.5) * 10.0);
        StepMetricsOptions o;
        o.finalValue = 1.0;
        const StepMetrics m = measureStep(ramp, o);
        QVERIFY(!m.settled);
        QVERIFY(std::isnan(m.settlingTime_s));
        QVERIFY(std::isnan(measureStep(TimeSeries{}, {}).riseTime_s));
    }

    void negativeStep()
    {
        const auto r = stepResponse(TransferFunction::firstOrderLag(1.0, 0.1), -5.0, 1.0, 1e-5);
        const StepMetrics m = measureStep(r, {});
        QVERIFY(std::abs(m.riseTime_s - 0.1 * std::log(9.0)) < 1e-4);
        QCOMPARE(m.overshoot_pct, 0.0);
    }
};

QTEST_APPLESS_MAIN(TestStepMetrics)
#include "tst_stepmetrics.moc"
