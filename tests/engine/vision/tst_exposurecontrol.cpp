// The station's auto-exposure loop (issue 17, ExposureControl) against a
// camera model simple enough to work out by hand: the carpet reads
// 100 × light × exposure (a linear sensor), the markers' brightest channel
// 240 × cast × light × exposure clipped at 255. Every number below is derived
// in the comments from kSmoothing 0.5, kMaxStep 0.1, kDeadband 0.01,
// kPeakCeiling 250 and the limits, not read from a run.
#include "vision/ExposureControl.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

using namespace ssl::vision;

namespace {

constexpr double kCarpetAtOne = 100.0; // levels at light 1, exposure 1
constexpr double kMarkerAtOne = 240.0;

ExposureControl::Measure measure(double light, double exposure, double markerCast = 1.0)
{
    ExposureControl::Measure m;
    m.carpetY = kCarpetAtOne * light * exposure;
    m.carpetSamples = 1000;
    m.peak = std::min(255.0, kMarkerAtOne * markerCast * light * exposure);
    m.peakDots = 40;
    m.exposure = exposure;
    return m;
}

// Runs the loop against the model camera for `steps` measures; the camera
// applies a new exposure `latency` measures late (the frames say which they had).
std::vector<double> follow(ExposureControl &c, double light, int steps, int latency, double markerCast = 1.0)
{
    std::deque<double> inFlight(std::size_t(latency), c.exposure());
    double applied = c.exposure();
    std::vector<double> out;
    for (int k = 0; k < steps; ++k) {
        const double asked = c.update(measure(light, applied, markerCast));
        out.push_back(asked);
        inFlight.push_back(asked);
        applied = inFlight.front();
        inFlight.pop_front();
    }
    return out;
}

} // namespace

class TstExposureControl : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void firstMeasureIsTheReference()
    {
        ExposureControl c;
        QCOMPARE(c.exposure(), 1.0);
        QCOMPARE(c.update(measure(1.0, 1.0)), 1.0);
        QCOMPARE(c.status().referenceCarpetY, 100.0);
        // The same light again: nothing to do.
        QCOMPARE(c.update(measure(1.0, 1.0)), 1.0);
        QCOMPARE(c.status().moves, 0);
        // New thresholds (made in this light): the next measure is the reference, whatever it reads.
        c.reset();
        QCOMPARE(c.update(measure(1.4, 1.0)), 1.0);
        QCOMPARE(c.status().referenceCarpetY, 140.0);
        // Too few carpet samples (a field full of robots): no step.
        ExposureControl::Measure few = measure(2.0, 1.0);
        few.carpetSamples = ExposureControl::kMinCarpetSamples - 1;
        QCOMPARE(c.update(few), 1.0);
    }

    void aStepInLightIsFollowedWithoutOvershoot()
    {
        // Reference at light 1, then the light steps to 1.3: the target is
        // 1 / 1.3 (ln −0.26236). Step 1: half of it, −0.13118, cut to −0.1
        // (kMaxStep) → e^−0.1. Then half the rest each time: −0.08118 →
        // ln −0.18118; −0.04059 → −0.22177; −0.02030 → −0.24206; −0.01015 →
        // −0.25221; the rest 0.01015 ≥ kDeadband → −0.25729; the rest 0.00507
        // < kDeadband: it stops, 0.51 % above the target, after 6 moves.
        ExposureControl c;
        c.update(measure(1.0, 1.0));
        const std::vector<double> e = follow(c, 1.3, 12, 0);
        const double lnTarget = -std::log(1.3);
        const double expected[] = {-0.1, -0.18118, -0.22177, -0.24206, -0.25221, -0.25729};
        for (int k = 0; k < 6; ++k)
            QVERIFY2(std::abs(std::log(e[std::size_t(k)]) - expected[k]) < 2e-5,
                     qPrintable(QStringLiteral("step %1: ln %2").arg(k + 1).arg(std::log(e[std::size_t(k)]))));
        for (std::size_t k = 6; k < e.size(); ++k)
            QCOMPARE(e[k], e[5]); // inside the dead band: no more moves
        QCOMPARE(c.status().moves, 6);
        // Within 2 % of the target after 5 steps (1.02 %), monotone, never past it.
        QVERIFY(std::abs(std::log(e[4]) - lnTarget) < std::log(1.02));
        for (std::size_t k = 0; k < e.size(); ++k) {
            QVERIFY(std::log(e[k]) > lnTarget);
            if (k > 0)
                QVERIFY(e[k] <= e[k - 1]);
        }
        // The carpet ends within the dead band of its reference.
        QVERIFY(std::abs(std::log(1.3 * e.back())) < ExposureControl::kDeadband);
    }

    void lateFramesDoNotMakeItOscillate()
    {
        // The camera applies each exposure 3 measures late, and the frames say
        // which exposure they had: the target (that exposure × reference /
        // reading) is 1 / 1.3 whatever the frame, so the sequence is exactly
        // the one without latency — no overshoot, no oscillation. A darker step
        // (light 0.7, target 1 / 0.7) the same way up.
        for (const double light : {1.3, 0.7}) {
            ExposureControl now, late;
            now.update(measure(1.0, 1.0));
            late.update(measure(1.0, 1.0));
            const std::vector<double> a = follow(now, light, 20, 0), b = follow(late, light, 20, 3);
            for (std::size_t k = 0; k < a.size(); ++k)
                QVERIFY2(std::abs(a[k] - b[k]) < 1e-12, qPrintable(QStringLiteral("light %1 step %2").arg(light).arg(k)));
            int reversals = 0;
            for (std::size_t k = 2; k < b.size(); ++k)
                reversals += (b[k] - b[k - 1]) * (b[k - 1] - b[k - 2]) < 0.0;
            QCOMPARE(reversals, 0);
            QVERIFY(std::abs(std::log(light * b.back())) < ExposureControl::kDeadband);
        }
    }

    void neverBeyondItsLimits()
    {
        // Light 10: the carpet wants exposure 0.1, the limit is 0.25 (kDefaultMin).
        // ln 0.25 = −1.386: 14 steps of −0.1 reach −1.4 → cut to 0.25, counted.
        ExposureControl c;
        c.update(measure(1.0, 1.0));
        const std::vector<double> bright = follow(c, 10.0, 30, 2);
        for (double e : bright)
            QVERIFY(e >= ExposureControl::kDefaultMin && e <= 1.0);
        QCOMPARE(bright.back(), ExposureControl::kDefaultMin);
        QCOMPARE(bright[13], ExposureControl::kDefaultMin);
        QVERIFY(bright[12] > ExposureControl::kDefaultMin);
        QVERIFY(c.status().atLimit >= 1);
        // Light 0.1 the other way: up to 4 (kDefaultMax), never past it.
        ExposureControl d;
        d.update(measure(1.0, 1.0));
        for (double e : follow(d, 0.1, 30, 2))
            QVERIFY(e >= 1.0 && e <= ExposureControl::kDefaultMax);
        QCOMPARE(d.exposure(), ExposureControl::kDefaultMax);
        // Narrower limits are kept the same way.
        ExposureControl n(0.8, 1.25);
        n.update(measure(1.0, 1.0));
        follow(n, 2.0, 20, 0);
        QCOMPARE(n.exposure(), 0.8);
    }

    void markersKeepTheirHeadroom()
    {
        // The light's colour makes the markers 10 % brighter than the carpet
        // says (cast 1.1 on their dominant channel): at the carpet's exposure
        // the markers would read 240 × 1.1 = 264, clipped to 255. The peak
        // bounds the target instead: exposure × light must come to
        // 250 / 264 = 0.947 (the reading then 250, below 255), the carpet 5.3 %
        // darker than its reference. Light 1.2: the exposure settles within the
        // dead band of 0.947 / 1.2 = 0.789, the peak unclipped at ≈ 250.
        ExposureControl c;
        c.update(measure(1.0, 1.0)); // reference: carpet 100, markers 240 (under the ceiling)
        const std::vector<double> e = follow(c, 1.2, 30, 1, 1.1);
        const double settled = 250.0 / 264.0 / 1.2;
        QVERIFY2(std::abs(std::log(e.back() / settled)) < ExposureControl::kDeadband,
                 qPrintable(QStringLiteral("%1 vs %2").arg(e.back()).arg(settled)));
        const double peak = kMarkerAtOne * 1.1 * 1.2 * e.back();
        QVERIFY2(peak < 255.0 && peak > 250.0 * (1.0 - ExposureControl::kDeadband), qPrintable(QString::number(peak)));
        QVERIFY(c.status().headroomMoves > 0);
        // Without enough dots the peak is not trusted: the carpet alone decides (1 / 1.2).
        ExposureControl d;
        d.update(measure(1.0, 1.0));
        for (int k = 0; k < 30; ++k) {
            ExposureControl::Measure m = measure(1.2, d.exposure(), 1.1);
            m.peakDots = ExposureControl::kMinPeakDots - 1;
            d.update(m);
        }
        QVERIFY(std::abs(std::log(d.exposure() * 1.2)) < ExposureControl::kDeadband);
        QCOMPARE(d.status().headroomMoves, 0);
        // A camera whose markers clipped already when the thresholds were set
        // (reference peak 255, cast 1.1 from the start): the classes were made
        // on that, so the carpet alone decides — 1 / 1.2 — and the peak, 255
        // then as now, never binds (not even against going brighter: in the
        // dark, light 0.8, the exposure rises to 1 / 0.8 although every
        // reading on the way says 255).
        ExposureControl clipped;
        clipped.update(measure(1.0, 1.0, 1.1));
        QCOMPARE(clipped.status().referencePeak, 255.0);
        follow(clipped, 1.2, 30, 1, 1.1);
        QVERIFY(std::abs(std::log(clipped.exposure() * 1.2)) < ExposureControl::kDeadband);
        QCOMPARE(clipped.status().headroomMoves, 0);
        ExposureControl dark;
        dark.update(measure(1.0, 1.0, 1.1));
        follow(dark, 0.8, 30, 1, 1.1);
        QVERIFY(std::abs(std::log(dark.exposure() * 0.8)) < ExposureControl::kDeadband);
        QCOMPARE(dark.status().headroomMoves, 0);
    }

    void noiseInsideTheDeadBandMovesNothing()
    {
        // The carpet's median jitters by ±0.8 % (|ln| ≤ 0.008 < kDeadband 0.01): no move ever.
        ExposureControl c;
        c.update(measure(1.0, 1.0));
        for (int k = 0; k < 200; ++k)
            c.update(measure(1.0 + 0.008 * std::sin(0.7 * k), c.exposure()));
        QCOMPARE(c.status().moves, 0);
        QCOMPARE(c.exposure(), 1.0);
    }

    void whiteBalanceCancelsTheLightsColour()
    {
        // The carpet reads B, G, R = 80, 100, 120 × light × cast × exposure ×
        // the camera's blue and red gains. Reference without a cast; then the
        // light turns bluish-red: cast (0.9, 1, 1.1). The blue gain must come to
        // 1 / 0.9 (ln 0.10536): half the way each measure, ln 0.05268, 0.07902,
        // 0.09219, 0.09877, then the rest (0.0066) is inside the dead band.
        // The red one to 1 / 1.1 (ln −0.09531): −0.04766, −0.07148, −0.08339,
        // −0.08935, rest 0.006. The exposure stays (the carpet's luma the
        // camera's balance restores is the reference's within 1 %).
        auto carpet = [](double e, const std::array<double, 2> &wb, double castB, double castR) {
            ExposureControl::Measure m;
            m.carpetBgr = {{80.0 * castB * e * wb[0], 100.0 * e, 120.0 * castR * e * wb[1]}};
            m.carpetY = 0.114 * m.carpetBgr[0] + 0.587 * m.carpetBgr[1] + 0.299 * m.carpetBgr[2];
            m.carpetSamples = 1000;
            m.exposure = e;
            m.balance = wb;
            return m;
        };
        ExposureControl c;
        c.update(carpet(1.0, {{1.0, 1.0}}, 1.0, 1.0));
        QCOMPARE(c.status().referenceBgr[2], 120.0);
        std::vector<std::array<double, 2>> seen;
        for (int k = 0; k < 8; ++k) {
            c.update(carpet(c.exposure(), c.balance(), 0.9, 1.1));
            seen.push_back(c.balance());
        }
        const double blue[] = {0.05268, 0.07902, 0.09219, 0.09877}, red[] = {-0.04766, -0.07148, -0.08339, -0.08935};
        for (std::size_t k = 0; k < 4; ++k) {
            QVERIFY2(std::abs(std::log(seen[k][0]) - blue[k]) < 2e-5, qPrintable(QString::number(std::log(seen[k][0]))));
            QVERIFY2(std::abs(std::log(seen[k][1]) - red[k]) < 2e-5, qPrintable(QString::number(std::log(seen[k][1]))));
        }
        QCOMPARE(seen.back(), seen[3]);
        QCOMPARE(c.status().balanceMoves, 4);
        QVERIFY(std::abs(std::log(c.exposure())) < 0.02);
        // A cast beyond the camera's range: the gains stop at kMaxBalance.
        ExposureControl strong;
        strong.update(carpet(1.0, {{1.0, 1.0}}, 1.0, 1.0));
        for (int k = 0; k < 20; ++k)
            strong.update(carpet(strong.exposure(), strong.balance(), 0.6, 1.6));
        QCOMPARE(strong.balance()[0], ExposureControl::kMaxBalance);
        QCOMPARE(strong.balance()[1], 1.0 / ExposureControl::kMaxBalance);
        // A camera without white balance: the gains stay 1.
        ExposureControl none;
        none.update(carpet(1.0, {{1.0, 1.0}}, 1.0, 1.0));
        none.setBalanceUnsupported(QStringLiteral("no white balance"));
        for (int k = 0; k < 5; ++k)
            none.update(carpet(none.exposure(), none.balance(), 0.9, 1.1));
        QCOMPARE(none.balance(), (std::array<double, 2>{{1.0, 1.0}}));
    }

    void aCameraThatCannotSetItStaysPut()
    {
        ExposureControl c;
        c.update(measure(1.0, 1.0));
        c.setUnsupported(QStringLiteral("camera 0: no exposure control"));
        for (int k = 0; k < 10; ++k)
            QCOMPARE(c.update(measure(1.5, 1.0)), 1.0);
        QVERIFY(!c.status().supported);
        QCOMPARE(c.status().carpetY, 150.0); // still measured, for the status line
    }
};

QTEST_APPLESS_MAIN(TstExposureControl)
#include "tst_exposurecontrol.moc"
