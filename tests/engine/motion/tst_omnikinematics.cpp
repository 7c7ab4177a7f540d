// κ (thesis eq. 5.29/5.30), its pseudo-inverse, and the unit conversions,
// against hand-computed values for the thesis's wheel angles.
#include "motion/OmniKinematics.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::motion;

class TestOmniKinematics : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void kappaHasTheThesisSymmetries()
    {
        const OmniKinematics k;
        const auto &K = k.kappa();
        // Table 5.1: 157°, 225°, 315°, 23°; eqs. 5.20–5.25.
        QVERIFY(std::abs(K(0, 0) - std::cos(157.0 * M_PI / 180.0)) < 1e-6);
        QVERIFY(std::abs(K(1, 1) - K(1, 0)) < 1e-6);  // sin Ψ2 = cos Ψ2
        QVERIFY(std::abs(K(2, 1) + K(2, 0)) < 1e-6);  // sin Ψ3 = −cos Ψ3
        QVERIFY(std::abs(K(0, 1) - K(3, 1)) < 1e-6);  // sin Ψ1 = sin Ψ4
        QVERIFY(std::abs(K(0, 0) + K(3, 0)) < 1e-6);  // cos Ψ1 = −cos Ψ4
        for (int n = 0; n < 4; ++n)
            QCOMPARE(K(n, 2), 1.0);
    }

    void forwardDriveByHand()
    {
        const OmniKinematics k;
        // vx = 1 m/s: wheel n turns at cos Ψn (eq. 5.28).
        const auto w = k.rimSpeeds({1.0, 0.0, 0.0});
        QVERIFY(std::abs(w[0] - (-0.920505)) < 1e-5);
        QVERIFY(std::abs(w[1] - (-0.707107)) < 1e-5);
        QVERIFY(std::abs(w[2] - 0.707107) < 1e-5);
        QVERIFY(std::abs(w[3] - 0.920505) < 1e-5);
        // Pure rotation: every wheel at R ω (R = 0.08 m).
        const auto r = k.rimSpeeds({0.0, 0.0, 2.0});
        for (int n = 0; n < 4; ++n)
            QVERIFY(std::abs(r[n] - 0.16) < 1e-6); // R is a float in the firmware geometry
    }

    void pseudoInverseRecoversRigidMotionAndFlagsSlip()
    {
        const OmniKinematics k;
        const OmniKinematics::BodyVelocity v(0.7, -0.4, 1.3);
        const auto w = k.rimSpeeds(v);
        QVERIFY((k.bodyVelocity(w) - v).norm() < 1e-12);
        QVERIFY(k.slipResidual(w) < 1e-12);
        // One wheel spinning 0.3 m/s faster than the body allows.
        auto slipping = w;
        slipping[0] += 0.3;
        QVERIFY(k.slipResidual(slipping) > 0.05);
        // κ⁺ κ = I (κ has full column rank with these angles).
        QVERIFY((k.kappaPseudoInverse() * k.kappa() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    }

    void unitsFollowTheThesis()
    {
        const OmniKinematics k;
        // 1 m/s at the rim of a 25 mm wheel: 6.366 wheel rev/s → ×3 gear → 1145.9 rpm.
        QVERIFY(std::abs(k.rimSpeedToMotorRpm(1.0) - 1145.916) < 1e-2);
        QVERIFY(std::abs(k.motorRpmToRimSpeed(1145.916) - 1.0) < 1e-5);
        // Hall Hz = pole pairs (8) × rev/s: 1145.9 rpm = 19.099 rev/s = 152.79 Hz.
        QVERIFY(std::abs(k.hallHzToRimSpeed(152.789) - 1.0) < 1e-4);
        const auto est = k.bodyVelocityFromHall(k.rimSpeeds({0.5, 0.2, -1.0}) * (152.789 / 1.0));
        QVERIFY((est - OmniKinematics::BodyVelocity(0.5, 0.2, -1.0)).norm() < 1e-4);
    }
};

QTEST_GUILESS_MAIN(TestOmniKinematics)
#include "tst_omnikinematics.moc"
