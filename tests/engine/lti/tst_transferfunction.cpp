#include "lti/GainParametrizedController.h"
#include "lti/TransferFunction.h"

#include <QtTest>

#include <cmath>
#include <stdexcept>

using namespace ssl::lti;

namespace {
bool near(double a, double b, double rel = 1e-12)
{
    return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}
} // namespace

class TestTransferFunction : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void piAroundFirstOrderPlant()
    {
        // G = a/(s + b), C = Kp + Ki/s: H = a(Kp s + Ki) / (s² + (a Kp + b) s + a Ki)   (thesis eq. 3.12)
        const double a = 19.35, b = 21.5, kp = 3.0, ki = 110.0;
        const auto g = TransferFunction::continuous(Polynomial::constant(a), Polynomial::fromDescending({1.0, b}));
        const auto c = GainParametrizedController::continuousPi().transferFunction(kp, ki);
        const auto h = (c * g).feedback().normalized();
        const auto den = h.denominator().descending();
        const auto num = h.numerator().descending();
        QCOMPARE(den.size(), size_t(3));
        QVERIFY(near(den[0], 1.0));
        QVERIFY(near(den[1], a * kp + b));
        QVERIFY(near(den[2], a * ki));
        QCOMPARE(num.size(), size_t(2));
        QVERIFY(near(num[0], a * kp));
        QVERIFY(near(num[1], a * ki));
        QVERIFY(near(h.dcGain(), 1.0)); // the integrator removes the steady-state error (eq. 3.16)
    }

    void evaluationAndDcGain()
    {
        const auto g = TransferFunction::firstOrderLag(0.9, 0.0465);
        QVERIFY(near(g.dcGain(), 0.9));
        // |G(jω)| at ω = 1/τ is K/√2
        QVERIFY(near(std::abs(g(std::complex<double>(0.0, 1.0 / 0.0465))), 0.9 / std::sqrt(2.0), 1e-12));
        const auto integrator = TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::monomial(1));
        QVERIFY(std::isinf(integrator.dcGain()));
    }

    void parallelAndPositiveFeedback()
    {
        const auto one = TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::fromDescending({1.0, 1.0}));
        const auto two = TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::fromDescending({1.0, 2.0}));
        // 1/(s+1) + 1/(s+2) = (2s + 3)/(s² + 3s + 2)
        const auto sum = one + two;
        QCOMPARE(sum.numerator().descending(), (std::vector<double>{2.0, 3.0}));
        QCOMPARE(sum.denominator().descending(), (std::vector<double>{1.0, 3.0, 2.0}));
        // positive feedback of 1/(s+2) with unity: 1/(s + 1)
        const auto pos = two.feedback(TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::constant(1.0)), +1);
        QCOMPARE(pos.denominator().descending(), (std::vector<double>{1.0, 1.0}));
    }

    void polesAndZeros()
    {
        const auto g = TransferFunction::continuous(Polynomial::fromDescending({1.0, 52.5}),
                                                    Polynomial::fromDescending({1.0, 3.0, 2.0}));
        const auto p = g.poles();
        QVERIFY(std::abs(p[0] - std::complex<double>(-2.0)) < 1e-12);
        QVERIFY(std::abs(p[1] - std::complex<double>(-1.0)) < 1e-12);
        QVERIFY(std::abs(g.zeros()[0] - std::complex<double>(-52.5)) < 1e-12);
    }

    void domainsDoNotMix()
    {
        const auto s = TransferFunction::firstOrderLag(1.0, 1.0);
        const auto z = TransferFunction::discrete(Polynomial::constant(1.0), Polynomial::fromDescending({1.0, -0.5}), 0.01);
        const auto z2 = TransferFunction::discrete(Polynomial::constant(1.0), Polynomial::fromDescending({1.0, -0.5}), 0.02);
        QVERIFY_EXCEPTION_THROWN(s * z, std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(z * z2, std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(TransferFunction::continuous(Polynomial::constant(1.0), Polynomial()),
                                 std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(TransferFunction::discrete(Polynomial::constant(1.0), Polynomial::constant(1.0), 0.0),
                                 std::invalid_argument);
        QVERIFY(near(z.dcGain(), 2.0)); // 1/(1 − 0.5)
    }

    void incrementalPdIsDiscretePi()
    {
        // thesis eq. 3.45: C(z) = (z(Ts Kp + Kd) − Kd) / (Ts (z − 1))
        const double ts = 0.002, kp = 0.21, kd = 0.004;
        const auto c = GainParametrizedController::incrementalPd(ts).transferFunction(kp, kd);
        for (const std::complex<double> z : {std::complex<double>(0.3, 0.4), std::complex<double>(-2.0, 1.0)}) {
            const std::complex<double> expected = (z * (ts * kp + kd) - kd) / (ts * (z - 1.0));
            QVERIFY(std::abs(c(z) - expected) < 1e-12 * std::abs(expected));
        }
    }
};

QTEST_APPLESS_MAIN(TestTransferFunction)
#include "tst_transferfunction.moc"
