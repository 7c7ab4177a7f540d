// SpeedController (thesis eqs. 3.40-3.44) stepped by hand, its equivalence
// to a positional discrete PI (second method), anti wind-up at the clamp,
// and the Jury stability region checked against the roots of eq. 3.46.
#include "firmware/core/SpeedController.h"

#include <QtTest>

#include <complex>

using namespace ssl::fw;

class TestSpeedController : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void defaultsAreThesisDesign()
    {
        // Kp = 2, Ki = 105 (thesis 3.3.4) -> Kd_dis = Kp Ts = 0.004, Kp_dis = Ki Ts = 0.21
        SpeedController c;
        QCOMPARE(c.gains().kpDis, 0.21f);
        QCOMPARE(c.gains().kdDis, 0.004f);
    }

    void firstStepsByHand()
    {
        SpeedController c;
        // e(0) = 200, e(-1) = 0: CS = 0.21 x 200 + 0.004 x (200 - 0) / 0.002 = 42 + 400 = 442
        QVERIFY(qAbs(c.update(200.0f, 0.0f) - 442.0f) < 1e-3f);
        QCOMPARE(c.dutySteps(), int16_t(442));
        // e(1) = 190: CS = 0.21 x 190 + 0.004 x (190 - 200) / 0.002 = 39.9 - 20 = 19.9 -> 461.9
        QVERIFY(qAbs(c.update(200.0f, 10.0f) - 461.9f) < 1e-3f);
        QCOMPARE(c.dutySteps(), int16_t(462));
        QVERIFY(!c.saturated());
        // e(2) = 0: CS = 0 + 0.004 x (0 - 190) / 0.002 = -380 -> 81.9
        QVERIFY(qAbs(c.update(200.0f, 200.0f) - 81.9f) < 1e-3f);
    }

    void reverseDirection()
    {
        SpeedController c;
        QVERIFY(qAbs(c.update(-200.0f, 0.0f) + 442.0f) < 1e-3f);
        QCOMPARE(c.dutySteps(), int16_t(-442));
    }

    void equalsPositionalPi()
    {
        // C(z) = Kd/Ts + Kp z/(z-1): u(k) = (Kd/Ts) e(k) + Kp sum_{i<=k} e(i)
        SpeedController c;
        const float kpC = 0.004f / 0.002f; // 2
        const float kiTs = 0.21f;          // Ki Ts = 105 x 0.002
        double sum = 0.0;
        for (int k = 0; k < 200; ++k) {
            const float e = 30.0f * std::sin(0.07f * float(k)) + 5.0f * std::cos(0.31f * float(k));
            sum += e;
            const double positional = kpC * e + kiTs * sum;
            const float incremental = c.update(e, 0.0f);
            QVERIFY2(qAbs(incremental - positional) < 1e-2, qPrintable(QString::number(k)));
        }
    }

    void antiWindupHoldsAtClamp()
    {
        SpeedController c;
        // 300 Hz error: 0.21 x 300 + 2 x 300 = 663 -> clamped to 600
        QCOMPARE(c.update(300.0f, 0.0f), 600.0f);
        QVERIFY(c.saturated());
        // the error stays: CS = 63 per period, gamma held at 600. Without
        // the clamp on gamma it would reach 663 + 100 x 63 = 6963.
        for (int k = 0; k < 100; ++k) {
            QCOMPARE(c.update(300.0f, 0.0f), 600.0f);
        }
        // error turns to -1 Hz: CS = 0.21 x (-1) + 2 x (-1 - 300) = -602.21
        // -> gamma = 600 - 602.21 = -2.21 at once (wound up: still 6361)
        QVERIFY(qAbs(c.update(300.0f, 301.0f) + 2.21f) < 1e-3f);
        QVERIFY(!c.saturated());
    }

    void negativeClamp()
    {
        SpeedController c;
        QCOMPARE(c.update(-1000.0f, 0.0f), -600.0f);
        QCOMPARE(c.dutySteps(), int16_t(-600));
    }

    void resetAndBumplessGainChange()
    {
        SpeedController c;
        c.update(200.0f, 0.0f);
        c.setGains({0.1f, 0.002f});
        // gamma kept (442); e(k-1) = 200, e = 200: CS = 0.1 x 200 = 20 -> 462
        QVERIFY(qAbs(c.update(200.0f, 0.0f) - 462.0f) < 1e-3f);
        c.reset();
        QCOMPARE(c.output(), 0.0f);
        // after reset e(k-1) = 0 again: CS = 0.1 x 100 + 0.002 x 100 / 0.002 = 110
        QVERIFY(qAbs(c.update(100.0f, 0.0f) - 110.0f) < 1e-3f);
    }

    void juryRegion_data()
    {
        QTest::addColumn<float>("kp");
        QTest::addColumn<float>("kd");
        QTest::addColumn<bool>("stable");
        QTest::newRow("thesis design") << 0.21f << 0.004f << true;
        QTest::newRow("kp = 0") << 0.0f << 0.004f << false;
        QTest::newRow("kp < 0") << -0.1f << 0.004f << false;
        QTest::newRow("kd just above -0.00222") << 0.21f << -0.0022f << true;
        QTest::newRow("kd just below -0.00222") << 0.21f << -0.0023f << false;
        // the thesis's printed bound (-0.04) would call this stable; it is not
        QTest::newRow("thesis lower bound wrong") << 0.21f << -0.03f << false;
        // upper bound 0.10889 - 0.001 x 0.21 = 0.10868
        QTest::newRow("kd below upper") << 0.21f << 0.1085f << true;
        QTest::newRow("kd above upper") << 0.21f << 0.1090f << false;
        QTest::newRow("large kp") << 50.0f << 0.05f << true;
        QTest::newRow("large kp, kd over") << 50.0f << 0.06f << false; // 0.10889 - 0.05 = 0.05889
    }
    void juryRegion()
    {
        QFETCH(float, kp);
        QFETCH(float, kd);
        QFETCH(bool, stable);
        QCOMPARE(SpeedController::gainsStable({kp, kd}), stable);
    }

    void juryAgreesWithRoots()
    {
        // Second method: roots of z^2 + a1 z + a0 (eq. 3.46) inside the unit circle.
        for (double kp = -0.2; kp <= 3.0; kp += 0.13) {
            for (double kd = -0.01; kd <= 0.12; kd += 0.0017) {
                const double a1 = -1.96 + 18.0 * (0.002 * kp + kd);
                const double a0 = 0.96 - 18.0 * kd;
                const std::complex<double> disc = std::sqrt(std::complex<double>(a1 * a1 - 4.0 * a0));
                const double r1 = std::abs((-a1 + disc) / 2.0);
                const double r2 = std::abs((-a1 - disc) / 2.0);
                const double margin = std::max(r1, r2) - 1.0;
                if (std::abs(margin) < 1e-4) {
                    continue; // on the boundary: float vs double rounding decides
                }
                const bool rootsStable = margin < 0.0;
                QVERIFY2(SpeedController::gainsStable({float(kp), float(kd)}) == rootsStable,
                         qPrintable(QString("kp %1 kd %2").arg(kp).arg(kd)));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestSpeedController)
#include "tst_speed_controller.moc"
