#include "lti/StepCsv.h"
#include "lti/StepIdentification.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl::lti;

namespace {

// y = K u (1 − e^{−(t−θ)/τ}) + noise, sampled every 1 ms as the thesis did (Fig. 3.6).
TimeSeries fopdt(double k, double tau, double theta, double u, double duration, double noise, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, noise);
    TimeSeries s;
    for (double t = 0.0; t <= duration + 1e-12; t += 0.001)
        s.append(t, (t > theta ? k * u * (1.0 - std::exp(-(t - theta) / tau)) : 0.0) + (noise > 0 ? n(rng) : 0.0));
    return s;
}

} // namespace

class TestStepIdentification : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void recoversExactModel()
    {
        const TimeSeries d = fopdt(0.9, 0.0215, 0.025, 600.0, 0.3, 0.0, 1);
        const StepFit fit = StepIdentification::fitLeastSquares(d, 600.0);
        QVERIFY2(fit.model.has_value(), qPrintable(fit.error));
        QVERIFY(std::abs(fit.model->gain - 0.9) < 1e-4);
        QVERIFY(std::abs(fit.model->tau_s - 0.0215) < 2e-5);
        QVERIFY(std::abs(fit.model->delay_s - 0.025) < 2e-5);
        QVERIFY(fit.model->rmse < 0.05);
        QVERIFY(fit.warnings.isEmpty());
    }

    void noisyDataGivesModelWithResidual()
    {
        // 2 Hz noise on a 540 Hz step, the scale of a period-capture speed estimate.
        const TimeSeries d = fopdt(0.9, 0.0215, 0.025, 600.0, 0.3, 2.0, 42);
        const StepFit fit = StepIdentification::fitLeastSquares(d, 600.0);
        QVERIFY(fit.model.has_value());
        QVERIFY(std::abs(fit.model->gain - 0.9) < 0.005);
        QVERIFY(std::abs(fit.model->tau_s - 0.0215) < 0.001);
        QVERIFY(std::abs(fit.model->delay_s - 0.025) < 0.001);
        QVERIFY(std::abs(fit.model->rmse - 2.0) < 0.3); // the residual is the noise
        QVERIFY(fit.model->r2 > 0.999);
    }

    void thesisRuleIgnoresTheDelay()
    {
        // The 63 % rule measured from the step lumps the dead time into τ: τ₆₃ = θ + τ
        // (this is how the thesis got 46.5 ms from a curve with a 25 ms delay).
        const TimeSeries d = fopdt(0.9, 0.0215, 0.025, 600.0, 0.4, 0.0, 1);
        const StepFit rule = StepIdentification::fitSixtyThreePercent(d, 600.0);
        QVERIFY(rule.model.has_value());
        QVERIFY(std::abs(rule.model->tau_s - (0.025 + 0.0215)) < 2e-4);
        QVERIFY(std::abs(rule.model->gain - 0.9) < 1e-3);
        QCOMPARE(rule.model->delay_s, 0.0);
        const StepFit ls = StepIdentification::fitLeastSquares(d, 600.0);
        QVERIFY(ls.model->rmse < 0.1 * rule.model->rmse); // the dead-time model fits far better
    }

    void refusesWhatCannotBeFitted()
    {
        TimeSeries shortData;
        for (int i = 0; i < 5; ++i)
            shortData.append(i * 0.001, i);
        StepFit f = StepIdentification::fitLeastSquares(shortData, 600.0);
        QVERIFY(!f.model);
        QVERIFY(f.error.contains("too short"));

        TimeSeries flat = fopdt(0.0, 0.02, 0.0, 600.0, 0.2, 1.0, 3);
        f = StepIdentification::fitLeastSquares(flat, 600.0);
        QVERIFY(!f.model);
        QVERIFY2(f.error.contains("flat"), qPrintable(f.error));

        TimeSeries bad = fopdt(0.9, 0.02, 0.0, 600.0, 0.1, 0.0, 1);
        bad.value[10] = NAN;
        f = StepIdentification::fitLeastSquares(bad, 600.0);
        QVERIFY(f.error.contains("not finite"));

        TimeSeries backwards = fopdt(0.9, 0.02, 0.0, 600.0, 0.1, 0.0, 1);
        backwards.t[20] = backwards.t[19];
        QVERIFY(StepIdentification::fitLeastSquares(backwards, 600.0).error.contains("does not increase"));
        QVERIFY(StepIdentification::fitLeastSquares(fopdt(0.9, 0.02, 0.0, 600, 0.1, 0, 1), 0.0).error.contains("input step"));
    }

    void warnsWhenTheModelCannotMeanMuch()
    {
        // Underdamped second-order data: overshoot → warning.
        TimeSeries osc;
        const double wn = 60.0, zeta = 0.3, wd = wn * std::sqrt(1 - zeta * zeta);
        for (double t = 0.0; t <= 0.3; t += 0.001)
            osc.append(t, 540.0 * (1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t))));
        StepFit f = StepIdentification::fitLeastSquares(osc, 600.0);
        QVERIFY(f.model.has_value());
        QVERIFY(f.warnings.join(" ").contains("overshoots"));
        // A record cut before it settles → warning.
        f = StepIdentification::fitLeastSquares(fopdt(0.9, 0.1, 0.0, 600.0, 0.08, 0.0, 1), 600.0);
        QVERIFY(f.model.has_value());
        QVERIFY(f.warnings.join(" ").contains("not settled"));
    }

    void csvFormats()
    {
        StepCsvRead r = StepCsv::parse("# comment\nt_ms,hall_hz\n0,0\n1,10.5\n2;20\n3\t30\n", "a.csv");
        QVERIFY2(r.series.has_value(), qPrintable(r.error));
        QCOMPARE(r.series->size(), size_t(4));
        QCOMPARE(r.series->t[1], 0.001); // milliseconds header
        QCOMPARE(r.series->value[2], 20.0);
        r = StepCsv::parse("time,value\n0 1\n0.5 2\n", "b.csv");
        QCOMPARE(r.series->t[1], 0.5);
        // round trip through format()
        const TimeSeries s = fopdt(0.9, 0.02, 0.01, 600.0, 0.05, 0.0, 1);
        r = StepCsv::parse(StepCsv::format(s), "c.csv");
        QCOMPARE(r.series->size(), s.size());
        QVERIFY(std::abs(r.series->value.back() - s.value.back()) < 1e-6);
    }

    void csvErrorsNameTheLine()
    {
        StepCsvRead r = StepCsv::parse("t,v\n0,1\n0.1,x\n", "bad.csv");
        QVERIFY(!r.series);
        QVERIFY2(r.error.contains("bad.csv: line 3"), qPrintable(r.error));
        r = StepCsv::parse("0,1\n0.1,2,3\n", "bad.csv");
        QVERIFY(r.error.contains("line 2") && r.error.contains("two columns"));
        r = StepCsv::parse("0,1\n0,2\n", "bad.csv");
        QVERIFY(r.error.contains("does not increase"));
        r = StepCsv::parse("0,1\n0.1,inf\n", "bad.csv");
        QVERIFY(r.error.contains("not finite"));
        QVERIFY(StepCsv::parse("", "empty.csv").error.contains("no samples"));
        QVERIFY(StepCsv::read("/nonexistent/step.csv").error.contains("cannot open"));
    }
};

QTEST_APPLESS_MAIN(TestStepIdentification)
#include "tst_stepidentification.moc"
