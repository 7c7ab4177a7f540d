// WheelMixer against kappa computed here from thesis Table 5.1 (double
// precision), the thesis identities 5.20-5.25, and hand conversions.
#include "firmware/core/MotorUnits.h"
#include "firmware/core/WheelMixer.h"

#include <QtTest>

#include <cmath>

using namespace ssl::fw;

namespace {
const double kPsiDeg[4] = {157.0, 225.0, 315.0, 23.0}; // thesis Table 5.1
double rad(double deg) { return deg * M_PI / 180.0; }
// Hall Hz per m/s of rim speed: gear 3 x 8 pole pairs / (2 pi x 0.025 m)
const double kHzPerMps = 3.0 * 8.0 / (2.0 * M_PI * 0.025); // 152.789
} // namespace

class TestWheelMixer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void kappaMatchesTable()
    {
        WheelMixer m;
        for (int n = 0; n < 4; ++n) {
            QVERIFY(std::abs(m.kappa(n, 0) - std::cos(rad(kPsiDeg[n]))) < 1e-6);
            QVERIFY(std::abs(m.kappa(n, 1) - std::sin(rad(kPsiDeg[n]))) < 1e-6);
            QCOMPARE(m.kappa(n, 2), 1.0f);
        }
    }

    void thesisIdentities()
    {
        // eqs. 5.20-5.25 (and so the simplified kappa of 5.30)
        WheelMixer m;
        const float eps = 1e-6f;
        QVERIFY(qAbs(m.kappa(1, 1) - m.kappa(1, 0)) < eps);  // sin P2 = cos P2
        QVERIFY(qAbs(m.kappa(2, 1) + m.kappa(2, 0)) < eps);  // sin P3 = -cos P3
        QVERIFY(qAbs(m.kappa(1, 0) - m.kappa(2, 1)) < eps);  // cos P2 = sin P3
        QVERIFY(qAbs(m.kappa(1, 1) + m.kappa(2, 0)) < eps);  // sin P2 = -cos P3
        QVERIFY(qAbs(m.kappa(0, 1) - m.kappa(3, 1)) < eps);  // sin P1 = sin P4
        QVERIFY(qAbs(m.kappa(0, 0) + m.kappa(3, 0)) < eps);  // cos P1 = -cos P4
    }

    void pureRotation()
    {
        WheelMixer m;
        float rim[4];
        m.rimSpeeds(0.0f, 0.0f, 2.0f, rim);
        for (float v : rim) {
            QVERIFY(qAbs(v - 0.16f) < 1e-6f); // R omega = 0.08 m x 2 rad/s
        }
    }

    void pureForward()
    {
        WheelMixer m;
        float rim[4];
        m.rimSpeeds(1.0f, 0.0f, 0.0f, rim);
        // cos 157 = -0.92050, cos 225 = -0.70711, cos 315 = 0.70711, cos 23 = 0.92050
        QVERIFY(qAbs(rim[0] + 0.92050f) < 1e-4f);
        QVERIFY(qAbs(rim[1] + 0.70711f) < 1e-4f);
        QVERIFY(qAbs(rim[2] - 0.70711f) < 1e-4f);
        QVERIFY(qAbs(rim[3] - 0.92050f) < 1e-4f);
    }

    void generalVelocityToHall()
    {
        WheelMixer m;
        const double vx = 0.8, vy = -0.5, w = 3.0;
        float hz[4];
        QVERIFY(!m.hallSetpoints(float(vx), float(vy), float(w), hz));
        for (int n = 0; n < 4; ++n) {
            const double rim = std::cos(rad(kPsiDeg[n])) * vx + std::sin(rad(kPsiDeg[n])) * vy + 0.08 * w;
            QVERIFY2(std::abs(hz[n] - rim * kHzPerMps) < 1e-3, qPrintable(QString::number(n)));
        }
    }

    void rimToHallConversion()
    {
        WheelMixer m;
        QVERIFY(std::abs(m.rimSpeedToHallHz(1.0f) - 152.789) < 1e-3);
        QVERIFY(std::abs(m.hallHzToRimSpeed(540.0f) - 540.0 / 152.789) < 1e-4);
        // eq. 3.4: rpm = 60 f / 8
        QCOMPARE(hallHzToMotorRpm(540.0f), 4050.0f);
        QCOMPARE(motorRpmToHallHz(1500.0f), 200.0f);
    }

    void saturationKeepsDirection()
    {
        WheelMixer m;
        float hz[4];
        // 5 m/s forward: wheels 1 and 4 want 0.9205 x 5 x 152.79 = 703 Hz > 540
        QVERIFY(m.hallSetpoints(5.0f, 0.0f, 0.0f, hz));
        QVERIFY(qAbs(qAbs(hz[0]) - 540.0f) < 1e-3f);
        QVERIFY(qAbs(qAbs(hz[3]) - 540.0f) < 1e-3f);
        // ratios unchanged: wheel 2 / wheel 1 = cos 225 / cos 157
        const double ratio = std::cos(rad(225.0)) / std::cos(rad(157.0));
        QVERIFY(std::abs(hz[1] / hz[0] - ratio) < 1e-5);
    }

    void customGeometry()
    {
        RobotGeometry g;
        g.wheelRadiusM = 0.03f;
        g.gearRatio = 1.0f;
        g.polePairs = 1.0f;
        g.wheelDistanceM = 0.1f;
        WheelMixer m(g);
        float hz[4];
        m.hallSetpoints(0.0f, 0.0f, 1.0f, hz);
        // 0.1 m/s rim -> 0.1 / (2 pi 0.03) rev/s
        QVERIFY(std::abs(hz[2] - 0.1 / (2.0 * M_PI * 0.03)) < 1e-5);
    }
};

QTEST_APPLESS_MAIN(TestWheelMixer)
#include "tst_wheel_mixer.moc"
