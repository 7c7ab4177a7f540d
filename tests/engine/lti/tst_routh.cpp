#include "lti/Routh.h"

#include <QtTest>

#include <random>

using namespace ssl::lti;

namespace {
int rightHalfPlaneRoots(const Polynomial &p)
{
    int n = 0;
    for (const auto &r : p.roots())
        n += r.real() > 0.0 ? 1 : 0;
    return n;
}
} // namespace

class TestRouth : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void thirdOrderTextbook()
    {
        // s³ + a2 s² + a1 s + a0 is stable iff all positive and a2 a1 > a0.
        QVERIFY(routh(Polynomial::fromDescending({1.0, 2.0, 3.0, 1.0})).stable);   // 6 > 1
        const RouthResult r = routh(Polynomial::fromDescending({1.0, 1.0, 1.0, 2.0})); // 1 < 2
        QVERIFY(!r.stable);
        QCOMPARE(r.signChanges, 2);
        // The array itself: row s¹ = (a2 a1 − a0)/a2 = (1 − 2)/1
        QCOMPARE(r.rows.size(), size_t(4));
        QCOMPARE(r.rows[2][0], -1.0);
        QCOMPARE(r.rows[3][0], 2.0);
    }

    void thesisTable34()
    {
        // Thesis Table 3.4 with its own numbers, Kp = 2, Ki = 105:
        // s¹ row = 85400 + 76800 Kp − (76800/4021.35) Ki
        const double kp = 2.0, ki = 105.0;
        const RouthResult r = routh(Polynomial::fromDescending({1.0, 4021.35, 85400.0 + 76800.0 * kp, 76800.0 * ki}));
        QVERIFY(r.stable);
        QVERIFY(std::abs(r.rows[2][0] - (85400.0 + 76800.0 * kp - 76800.0 / 4021.35 * ki)) < 1e-6);
        QCOMPARE(r.rows[3][0], 76800.0 * ki);
    }

    void zeroPivotUsesEpsilon()
    {
        // s⁴ + s³ + 2s² + 2s + 3: the s² row starts with 0; two right-half-plane roots.
        const Polynomial p = Polynomial::fromDescending({1.0, 1.0, 2.0, 2.0, 3.0});
        const RouthResult r = routh(p);
        QVERIFY(r.epsilonUsed);
        QCOMPARE(r.signChanges, 2);
        QCOMPARE(rightHalfPlaneRoots(p), 2);
        QVERIFY(!r.stable);
    }

    void zeroRowUsesAuxiliaryPolynomial()
    {
        // s⁵ + 2s⁴ + 24s³ + 48s² − 25s − 50 = (s + 2)(s² − 1)(s² + 25): the s³ row vanishes,
        // the auxiliary polynomial 2s⁴ + 48s² − 50 gives the ±1, ±5j roots; one RHP root.
        const Polynomial p = Polynomial::fromDescending({1.0, 2.0, 24.0, 48.0, -25.0, -50.0});
        const RouthResult r = routh(p);
        QVERIFY(r.zeroRow);
        QCOMPARE(r.signChanges, 1);
        QVERIFY(!r.stable);
        // s⁴ + 5s² + 4 = (s² + 1)(s² + 4): roots on the axis, no sign change, still not stable.
        const RouthResult axis = routh(Polynomial::fromDescending({1.0, 0.0, 5.0, 0.0, 4.0}));
        QVERIFY(axis.zeroRow || axis.epsilonUsed);
        QVERIFY(!axis.stable);
    }

    void fastPathAgreesWithRoots()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coefficient(-1.0, 3.0);
        int stableCount = 0;
        for (int trial = 0; trial < 3000; ++trial) {
            const int n = 1 + trial % 7;
            std::vector<double> c(static_cast<size_t>(n) + 1);
            for (double &v : c)
                v = coefficient(rng);
            c.back() = 1.0;
            const Polynomial p(c);
            const bool byRoots = rightHalfPlaneRoots(p) == 0 && [&] {
                for (const auto &r : p.roots())
                    if (std::abs(r.real()) < 1e-9)
                        return false;
                return true;
            }();
            QCOMPARE(isHurwitzStable(p.ascending().data(), n), byRoots);
            QCOMPARE(routh(p).stable, byRoots);
            if (!routh(p).epsilonUsed && !routh(p).zeroRow)
                QCOMPARE(routh(p).signChanges, rightHalfPlaneRoots(p));
            stableCount += byRoots ? 1 : 0;
        }
        QVERIFY(stableCount > 100); // the sample exercises both verdicts
    }
};

QTEST_APPLESS_MAIN(TestRouth)
#include "tst_routh.moc"
