// The robot pattern geometry shared by the synthetic camera and vision.
#include "core/RobotPattern.h"

#include <QtTest>

#include <cmath>
#include <set>

using namespace ssl;

class TestCameraPattern : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sslPatternGeometry()
    {
        // Centre dot 50 mm, four 40 mm dots 65 mm from the centre
        // (35² + 54.772² = 65²); the front pair wider apart than the rear pair.
        const RobotPattern p = RobotPattern::sslStandard(Team::Yellow, 5);
        QCOMPARE(int(p.dots().size()), 5);
        QCOMPARE(p.dots()[0].color, RobotPatternColor::Yellow);
        QCOMPARE(p.dots()[0].radius_m, 0.025);
        QVERIFY(p.dots()[0].offset_m.norm() < 1e-12);
        for (size_t i = 1; i < 5; ++i) {
            QCOMPARE(p.dots()[i].radius_m, 0.020);
            QVERIFY(std::abs(p.dots()[i].offset_m.norm() - 0.065) < 1e-4);
        }
        const double front = (RobotPattern::sslCornerOffset(RobotPattern::FrontLeft)
                              - RobotPattern::sslCornerOffset(RobotPattern::FrontRight)).norm();
        const double rear = (RobotPattern::sslCornerOffset(RobotPattern::RearLeft)
                             - RobotPattern::sslCornerOffset(RobotPattern::RearRight)).norm();
        QVERIFY(std::abs(front - 2 * 0.054772) < 1e-9);
        QVERIFY(std::abs(rear - 2 * 0.035) < 1e-9);
        QVERIFY(RobotPattern::sslCornerOffset(RobotPattern::FrontLeft).y() > 0.0); // left = +y
        QVERIFY(RobotPattern::sslCornerOffset(RobotPattern::FrontLeft).x() > 0.0); // front = +x
    }

    void dotsFitTheTopAndDoNotOverlap()
    {
        std::vector<RobotPattern> all{RobotPattern::thesis(Team::Blue)};
        for (int id = 0; id < 16; ++id)
            all.push_back(RobotPattern::sslStandard(Team::Blue, id));
        for (const RobotPattern &p : all) {
            for (size_t i = 0; i < p.dots().size(); ++i) {
                const PatternDot &a = p.dots()[i];
                QVERIFY(a.offset_m.norm() + a.radius_m < RobotPattern::kTopRadius_m);
                QVERIFY(a.offset_m.x() + a.radius_m < RobotPattern::kFrontCutDistance_m);
                for (size_t j = i + 1; j < p.dots().size(); ++j) {
                    const PatternDot &b = p.dots()[j];
                    QVERIFY((a.offset_m - b.offset_m).norm() > a.radius_m + b.radius_m);
                }
            }
        }
    }

    void standardTableHasSixteenDistinctIds()
    {
        std::set<std::array<RobotPatternColor, 4>> seen;
        for (int id = 0; id < 16; ++id) {
            const auto c = RobotPattern::sslCornerColors(id);
            for (RobotPatternColor x : c)
                QVERIFY(x == RobotPatternColor::Pink || x == RobotPatternColor::Green);
            seen.insert(c);
            QCOMPARE(RobotPattern::sslIdFromCorners(c), id);
        }
        QCOMPARE(int(seen.size()), 16); // all 2⁴ combinations, each once
        // Spot checks of the league's table (FrontLeft, FrontRight, RearRight, RearLeft).
        using C = RobotPatternColor;
        QVERIFY((RobotPattern::sslCornerColors(0) == std::array<C, 4>{C::Pink, C::Pink, C::Pink, C::Green}));
        QVERIFY((RobotPattern::sslCornerColors(8) == std::array<C, 4>{C::Green, C::Green, C::Green, C::Green}));
        QVERIFY((RobotPattern::sslCornerColors(9) == std::array<C, 4>{C::Pink, C::Pink, C::Pink, C::Pink}));
        QVERIFY((RobotPattern::sslCornerColors(15) == std::array<C, 4>{C::Pink, C::Green, C::Pink, C::Pink}));
        QVERIFY_EXCEPTION_THROWN(RobotPattern::sslStandard(Team::Blue, 16), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(RobotPattern::sslCornerColors(-1), std::invalid_argument);
    }

    void thesisPattern()
    {
        const RobotPattern p = RobotPattern::forRobot(PatternScheme::Thesis, {Team::Blue, 3});
        QCOMPARE(p.scheme(), PatternScheme::Thesis);
        QCOMPARE(int(p.dots().size()), 2);
        QCOMPARE(p.dots()[0].color, RobotPatternColor::Blue);
        QCOMPARE(p.dots()[1].color, RobotPatternColor::Purple);
        QVERIFY(p.dots()[1].offset_m.x() > 0.0 && std::abs(p.dots()[1].offset_m.y()) < 1e-12);
    }

    void coloursAreDistinct()
    {
        // Every pair of marker colours differs by a lot in some channel.
        using C = RobotPatternColor;
        const C markers[] = {C::Blue, C::Yellow, C::Pink, C::Green, C::Purple, C::BallOrange, C::Carpet, C::FieldLine, C::RobotTop};
        for (C a : markers) {
            for (C b : markers) {
                if (a == b)
                    continue;
                const Bgr x = nominalBgr(a), y = nominalBgr(b);
                const int d = std::max({std::abs(x.b - y.b), std::abs(x.g - y.g), std::abs(x.r - y.r)});
                QVERIFY2(d >= 60, qPrintable(QString("%1 vs %2").arg(colorName(a), colorName(b))));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestCameraPattern)
#include "tst_camerapattern.moc"
