// SenderClock against streams whose truth is built here: our clock t, the
// sender's clock t + O (+ drift), a one-way delay of a fixed floor plus
// exponential jitter. Expected values follow from that construction: the
// offset is O minus the delay floor (which the estimator counts as zero), the
// drift is the one put in, a converted stamp lands within the jitter of its
// true arrival, and jumps are counted only when the sender's clock moved.
#include "core/SenderClock.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl;

namespace {

constexpr double kRate_hz = 60.0;
constexpr double kFloor_s = 0.002;       // one-way delay floor
constexpr double kMeanJitter_s = 0.001;  // exponential jitter above it
constexpr double kSinceStart_s = -1.77e9; // grSim: the sender is ~56 years behind Unix time

struct Stream
{
    double offset_s = 0.0;  // sender − ours at t = 0
    double drift_ppm = 0.0; // sender runs this much faster
    std::mt19937 rng{7};
    std::exponential_distribution<double> jitter{1.0 / kMeanJitter_s};

    double senderAt(double ours_s) const { return ours_s + offset_s + drift_ppm * 1e-6 * ours_s; }
    double delay() { return kFloor_s + jitter(rng); }
};

} // namespace

class TestSenderClock : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void constantOffset_data()
    {
        QTest::addColumn<double>("offset");
        QTest::newRow("synchronised") << 0.0;
        QTest::newRow("grSim since start") << kSinceStart_s;
        QTest::newRow("3.5 s ahead") << 3.5;
        QTest::newRow("2 h behind") << -7200.0;
    }
    void constantOffset()
    {
        QFETCH(double, offset);
        Stream s;
        s.offset_s = offset;
        SenderClock clock;
        const double t0 = 1000.0;
        double worstLate = 0.0, worstEarly = 0.0;
        for (int k = 0; k < 900; ++k) { // 15 s
            const double sent = t0 + k / kRate_hz;
            const double received = sent + s.delay();
            const auto r = clock.observe(s.senderAt(sent), received);
            QVERIFY(r == (k == 0 ? SenderClock::Sample::Locked : SenderClock::Sample::Used));
            if (k >= 120) { // after one window: the floor is found
                // The sent stamp in our clock is its true time plus the floor.
                const double local = clock.lastToLocal(s.senderAt(sent));
                worstLate = std::max(worstLate, local - (sent + kFloor_s));
                worstEarly = std::max(worstEarly, (sent + kFloor_s) - local);
                QVERIFY(local <= received + 1e-6); // never after it arrived
            }
        }
        // Within a fraction of the mean jitter of the true floor: the
        // window's minimum of 120 exponential samples is ~10 µs above it.
        QVERIFY2(worstLate < 0.3 * kMeanJitter_s, qPrintable(QString::number(worstLate)));
        QVERIFY2(worstEarly < 1e-5, qPrintable(QString::number(worstEarly)));
        const SenderClock::Status st = clock.status();
        QVERIFY(st.locked);
        QVERIFY2(std::abs(st.offset_s - (offset - kFloor_s)) < 0.3 * kMeanJitter_s, qPrintable(QString::number(st.offset_s - offset, 'g', 10)));
        // Standard deviation of an exponential is its mean.
        QVERIFY2(st.jitter_s > 0.6 * kMeanJitter_s && st.jitter_s < 1.5 * kMeanJitter_s, qPrintable(QString::number(st.jitter_s)));
        QCOMPARE(st.jumps, std::uint64_t(0));
        QCOMPARE(st.suspects, std::uint64_t(0));
        QCOMPARE(st.samples, std::uint64_t(900));
        QCOMPARE(st.absurd, std::abs(offset) > 6 * 3600.0);
        QVERIFY(std::abs(st.drift_ppm) < 20.0);
        QVERIFY(st.driftKnown); // more than 10 s of minima
    }

    void drift()
    {
        Stream s;
        s.offset_s = -12.0;
        s.drift_ppm = 200.0;
        SenderClock clock;
        double worst = 0.0;
        for (int k = 0; k < 60 * 60; ++k) { // a minute
            const double sent = 5000.0 + k / kRate_hz;
            const double received = sent + s.delay();
            clock.observe(s.senderAt(sent), received);
            if (k > 60 * 15)
                worst = std::max(worst, std::abs(clock.lastToLocal(s.senderAt(sent)) - (sent + kFloor_s)));
        }
        const SenderClock::Status st = clock.status();
        QVERIFY2(std::abs(st.drift_ppm - 200.0) < 20.0, qPrintable(QString::number(st.drift_ppm)));
        // Offset at the end: −12 s + 200 ppm × 5060 s − floor.
        const double expected = -12.0 + 200e-6 * (5000.0 + 60.0) - kFloor_s;
        QVERIFY2(std::abs(st.offset_s - expected) < 0.5e-3, qPrintable(QString::number(st.offset_s - expected)));
        QVERIFY2(worst < 0.5e-3, qPrintable(QString::number(worst)));
        QCOMPARE(st.jumps, std::uint64_t(0));
    }

    void restartRelocksWithoutLosingTime()
    {
        // grSim restarted after 5 s: its clock starts again from zero.
        SenderClock clock;
        Stream s;
        s.offset_s = -1000.0; // sender at 1000 − 1000 = 0 s at our t = 1000
        int jumpsSeen = 0, suspects = 0;
        double worst = 0.0;
        for (int k = 0; k < 600; ++k) {
            const double sent = 1000.0 + k / kRate_hz;
            if (k == 300)
                s.offset_s -= 5.0; // back to zero at our 1005
            const double received = sent + s.delay();
            const auto r = clock.observe(s.senderAt(sent), received);
            jumpsSeen += r == SenderClock::Sample::Jump;
            suspects += r == SenderClock::Sample::Suspect;
            // Every frame, suspect or not, keeps a sensible time in our clock:
            // never later than it arrived, never older than floor + jitter.
            const double local = clock.lastToLocal(s.senderAt(sent));
            QVERIFY(local <= received + 1e-6);
            if (k > 0)
                worst = std::max(worst, received - local);
        }
        QCOMPARE(jumpsSeen, 1);
        // Confirmed after 0.25 s of agreeing suspects: 15 or 16 frames at 60 Hz.
        QVERIFY2(suspects >= 14 && suspects <= 16, qPrintable(QString::number(suspects)));
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
        const auto st = clock.status();
        QCOMPARE(st.jumps, std::uint64_t(1));
        QVERIFY2(std::abs(st.offset_s - (-1005.0 - kFloor_s)) < 1e-3, qPrintable(QString::number(st.offset_s)));
    }

    void stallBurstIsNotAJump()
    {
        // The network holds 1 s of packets, then delivers them at once.
        SenderClock clock;
        Stream s;
        for (int k = 0; k < 600; ++k) {
            const double sent = 200.0 + k / kRate_hz;
            double received = sent + s.delay();
            if (k >= 240 && k < 300)
                received = 200.0 + 300 / kRate_hz + 0.001 * (k - 240) * 1e-3;
            const auto r = clock.observe(s.senderAt(sent), received);
            QVERIFY(r != SenderClock::Sample::Jump);
            QVERIFY(clock.lastToLocal(s.senderAt(sent)) <= received + 1e-6);
        }
        const auto st = clock.status();
        QCOMPARE(st.jumps, std::uint64_t(0));
        QVERIFY(st.suspects > 0); // the most delayed ones
        QVERIFY2(std::abs(st.offset_s + kFloor_s) < 0.5e-3, qPrintable(QString::number(st.offset_s)));
    }

    void oneWildStampIsIgnored()
    {
        SenderClock clock;
        Stream s;
        for (int k = 0; k < 300; ++k) {
            const double sent = 50.0 + k / kRate_hz;
            const double received = sent + s.delay();
            const double stamp = k == 200 ? s.senderAt(sent) + 1000.0 : s.senderAt(sent);
            const auto r = clock.observe(stamp, received);
            QVERIFY(r == (k == 0 ? SenderClock::Sample::Locked : k == 200 ? SenderClock::Sample::Suspect : SenderClock::Sample::Used));
            if (k == 200) // taken at its arrival
                QCOMPARE(clock.lastToLocal(stamp), received);
        }
        QCOMPARE(clock.status().jumps, std::uint64_t(0));
        QCOMPARE(clock.status().suspects, std::uint64_t(1));
        // NaN is a suspect too, never an estimate.
        QVERIFY(clock.observe(std::nan(""), 60.0) == SenderClock::Sample::Suspect);
        QVERIFY(std::isfinite(clock.status().offset_s));
    }

    void beforeTheFirstSample()
    {
        SenderClock clock;
        QVERIFY(!clock.status().locked);
        QVERIFY(!clock.status().driftKnown);
        QCOMPARE(clock.toLocal(12.5), 12.5);
    }

    void formatOffset()
    {
        QCOMPARE(SenderClock::formatOffset(0.0012), QStringLiteral("+1.2 ms"));
        QCOMPARE(SenderClock::formatOffset(-3.5), QStringLiteral("\u22123.50 s"));
        QCOMPARE(SenderClock::formatOffset(-7200.0), QStringLiteral("\u22122.0 h"));
        // 1.77e9 s / (365.25 × 86400 s) = 56.09 years.
        QCOMPARE(SenderClock::formatOffset(kSinceStart_s), QStringLiteral("\u221256.1 years"));
    }
};

QTEST_APPLESS_MAIN(TestSenderClock)
#include "tst_senderclock.moc"
