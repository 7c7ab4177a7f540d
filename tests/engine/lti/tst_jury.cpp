#include "lti/Jury.h"

#include <QtTest>

#include <random>

using namespace ssl::lti;

namespace {
bool insideUnitCircle(const Polynomial &p)
{
    for (const auto &r : p.roots())
        if (!(std::abs(r) < 1.0))
            return false;
    return true;
}
} // namespace

class TestJury : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void secondOrderByHand()
    {
        // (z − 0.2)(z − 0.3) = z² − 0.5 z + 0.06: P(1) = 0.56, P(−1) = 1.56, |0.06| < 1
        JuryResult r = jury(Polynomial::fromDescending({1.0, -0.5, 0.06}));
        QVERIFY(r.stable);
        QVERIFY(std::abs(r.conditions[0].lhs - 0.56) < 1e-12);
        QVERIFY(std::abs(r.conditions[1].lhs - 1.56) < 1e-12);
        // (z − 2)(z − 0.5) = z² − 2.5 z + 1: P(1) = −0.5 fails
        r = jury(Polynomial::fromDescending({1.0, -2.5, 1.0}));
        QVERIFY(!r.stable);
        QVERIFY(!r.conditions[0].satisfied);
    }

    void thesisLoop()
    {
        // Closed loop of eq. 3.46: z² + (−1.96 + 18(Ts Kp + Kd)) z + 0.96 − 18 Kd, Ts = 2 ms.
        const auto characteristic = [](double kp, double kd) {
            return Polynomial::fromDescending({1.0, -1.96 + 18.0 * (0.002 * kp + kd), 0.96 - 18.0 * kd});
        };
        QVERIFY(jury(characteristic(0.21, 0.004)).stable);
        QVERIFY(!jury(characteristic(0.21, -0.01)).stable); // below the true Kd_min = −0.04/18
        QVERIFY(jury(characteristic(0.21, -0.002)).stable); // inside; the thesis's "−0.04" bound would allow −0.03…
        QVERIFY(!jury(characteristic(0.21, -0.03)).stable); // …which is unstable
        QVERIFY(!jury(characteristic(50.0, 0.08)).stable);  // above 0.1089 − 0.001·50
        QVERIFY(jury(characteristic(50.0, 0.05)).stable);
        QVERIFY(!jury(characteristic(-1.0, 0.01)).stable);  // Kp_dis must be > 0
    }

    void tableRowsAreSchurCohnReductions()
    {
        // For z³ + a2 z² + a1 z + a0 the second row is (a3 a_{i+1} − a0 a_{2−i}).
        const Polynomial p = Polynomial::fromDescending({1.0, -1.2, 0.5, -0.1});
        const JuryResult r = jury(p);
        QCOMPARE(r.rows.size(), size_t(3));
        const double a0 = -0.1, a1 = 0.5, a2 = -1.2, a3 = 1.0;
        QVERIFY(std::abs(r.rows[1][0] - (a3 * a1 - a0 * a2)) < 1e-12);
        QVERIFY(std::abs(r.rows[1][1] - (a3 * a2 - a0 * a1)) < 1e-12);
        QVERIFY(std::abs(r.rows[1][2] - (a3 * a3 - a0 * a0)) < 1e-12);
        QCOMPARE(r.stable, insideUnitCircle(p));
    }

    void agreesWithRootMagnitudes()
    {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> root(-1.3, 1.3);
        int stableCount = 0;
        for (int trial = 0; trial < 3000; ++trial) {
            const int n = 1 + trial % 8;
            std::vector<std::complex<double>> roots;
            while (static_cast<int>(roots.size()) < n) {
                if (n - static_cast<int>(roots.size()) >= 2 && (trial + roots.size()) % 2 == 0) {
                    const std::complex<double> c(root(rng), root(rng));
                    roots.push_back(c);
                    roots.push_back(std::conj(c));
                } else {
                    roots.emplace_back(root(rng), 0.0);
                }
            }
            const Polynomial p = Polynomial::fromRoots(roots, 1.0 + trial % 3);
            bool expected = true;
            double margin = 1.0;
            for (const auto &r : roots) {
                expected = expected && std::abs(r) < 1.0;
                margin = std::min(margin, std::abs(std::abs(r) - 1.0));
            }
            if (margin < 1e-6)
                continue; // too close to the circle for either method to be exact
            QCOMPARE(isSchurStable(p.ascending().data(), p.degree()), expected);
            QCOMPARE(jury(p).stable, expected);
            stableCount += expected ? 1 : 0;
        }
        QVERIFY(stableCount > 100);
    }
};

QTEST_APPLESS_MAIN(TestJury)
#include "tst_jury.moc"
