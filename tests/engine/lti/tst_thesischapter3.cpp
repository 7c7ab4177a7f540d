// Thesis chapter 3, eq. by eq., against values derived here by hand (closed
// forms written out in this file), not taken from the toolkit's output.
// Where the thesis's printed number differs, the comment says so and
// docs/thesis-errata.md explains why.
#include "lti/ControllerDesign.h"
#include "lti/Discretization.h"
#include "lti/StepMetrics.h"
#include "lti/StepResponse.h"
#include "lti/WheelMotorConfig.h"

#include <QtTest>

#include <cmath>

using namespace ssl::lti;

namespace {

constexpr double kTau = 0.0465;  // s, Fig. 3.7
constexpr double kGain = 0.9;    // Hz per duty step, eq. 3.8
constexpr double kTs = 0.002;    // s
constexpr double kB = 1.0 / kTau;          // 21.505 s⁻¹ (the thesis uses 21.5 in 3.9, 21.35 later)
constexpr double kA = kGain / kTau;        // 19.355 Hz/(step·s)
constexpr double kMotor = 45.0 / kTau;     // 967.74 (thesis eq. 3.22: 960)
constexpr double kLoop = 80.0 * kMotor;    // 77419.4 (thesis eq. 3.23: 76800)

bool near(double a, double b, double tol)
{
    return std::abs(a - b) <= tol;
}

// Real root by Newton, then the quadratic: an independent cubic solver.
std::array<std::complex<double>, 3> cubicRoots(double a2, double a1, double a0)
{
    double x = -a2;
    for (int i = 0; i < 100; ++i)
        x -= (((x + a2) * x + a1) * x + a0) / ((3.0 * x + 2.0 * a2) * x + a1);
    const double b1 = a2 + x, b0 = a1 + x * b1;
    const std::complex<double> s = std::sqrt(std::complex<double>(b1 * b1 - 4.0 * b0));
    return {std::complex<double>(x), (-b1 + s) / 2.0, (-b1 - s) / 2.0};
}

// Step response of (c1 s + c0)/(s² + 2σ s + ω0²) for complex poles, analytic.
double secondOrderStep(double c1, double c0, double twoSigma, double w0sq, double t)
{
    const double sigma = twoSigma / 2.0, wd = std::sqrt(w0sq - sigma * sigma);
    const double e = std::exp(-sigma * t);
    return c0 / w0sq * (1.0 - e * (std::cos(wd * t) + sigma / wd * std::sin(wd * t))) + c1 / wd * e * std::sin(wd * t);
}

bool hasRoot(const std::vector<std::complex<double>> &roots, std::complex<double> r, double tol)
{
    for (const auto &v : roots)
        if (std::abs(v - r) < tol)
            return true;
    return false;
}

} // namespace

class TestThesisChapter3 : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void eq39_openLoopPlant()
    {
        WheelMotorConfig c;
        c.includeActuator = false;
        const auto g = c.plant().normalized();
        // 0.9/(0.0465 s + 1) = 19.355/(s + 21.505); the thesis prints 19.35/(s + 21.5).
        QVERIFY(near(g.numerator().coefficient(0), kA, 1e-9));
        QVERIFY(near(g.denominator().coefficient(0), kB, 1e-9));
        QVERIFY(near(g.dcGain(), 0.9, 1e-12)); // eq. 3.8: 540/600
    }

    void eq312_eq318_idealClosedLoop()
    {
        WheelMotorConfig c;
        c.includeActuator = false;
        c.kp = 3.0;
        c.ki = 110.0;
        const auto r = ControllerDesign::analyse(c);
        const auto den = r.continuous.closedLoop.denominator().descending();
        const auto num = r.continuous.closedLoop.numerator().descending();
        // H = (a Kp s + a Ki) / (s² + (a Kp + b) s + a Ki) = (58.06 s + 2129.0)/(s² + 79.57 s + 2129.0).
        // Thesis eq. 3.18: (58 s + 2128)/(s² + 79.4 s + 2128) — its 79.4 uses b = 21.35, not 21.5.
        QVERIFY(near(num[0], kA * 3.0, 1e-9));
        QVERIFY(near(num[1], kA * 110.0, 1e-7));
        QVERIFY(near(den[1], kA * 3.0 + kB, 1e-9));
        QVERIFY(near(den[1], 79.570, 1e-3));
        QVERIFY(near(den[2], 2129.03, 1e-2));
        QVERIFY(r.continuous.stable);
    }

    void eq313_idealRegion()
    {
        WheelMotorConfig c;
        c.includeActuator = false;
        const auto r = ControllerDesign::analyse(c);
        // Kp > −b/a = −1/K = −1.111 (the thesis's −1.11 is right), Ki > 0.
        QVERIFY(near(r.continuous.regionEdges.g1Min, -1.0 / kGain, 1e-12));
        QVERIFY(near(r.continuous.regionEdges.g2Min, 0.0, 1e-12));
    }

    void fig312_idealStepResponse()
    {
        WheelMotorConfig c;
        c.includeActuator = false;
        c.kp = 3.0;
        c.ki = 110.0;
        const auto r = ControllerDesign::analyse(c);
        const double c1 = kA * 3.0, c0 = kA * 110.0, twoSigma = kA * 3.0 + kB, w0sq = kA * 110.0;
        const auto &s = r.continuous.closedLoopStep;
        for (size_t i = 0; i < s.size(); i += 97)
            QVERIFY(near(s.value[i], 200.0 * secondOrderStep(c1, c0, twoSigma, w0sq, s.t[i]), 1e-6));
        // Settling: last exit from ±2 % of 200 Hz on the analytic curve.
        double last = 0.0;
        for (double t = 0.0; t < 0.3; t += 1e-6)
            if (std::abs(200.0 * secondOrderStep(c1, c0, twoSigma, w0sq, t) - 200.0) > 4.0)
                last = t;
        QVERIFY(near(r.continuous.closedLoopMetrics.settlingTime_s, last, 2e-4));
        // Thesis: "approximately 100 msec" — right: 104 ms (the zero at −36.7 adds 5.6 % overshoot).
        QVERIFY(last > 0.07 && last < 0.11);
        // Open loop: 2 % settling = τ ln 50 = 182 ms ("180 msec"), 10 % steady-state error.
        QVERIFY(near(r.continuous.openLoopMetrics.settlingTime_s, kTau * std::log(50.0), 1e-4));
        QVERIFY(near(r.continuous.openLoopMetrics.steadyStateError, 20.0, 1e-9));
    }

    void eq322_eq323_withActuator()
    {
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        const auto plant = r.continuous.plant.normalized();
        // G_act G_mot = 80·967.74 / ((s + 4000)(s + 21.505)); thesis: 76800/((s + 4000)(s + 21.35)).
        QVERIFY(near(plant.numerator().coefficient(0), kLoop, 1e-6));
        QVERIFY(near(plant.denominator().coefficient(1), 4000.0 + kB, 1e-8));
        QVERIFY(near(plant.denominator().coefficient(0), 4000.0 * kB, 1e-6));
        const auto den = r.continuous.closedLoop.denominator().descending();
        QVERIFY(near(den[1], 4000.0 + kB, 1e-8));              // 4021.5 (thesis 4021.35)
        QVERIFY(near(den[2], 4000.0 * kB + kLoop * 2.0, 1e-5)); // 240860 (thesis 239000)
        QVERIFY(near(den[3], kLoop * 105.0, 1e-4));             // 8.129e6 (thesis 8.064e6)
    }

    void eq324_routhBound()
    {
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        // Ki < a2 (4000 b + K Kp)/K = 4468.3 + 4021.5 Kp; thesis 4471 + 4020 Kp (from its 21.35 / 76800).
        QVERIFY(near(r.continuous.regionEdges.g2MaxAtG1Zero, (4000.0 + kB) * 4000.0 * kB / kLoop, 1e-6));
        QVERIFY(near(r.continuous.regionEdges.g2MaxSlope, 4000.0 + kB, 1e-9));
        QVERIFY(near(r.continuous.regionEdges.g2MaxAtG1Zero, 4468.34, 0.01));
    }

    void eq325_eq327_polesAndZero()
    {
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        const auto expected = cubicRoots(4000.0 + kB, 4000.0 * kB + 2.0 * kLoop, 105.0 * kLoop);
        for (const auto &p : expected)
            QVERIFY(hasRoot(r.continuous.poles, p, 1e-6));
        // −3961.22, −30.14 ± 33.82i. Thesis: −3961.54, −29.9 ± 33.78i — right for its own
        // polynomial (checked next), which carries the 21.35/960 error.
        QVERIFY(hasRoot(r.continuous.poles, {-3961.22, 0.0}, 0.01));
        QVERIFY(hasRoot(r.continuous.poles, {-30.143, 33.816}, 0.001));
        const auto thesis = cubicRoots(4021.35, 239000.0, 8064000.0);
        QVERIFY(near(thesis[0].real(), -3961.54, 0.01));
        QVERIFY(near(std::abs(thesis[1].imag()), 33.78, 0.01));
        // Zero at −Ki/Kp = −52.5 (eq. 3.27, right).
        QCOMPARE(r.continuous.zeros.size(), size_t(1));
        QVERIFY(near(r.continuous.zeros[0].real(), -52.5, 1e-9));
    }

    void fig314_stepWithActuator()
    {
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        // The actuator pole is 130× further out than the dominant pair: the response is that
        // of the ideal loop within 1 % of the 200 Hz step ("negligible", 3.3.4).
        WheelMotorConfig ideal;
        ideal.includeActuator = false;
        const auto ri = ControllerDesign::analyse(ideal);
        for (size_t i = 0; i < r.continuous.closedLoopStep.size(); i += 50)
            QVERIFY(near(r.continuous.closedLoopStep.value[i], ri.continuous.closedLoopStep.value[i], 2.0));
        QVERIFY(near(r.continuous.closedLoopMetrics.steadyState, 200.0, 1e-9)); // eq. 3.30
        // Kp = 2 → initial duty 400 < 600: the PWM clamp never acts, so the clamped response is the
        // linear one, up to the simulator holding the PI output for its 0.1 ms grid (≤ 0.05 % of the step).
        for (size_t i = 0; i < r.continuous.saturatedStep.size(); i += 50)
            QVERIFY(near(r.continuous.saturatedStep.value[i], r.continuous.closedLoopStep.value[i], 0.1));
    }

    void eq336_eq339_discretePlant()
    {
        // e^{−4000 Ts} = e^{−8} = 3.35e-4 (thesis prints 0.00035); e^{−Ts/τ} = 0.95790 (0.96).
        const auto exact = ControllerDesign::discretePlant(WheelMotorConfig{}, ControllerDesign::DiscretePlant::Exact, false);
        const auto poles = exact.poles();
        QVERIFY(hasRoot(poles, {std::exp(-8.0), 0.0}, 1e-9));
        QVERIFY(hasRoot(poles, {std::exp(-kTs / kTau), 0.0}, 1e-9));
        QVERIFY(near(std::exp(-8.0), 3.3546e-4, 1e-8));
        // First-order approximation K(1−p)/(z−p) = 0.03789/(z − 0.95790); thesis 0.036/(z − 0.96).
        const auto first = ControllerDesign::discretePlant(WheelMotorConfig{}, ControllerDesign::DiscretePlant::FirstOrder, false).normalized();
        const double p = std::exp(-kTs / kTau);
        QVERIFY(near(first.numerator().coefficient(0), kGain * (1.0 - p), 1e-12));
        QVERIFY(near(first.denominator().coefficient(0), -p, 1e-12));
        QVERIFY(near(kGain * (1.0 - p), 0.037889, 1e-6));
        // Both keep the DC gain 0.9.
        QVERIFY(near(exact.dcGain(), kGain, 1e-9));
        QVERIFY(near(first.dcGain(), kGain, 1e-9));
    }

    void fig316_discreteMatchesContinuousAtSamples()
    {
        // ZOH is exact for a step: the discrete open-loop samples are the continuous response.
        const WheelMotorConfig c;
        const auto cont = stepResponse(c.plant(), 200.0, 0.2, 1e-4);
        const auto disc = stepResponse(zohDiscretize(c.plant(), kTs), 200.0, 0.2);
        for (size_t k = 0; k < disc.size(); ++k)
            QVERIFY(near(disc.value[k], cont.value[k * 20], 1e-9));
    }

    void eq346_eq347_juryRegion()
    {
        // The thesis's own plant 0.036/(z − 0.96): eq. 3.46 is right, eq. 3.47's Kd bound is not.
        const auto plant = TransferFunction::discrete(Polynomial::constant(0.036), Polynomial::fromDescending({1.0, -0.96}), kTs);
        const auto pd = GainParametrizedController::incrementalPd(kTs);
        const double kp = 0.21, kd = 0.004;
        const auto h = (pd.transferFunction(kp, kd) * plant).feedback().normalized();
        const auto den = h.denominator().descending();
        QVERIFY(near(den[1], -1.96 + 18.0 * (kTs * kp + kd), 1e-12));
        QVERIFY(near(den[2], 0.96 - 18.0 * kd, 1e-12));
        const auto num = h.numerator().descending();
        QVERIFY(near(num[0], 18.0 * (kTs * kp + kd), 1e-12));
        QVERIFY(near(num[1], -18.0 * kd, 1e-12));

        // Config-derived first-order plant: the JSON's jury_region.
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        const double p = std::exp(-kTs / kTau), b = kGain * (1.0 - p);
        QVERIFY(near(r.discrete.firstOrderEdges.g1Min, 0.0, 1e-12));
        QVERIFY(near(r.discrete.firstOrderEdges.g2Min, -kTs / kGain, 1e-12)); // (p−1)Ts/b = −Ts/K
        QVERIFY(near(r.discrete.firstOrderEdges.g2MaxAtG1Zero, (1.0 + p) * kTs / b, 1e-12));
        QVERIFY(near(r.discrete.firstOrderEdges.g2MaxSlope, -kTs / 2.0, 1e-12));
    }

    void firmwareGainsAreThePiDesign()
    {
        // Kp_dis = Ki·Ts = 0.21, Kd_dis = Kp·Ts = 0.004 make C(z) the backward-Euler PI,
        // so the digital loop behaves like Fig. 3.14: the same overshoot within a point.
        const auto r = ControllerDesign::analyse(WheelMotorConfig{});
        QVERIFY(r.discrete.stable);
        QVERIFY(near(r.discrete.linearMetrics.overshoot_pct, r.continuous.closedLoopMetrics.overshoot_pct, 1.0));
        QVERIFY(near(r.discrete.linearMetrics.steadyState, 200.0, 1e-6)); // eq. 3.50
        // And the simulated firmware loop (clamp ±600, fine grid) agrees with H(z) at the samples.
        const auto &sim = r.discrete.simulatedStep;
        const auto &lin = r.discrete.linearStep;
        const size_t stride = static_cast<size_t>(std::lround(kTs / 1e-4));
        for (size_t k = 0; k < lin.size() && k * stride < sim.size(); ++k)
            QVERIFY2(near(sim.value[k * stride], lin.value[k], 1e-6), qPrintable(QString("k=%1").arg(k)));
    }
};

QTEST_APPLESS_MAIN(TestThesisChapter3)
#include "tst_thesischapter3.moc"
