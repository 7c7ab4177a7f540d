#include "loop/LatencyStats.h"

#include <QtTest>

using namespace ssl::loop;

class TestLatencyStats : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void nearestRankPercentilesOverTheWindow()
    {
        LatencyStats s(100);
        QCOMPARE(s.percentile(50), 0.0);
        for (int i = 1; i <= 100; ++i)
            s.add(i);
        QCOMPARE(s.percentile(50), 50.0);
        QCOMPARE(s.percentile(99), 99.0);
        QCOMPARE(s.percentile(100), 100.0);
        QCOMPARE(s.max(), 100.0);
        QCOMPARE(s.mean(), 50.5);
        // The window slides: 100 more samples of 1000 push the old ones out.
        for (int i = 0; i < 100; ++i)
            s.add(1000);
        QCOMPARE(s.percentile(1), 1000.0);
        QCOMPARE(s.totalCount(), std::size_t(200));
        QCOMPARE(s.last(), 1000.0);
    }
};

QTEST_GUILESS_MAIN(TestLatencyStats)
#include "tst_latencystats.moc"
