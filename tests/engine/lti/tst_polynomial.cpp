#include "lti/Polynomial.h"

#include <QtTest>

#include <cmath>

using ssl::lti::Polynomial;
using C = std::complex<double>;

class TestPolynomial : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void constructionAndDegree()
    {
        QCOMPARE(Polynomial().degree(), -1);
        QVERIFY(Polynomial({0.0, 0.0}).isZero()); // leading zeros are dropped
        const Polynomial p = Polynomial::fromDescending({2.0, -3.0, 1.0}); // 2x² − 3x + 1
        QCOMPARE(p.degree(), 2);
        QCOMPARE(p.coefficient(0), 1.0);
        QCOMPARE(p.coefficient(2), 2.0);
        QCOMPARE(p.coefficient(7), 0.0);
        QCOMPARE(p.descending(), (std::vector<double>{2.0, -3.0, 1.0}));
    }

    void arithmetic()
    {
        const Polynomial a = Polynomial::fromDescending({1.0, 2.0});  // x + 2
        const Polynomial b = Polynomial::fromDescending({1.0, -3.0}); // x − 3
        QCOMPARE((a * b).descending(), (std::vector<double>{1.0, -1.0, -6.0}));
        QCOMPARE((a + b).descending(), (std::vector<double>{2.0, -1.0}));
        QCOMPARE((a - a).degree(), -1);
        QCOMPARE((a * 3.0).descending(), (std::vector<double>{3.0, 6.0}));
        QCOMPARE(Polynomial::fromDescending({1.0, 0.0, 0.0, 5.0}).derivative().descending(),
                 (std::vector<double>{3.0, 0.0, 0.0}));
    }

    void evaluation()
    {
        const Polynomial p = Polynomial::fromDescending({1.0, 0.0, 4.0}); // x² + 4
        QCOMPARE(p(3.0), 13.0);
        const C v = p(C(0.0, 2.0)); // (2i)² + 4 = 0
        QVERIFY(std::abs(v) < 1e-15);
    }

    void rootsRealAndComplex()
    {
        // (x − 1)(x − 2)(x + 3) = x³ − 7x + 6
        auto r = Polynomial::fromDescending({1.0, 0.0, -7.0, 6.0}).roots();
        QCOMPARE(r.size(), size_t(3));
        QVERIFY(std::abs(r[0] - C(-3.0)) < 1e-12);
        QVERIFY(std::abs(r[1] - C(1.0)) < 1e-12);
        QVERIFY(std::abs(r[2] - C(2.0)) < 1e-12);
        // x² + 2x + 5 = (x + 1)² + 4 → −1 ± 2i
        r = Polynomial::fromDescending({1.0, 2.0, 5.0}).roots();
        QVERIFY(std::abs(r[0] - C(-1.0, -2.0)) < 1e-12);
        QVERIFY(std::abs(r[1] - C(-1.0, 2.0)) < 1e-12);
        // Roots at zero are exact: x²(x − 4)
        r = Polynomial::fromDescending({1.0, -4.0, 0.0, 0.0}).roots();
        QCOMPARE(r.size(), size_t(3));
        QCOMPARE(r[0], C(0.0));
        QCOMPARE(r[1], C(0.0));
        QVERIFY(std::abs(r[2] - C(4.0)) < 1e-12);
        QVERIFY(Polynomial::constant(3.0).roots().empty());
    }

    void fromRootsRoundTrip()
    {
        const Polynomial p = Polynomial::fromRoots({C(-1.0, 2.0), C(-1.0, -2.0), C(0.5)}, 2.0);
        // 2 (x² + 2x + 5)(x − 0.5) = 2x³ + 3x² + 8x − 5
        const auto d = p.descending();
        QCOMPARE(d.size(), size_t(4));
        QVERIFY(std::abs(d[0] - 2.0) < 1e-12);
        QVERIFY(std::abs(d[1] - 3.0) < 1e-12);
        QVERIFY(std::abs(d[2] - 8.0) < 1e-12);
        QVERIFY(std::abs(d[3] + 5.0) < 1e-12);
    }

    void trimmedAndMonic()
    {
        const Polynomial p({1.0, 2.0, 1e-20});
        QCOMPARE(p.trimmed(1e-12).degree(), 1);
        QCOMPARE(Polynomial::fromDescending({4.0, 2.0}).monic().descending(), (std::vector<double>{1.0, 0.5}));
    }
};

QTEST_APPLESS_MAIN(TestPolynomial)
#include "tst_polynomial.moc"
