// The collision guard on two robots driving at each other and on a robot
// driving at a standing obstacle.
#include "motion/CollisionGuard.h"

#include <QtTest>

using namespace ssl::motion;

class TestCollisionGuard : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void headOnRobotsPassEachOther()
    {
        const CollisionGuard guard;
        const double sep = guard.minimumSeparation();
        QVERIFY(std::abs(sep - 0.22) < 1e-12);
        std::vector<CollisionGuard::Body> b(2);
        b[0] = {{-1.0, 0.0}, {1.0, 0.0}, true};
        b[1] = {{1.0, 0.01}, {-1.0, 0.0}, true};
        double closest = 10.0;
        const double dt = 0.01;
        for (int k = 0; k < 400; ++k) {
            auto bodies = b;
            bodies[0].velocity_mps = {1.0, 0.0}; // each wants to go straight through
            bodies[1].velocity_mps = {-1.0, 0.0};
            guard.apply(bodies);
            for (int i = 0; i < 2; ++i) {
                b[i].position_m += bodies[i].velocity_mps * dt;
                b[i].velocity_mps = bodies[i].velocity_mps;
            }
            closest = std::min(closest, (b[0].position_m - b[1].position_m).norm());
        }
        QVERIFY2(closest > 0.18, qPrintable(QString::number(closest))); // never touch (2R = 0.18)
        QVERIFY(b[0].position_m.x() > 1.0 && b[1].position_m.x() < -1.0);   // and got past
    }

    void aStandingObstacleTakesNoShare()
    {
        const CollisionGuard guard;
        std::vector<CollisionGuard::Body> b{{{0.0, 0.0}, {2.0, 0.0}, true}, {{0.3, 0.0}, {0.0, 0.0}, false}};
        QCOMPARE(guard.apply(b), 1);
        // Gap 0.08 m → allowed closing speed 0.08 / 0.35 s.
        QVERIFY(std::abs(b[0].velocity_mps.x() - 0.08 / 0.35) < 1e-9);
        QVERIFY(b[0].velocity_mps.y() < 0.0); // sidestep to the right
        QCOMPARE(b[1].velocity_mps, Eigen::Vector2d(0.0, 0.0));
        // Moving away is never touched.
        std::vector<CollisionGuard::Body> away{{{0.0, 0.0}, {-2.0, 0.0}, true}, {{0.25, 0.0}, {0.0, 0.0}, false}};
        QCOMPARE(guard.apply(away), 0);
    }
};

QTEST_GUILESS_MAIN(TestCollisionGuard)
#include "tst_collisionguard.moc"
