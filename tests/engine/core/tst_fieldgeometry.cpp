// The field's goal walls: the one place the simulator's bodies, the
// planner's obstacles and the skills' clearances take them from.
#include "core/FieldGeometry.h"

#include <QtTest>

#include <cmath>

using namespace ssl;

class TestFieldGeometry : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // Division B (rules 2.1.3): the goal is 1.0 m wide inside, 0.18 m deep,
    // walls 0.02 m thick, so behind the goal line at x = 4.5 the back wall
    // spans x 4.68..4.70 and |y| ≤ 0.52, the side walls x 4.5..4.70 at
    // 0.50 ≤ |y| ≤ 0.52; the negative goal is the mirror image.
    void divisionBGoalWallsByTheRules()
    {
        const FieldGeometry f = FieldGeometry::divisionB();
        QVERIFY(f.hasGoalWalls());
        const auto near = [](const Eigen::Vector2d &a, double x, double y) {
            return std::abs(a.x() - x) < 1e-12 && std::abs(a.y() - y) < 1e-12;
        };
        const auto pos = f.goalWalls(1.0);
        QVERIFY(near(pos[0].min_m, 4.68, -0.52) && near(pos[0].max_m, 4.70, 0.52));
        QVERIFY(near(pos[1].min_m, 4.5, 0.50) && near(pos[1].max_m, 4.70, 0.52));
        QVERIFY(near(pos[2].min_m, 4.5, -0.52) && near(pos[2].max_m, 4.70, -0.50));
        const auto neg = f.goalWalls(-1.0);
        QVERIFY(near(neg[0].min_m, -4.70, -0.52) && near(neg[0].max_m, -4.68, 0.52));
        QVERIFY(near(neg[1].min_m, -4.70, 0.50) && near(neg[1].max_m, -4.5, 0.52));
    }

    // Distances worked out by hand from those boxes.
    void distanceToTheNearestGoalWall_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("distance");
        QTest::newRow("centre of the goal mouth, on the line") << 4.5 << 0.0 << 0.18;
        QTest::newRow("in the goal, 5 cm off the side wall") << 4.6 << 0.45 << 0.05;
        QTest::newRow("in front of the post") << 4.3 << 0.51 << 0.2;
        QTest::newRow("diagonal from the back corner") << 4.73 << 0.56 << 0.05;
        QTest::newRow("inside the back wall") << 4.69 << 0.0 << 0.0;
        QTest::newRow("at the other goal's post") << -4.5 << -0.55 << 0.03;
        QTest::newRow("centre spot") << 0.0 << 0.0 << std::hypot(4.5, 0.5);
    }
    void distanceToTheNearestGoalWall()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, distance);
        const FieldGeometry f = FieldGeometry::divisionB();
        QVERIFY2(std::abs(f.goalWallDistance({x, y}) - distance) < 1e-9, qPrintable(QString::number(f.goalWallDistance({x, y}))));
    }

    // A field without goal depth has no walls (nothing to bump into).
    void noDepthNoWalls()
    {
        FieldGeometry f = FieldGeometry::divisionB();
        f.goalDepth_m = 0.0;
        QVERIFY(!f.hasGoalWalls());
        QVERIFY(std::isinf(f.goalWallDistance({4.5, 0.0})));
    }
};

QTEST_APPLESS_MAIN(TestFieldGeometry)
#include "tst_fieldgeometry.moc"
