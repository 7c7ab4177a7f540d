// ToleranceInterval against published values: the normal quantile and the χ²
// quantile from standard tables, and the two-sided normal tolerance factor
// k2 from the exact tables (NIST/SEMATECH e-Handbook §7.2.6.3; Howe's
// approximation is within 1 % there for n ≥ 10).
#include "vision/ToleranceInterval.h"

#include <QtTest>

#include <cmath>

using ssl::vision::ToleranceInterval;

class TstToleranceInterval : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void normalQuantileMatchesTables()
    {
        QVERIFY(std::abs(ToleranceInterval::normalQuantile(0.5)) < 1e-12);
        QVERIFY(std::abs(ToleranceInterval::normalQuantile(0.975) - 1.959964) < 1e-5);
        QVERIFY(std::abs(ToleranceInterval::normalQuantile(0.995) - 2.575829) < 1e-5);
        QVERIFY(std::abs(ToleranceInterval::normalQuantile(0.05) + 1.644854) < 1e-5);
        QVERIFY(std::abs(ToleranceInterval::normalQuantile(1e-4) + 3.719016) < 1e-5); // the tail branch
        QVERIFY(std::isinf(ToleranceInterval::normalQuantile(0.0)) && std::isinf(ToleranceInterval::normalQuantile(1.0)));
    }
    void chiSquareQuantileWithinOnePercent()
    {
        struct Row { double p; int dof; double value; };
        const Row rows[] = {{0.05, 9, 3.325}, {0.05, 29, 17.708}, {0.95, 10, 18.307}, {0.05, 11, 4.575}};
        for (const Row &r : rows) {
            const double v = ToleranceInterval::chiSquareQuantile(r.p, r.dof);
            QVERIFY2(std::abs(v / r.value - 1.0) < 0.01, qPrintable(QStringLiteral("%1 %2: %3").arg(r.p).arg(r.dof).arg(v)));
        }
    }
    void factorMatchesExactTables()
    {
        // Two-sided k2, 95 % confidence.
        struct Row { int n; double coverage; double k; };
        const Row rows[] = {{10, 0.90, 2.839}, {10, 0.95, 3.379}, {10, 0.99, 4.433},
                            {20, 0.90, 2.310}, {20, 0.95, 2.752}, {20, 0.99, 3.615}};
        for (const Row &r : rows) {
            const double k = ToleranceInterval::factor(r.n, r.coverage, 0.95);
            QVERIFY2(std::abs(k / r.k - 1.0) < 0.01, qPrintable(QStringLiteral("n %1 p %2: %3").arg(r.n).arg(r.coverage).arg(k)));
        }
    }
    void fewerSamplesWiderIntervalLimitIsTheQuantile()
    {
        double last = ToleranceInterval::factor(2, 0.99, 0.95);
        for (int n = 3; n <= 1000; ++n) {
            const double k = ToleranceInterval::factor(n, 0.99, 0.95);
            QVERIFY(k < last);
            last = k;
        }
        // Many samples: the population's own 99 % interval, ± 2.576 σ.
        QVERIFY(std::abs(ToleranceInterval::factor(1000000, 0.99, 0.95) - 2.5758) < 0.01);
        QVERIFY(std::isinf(ToleranceInterval::factor(1, 0.99, 0.95)));
    }
};

QTEST_APPLESS_MAIN(TstToleranceInterval)
#include "tst_toleranceinterval.moc"
