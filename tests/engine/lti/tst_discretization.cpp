#include "lti/Discretization.h"
#include "lti/StepResponse.h"

#include <QtTest>

#include <cmath>

using namespace ssl::lti;
using C = std::complex<double>;

namespace {
// Points off the poles where G(z) is compared with a closed form.
const C kProbe[] = {C(0.3, 0.2), C(-0.7, 0.5), C(1.5, -0.4), C(0.0, 1.0)};

TransferFunction secondOrder(double k, double p1, double p2)
{
    return TransferFunction::continuous(Polynomial::constant(k), Polynomial::fromDescending({1.0, p1 + p2, p1 * p2}));
}
} // namespace

class TestDiscretization : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void firstOrderMatchesTextbook()
    {
        const double k = 0.9, tau = 0.0465, ts = 0.002;
        const auto gz = zohDiscretize(TransferFunction::firstOrderLag(k, tau), ts);
        const double p = std::exp(-ts / tau);
        QCOMPARE(gz.denominator().degree(), 1);
        QCOMPARE(gz.numerator().degree(), 0);
        for (const C z : kProbe) {
            const C expected = k * (1.0 - p) / (z - p);
            QVERIFY2(std::abs(gz(z) - expected) < 1e-12, qPrintable(QString::number(std::abs(gz(z) - expected))));
        }
        QCOMPARE(gz.sampleTime(), ts);
    }

    void secondOrderByPartialFractions()
    {
        // thesis eqs. 3.33–3.35 done without dropping terms: G(s)/s = A/s + B/(s+p1) + C/(s+p2),
        // G(z) = A + B (z−1)/(z−e1) + C (z−1)/(z−e2).
        const double k = 80.0 * 967.741935, p1 = 4000.0, p2 = 1.0 / 0.0465, ts = 0.002;
        const double A = k / (p1 * p2), B = k / (p1 * (p1 - p2)), Cc = k / (p2 * (p2 - p1));
        const double e1 = std::exp(-p1 * ts), e2 = std::exp(-p2 * ts);
        const auto gz = zohDiscretize(secondOrder(k, p1, p2), ts);
        QCOMPARE(gz.denominator().degree(), 2);
        QCOMPARE(gz.numerator().degree(), 1); // strictly proper: one sample of delay from the hold
        for (const C z : kProbe) {
            const C expected = A + B * (z - 1.0) / (z - e1) + Cc * (z - 1.0) / (z - e2);
            QVERIFY2(std::abs(gz(z) - expected) < 1e-9 * std::abs(expected),
                     qPrintable(QString("%1 vs %2").arg(std::abs(gz(z))).arg(std::abs(expected))));
        }
        QVERIFY(std::abs(gz.dcGain() - k / (p1 * p2)) < 1e-9);
    }

    void integerDelayIsPowerOfZ()
    {
        const double ts = 0.002;
        const auto g = TransferFunction::firstOrderLag(0.9, 0.0465);
        const auto plain = zohDiscretize(g, ts);
        const auto delayed = zohDiscretize(g, ts, 3 * ts);
        for (const C z : kProbe)
            QVERIFY(std::abs(delayed(z) - plain(z) / (z * z * z)) < 1e-12);
    }

    void fractionalDelayIsModifiedZTransform()
    {
        // G(z) = K[(1 − e^{−a m T}) z + (e^{−a m T} − e^{−a T})] / (z (z − e^{−a T})), m = 1 − θ/T.
        const double k = 0.9, a = 1.0 / 0.0465, ts = 0.002;
        for (double theta : {0.0005, 0.0013, 0.0025, 0.025}) {
            const double whole = std::floor(theta / ts);
            const double frac = theta - whole * ts;
            const double m = 1.0 - frac / ts;
            const auto gz = zohDiscretize(TransferFunction::firstOrderLag(k, 1.0 / a), ts, theta);
            for (const C z : kProbe) {
                C expected = k * ((1.0 - std::exp(-a * m * ts)) * z + (std::exp(-a * m * ts) - std::exp(-a * ts))) /
                             (z * (z - std::exp(-a * ts)));
                expected /= std::pow(z, whole);
                QVERIFY2(std::abs(gz(z) - expected) < 1e-9 * std::abs(expected),
                         qPrintable(QString("theta %1").arg(theta)));
            }
        }
    }

    void continuousStepIsExact()
    {
        // y = K (1 − e^{−(t−θ)/τ}) after the delay θ.
        const double k = 0.9, tau = 0.0465, theta = 0.025, u = 600.0;
        const auto r = stepResponse(TransferFunction::firstOrderLag(k, tau), u, 0.3, 1e-4, theta);
        QCOMPARE(r.size(), size_t(3001));
        for (size_t i = 0; i < r.size(); i += 37) {
            const double t = r.t[i];
            const double expected = t <= theta ? 0.0 : k * u * (1.0 - std::exp(-(t - theta) / tau));
            QVERIFY2(std::abs(r.value[i] - expected) < 1e-9 * k * u, qPrintable(QString("t=%1").arg(t)));
        }
    }

    void discreteStepFollowsDifferenceEquation()
    {
        // y[k+1] = p y[k] + b u  for G(z) = b/(z − p)
        const double b = 0.036, p = 0.96;
        const auto g = TransferFunction::discrete(Polynomial::constant(b), Polynomial::fromDescending({1.0, -p}), 0.002);
        const auto r = stepResponse(g, 1.0, 0.1);
        double y = 0.0;
        for (size_t k = 0; k < r.size(); ++k) {
            QVERIFY(std::abs(r.value[k] - y) < 1e-12);
            QVERIFY(std::abs(r.t[k] - 0.002 * double(k)) < 1e-15);
            y = p * y + b;
        }
    }

    void stateSpaceRoundTrip()
    {
        const auto g = TransferFunction::continuous(Polynomial::fromDescending({2.0, 3.0, 1.0}),
                                                    Polynomial::fromDescending({1.0, 6.0, 11.0, 6.0}));
        const auto back = StateSpace::fromTransferFunction(g).toTransferFunction();
        for (const C s : kProbe)
            QVERIFY(std::abs(back(s) - g(s)) < 1e-10);
        // proper with a direct term
        const auto h = TransferFunction::continuous(Polynomial::fromDescending({2.0, 1.0}), Polynomial::fromDescending({1.0, 3.0}));
        const auto ss = StateSpace::fromTransferFunction(h);
        QCOMPARE(ss.d, 2.0);
        QVERIFY(std::abs(ss.toTransferFunction()(C(1.0, 1.0)) - h(C(1.0, 1.0))) < 1e-12);
        QVERIFY_EXCEPTION_THROWN(StateSpace::fromTransferFunction(TransferFunction::continuous(
                                     Polynomial::fromDescending({1.0, 0.0}), Polynomial::constant(1.0))),
                                 std::invalid_argument);
    }
};

QTEST_APPLESS_MAIN(TestDiscretization)
#include "tst_discretization.moc"
