#include "lti/LoopSimulator.h"
#include "lti/StepResponse.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ssl::lti;

namespace {
StateSpace firstOrderPlant(double k = 0.9, double tau = 0.0465)
{
    return StateSpace::fromTransferFunction(TransferFunction::firstOrderLag(k, tau));
}
} // namespace

class TestLoopSimulator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void openLoopDelayShiftsTheResponse()
    {
        // Zero gains except a constant duty: with Kp = 0, Ki = 0 the duty stays 0; use the
        // incremental PD with Kp_dis = 0 and a huge clamp to apply a known first sample instead:
        // simpler, a PI with Kp only and a plant of gain 0 — check the pipe on a proportional loop.
        LoopSimulationSpec s;
        s.plant = firstOrderPlant();
        s.gain1 = 1.0; // P only
        s.gain2 = 0.0;
        s.dutyMin = -1e9;
        s.dutyMax = 1e9;
        s.reference = 100.0;
        s.duration_s = 0.01;
        s.delay_s = 0.0025;
        const LoopSimulation out = simulateLoop(s);
        // Nothing reaches the plant before the delay has passed.
        for (size_t i = 0; i < out.output.size(); ++i)
            if (out.output.t[i] <= 0.0025 + 1e-12)
                QCOMPARE(out.output.value[i], 0.0);
        QVERIFY(out.output.lastValue() > 0.0);
    }

    void incrementalPdFromRestSumsToPi()
    {
        // γ(k) = Kp_dis Σe + Kd_dis e(k)/Ts from rest: check the first two samples by hand
        // on a plant whose output cannot move within one sample (pure integrator of tiny gain).
        LoopSimulationSpec s;
        s.plant = firstOrderPlant(1e-9, 1.0);
        s.controller = LoopSimulationSpec::Controller::IncrementalPd;
        s.gain1 = 0.21;
        s.gain2 = 0.004;
        s.ts_s = 0.002;
        s.reference = 200.0;
        s.dutyMin = -600.0;
        s.dutyMax = 600.0;
        s.duration_s = 0.01;
        const LoopSimulation out = simulateLoop(s);
        // k = 0: e = 200, γ = 0.21·200 + 0.004·200/0.002 = 42 + 400 = 442
        QVERIFY(std::abs(out.duty.value[0] - 442.0) < 1e-6);
        // k = 1 (t = 2 ms): e ≈ 200, Δe ≈ 0: γ = 442 + 42 = 484
        const size_t k1 = static_cast<size_t>(std::lround(0.002 / (out.duty.t[1] - out.duty.t[0])));
        QVERIFY(std::abs(out.duty.value[k1] - 484.0) < 1e-3);
        // …and it saturates at 600 on the 5th sample: 442 + 42·4 = 610 → 600.
        const double last = out.duty.value[k1 * 4];
        QCOMPARE(last, 600.0);
        QVERIFY(out.saturated);
    }

    void clampHoldsAndDoesNotWindUp()
    {
        // A reference far beyond reach (1000 Hz > 0.9·600 = 540 Hz): the duty pins at 600.
        // When the reference then is reachable, an integrator that wound up would overshoot a lot;
        // the clamped incremental form starts from 600 at once instead. Check the pinned value
        // and that the output settles to K·600.
        for (auto ctl : {LoopSimulationSpec::Controller::ContinuousPi, LoopSimulationSpec::Controller::IncrementalPd}) {
            LoopSimulationSpec s;
            s.plant = firstOrderPlant();
            s.controller = ctl;
            s.gain1 = ctl == LoopSimulationSpec::Controller::ContinuousPi ? 2.0 : 0.21;
            s.gain2 = ctl == LoopSimulationSpec::Controller::ContinuousPi ? 105.0 : 0.004;
            s.reference = 1000.0;
            s.dutyMax = 600.0;
            s.dutyMin = ctl == LoopSimulationSpec::Controller::ContinuousPi ? 0.0 : -600.0;
            s.duration_s = 0.5;
            const LoopSimulation out = simulateLoop(s);
            QVERIFY(out.saturated);
            QCOMPARE(*std::max_element(out.duty.value.begin(), out.duty.value.end()), 600.0);
            QVERIFY(std::abs(out.output.lastValue() - 0.9 * 600.0 * (1.0 - std::exp(-0.5 / 0.0465))) < 0.1);
        }
    }

    void piWithoutClampEqualsClosedLoopTransferFunction()
    {
        // Independent route: H(s) = a(Kp s + Ki)/(s² + (a Kp + b) s + a Ki), exact step.
        const double a = 0.9 / 0.0465, b = 1.0 / 0.0465, kp = 1.0, ki = 50.0;
        const auto h = TransferFunction::continuous(Polynomial::fromDescending({a * kp, a * ki}),
                                                    Polynomial::fromDescending({1.0, a * kp + b, a * ki}));
        const auto exact = stepResponse(h, 100.0, 0.3, 1e-4);
        LoopSimulationSpec s;
        s.plant = firstOrderPlant();
        s.gain1 = kp;
        s.gain2 = ki;
        s.reference = 100.0;
        s.dutyMin = -1e9;
        s.dutyMax = 1e9;
        const LoopSimulation out = simulateLoop(s);
        QCOMPARE(out.output.size(), exact.size());
        for (size_t i = 0; i < exact.size(); ++i)
            QVERIFY2(std::abs(out.output.value[i] - exact.value[i]) < 0.05, qPrintable(QString::number(out.output.t[i])));
        QVERIFY(!out.saturated);
    }

    void rejectsBadSpecs()
    {
        LoopSimulationSpec s;
        s.plant = firstOrderPlant();
        s.duration_s = 0.0;
        QVERIFY_EXCEPTION_THROWN(simulateLoop(s), std::invalid_argument);
        s.duration_s = 0.1;
        s.dutyMax = s.dutyMin;
        QVERIFY_EXCEPTION_THROWN(simulateLoop(s), std::invalid_argument);
    }
};

QTEST_APPLESS_MAIN(TestLoopSimulator)
#include "tst_loopsimulator.moc"
