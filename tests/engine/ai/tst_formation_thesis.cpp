// The thesis's methods on the five robots of Table 5.2 (in the thesis's units),
// against numbers derived independently (by hand / a separate script that
// enumerates assignments and line pairs), and the thesis's own tables.
#include "ai/formation/CircleBruteForce.h"
#include "ai/formation/CircleExact.h"
#include "ai/formation/CircleHeuristic.h"
#include "ai/formation/LineBruteForce.h"
#include "ai/formation/LineExact.h"
#include "ai/formation/LineHeuristic.h"
#include "ai/formation/LineLeastSquares.h"

#include <QtTest>

using namespace ssl::ai;

namespace {
Points2 table52() { return {{127, 65}, {189, 221}, {284, 360}, {432, 184}, {623, 542}}; }

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }
} // namespace

class TestFormationThesis : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void lineHeuristic()
    {
        const Points2 p = table52();
        const FormationResult r = LineHeuristic::solve(p);
        QVERIFY(r.ok());
        // R1 and R5 stay; points at 1/4, 2/4, 3/4 of R1→R5: (251, 184.25), (375, 303.5), (499, 422.75).
        QVERIFY(r.targets[0] == p[0]);
        QVERIFY(r.targets[4] == p[4]);
        QVERIFY((r.targets[1] - Eigen::Vector2d(251, 184.25)).norm() < 1e-9);
        QVERIFY((r.targets[2] - Eigen::Vector2d(375, 303.5)).norm() < 1e-9);
        QVERIFY((r.targets[3] - Eigen::Vector2d(499, 422.75)).norm() < 1e-9);
        // √(62²+36.75²) + √(91²+56.5²) + √(67²+238.75²) = 72.07 + 107.11 + 247.97; Table 5.3: 427.
        QVERIFY2(near(r.totalDisplacement, 427.1595, 1e-3), qPrintable(QString::number(r.totalDisplacement)));
        const FormationResult g =
            LineHeuristic::solve(p, {0.0, ThesisGreedyAssignment::Order::GlobalGreedy});
        QVERIFY(near(g.totalDisplacement, 427.1595, 1e-3));
        // A threshold that catches R2 → (251, 184.25) first changes nothing here.
        QVERIFY(near(LineHeuristic::solve(p, {80.0, ThesisGreedyAssignment::Order::RobotOrder}).totalDisplacement,
                     427.1595, 1e-3));
    }

    void leastSquares()
    {
        const FormationResult r = LineLeastSquares::solve(table52());
        QVERIFY(r.ok());
        // b = −B + √(B²+1) = 0.894944, a = −21.826; Σ perpendicular distances 309.42 (Table 5.3: 309).
        QVERIFY2(near(r.totalDisplacement, 309.4234, 1e-3), qPrintable(QString::number(r.totalDisplacement)));
        for (const auto &t : r.targets) // on y = a + b x
            QVERIFY(near(t.y(), -21.826361 + 0.8949437 * t.x(), 1e-4));
    }

    void exactLineBeatsTheBruteForceFigure()
    {
        const FormationResult r = LineExact::solve(table52());
        // Through R1 and R5: b = 477/496, Σ = 298.910 < the thesis's brute-force 304.
        QVERIFY2(near(r.totalDisplacement, 298.9104, 1e-3), qPrintable(QString::number(r.totalDisplacement)));
        QVERIFY(r.targets[0] == table52()[0] || (r.targets[0] - table52()[0]).norm() < 1e-9);
        // The grid can only approach it from above.
        const FormationResult g = LineBruteForce::solve(table52());
        QVERIFY(g.totalDisplacement >= r.totalDisplacement - 1e-9);
        QVERIFY(g.totalDisplacement < r.totalDisplacement + 2.0);
    }

    void exactLineAgainstPairEnumeration()
    {
        // The optimum goes through two robots: enumerate all pairs independently.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-3, 3);
        for (int trial = 0; trial < 50; ++trial) {
            Points2 p;
            const int n = 2 + trial % 9;
            for (int i = 0; i < n; ++i)
                p.emplace_back(u(rng), u(rng));
            double best = 1e300;
            for (int i = 0; i < n; ++i)
                for (int j = i + 1; j < n; ++j) {
                    const Eigen::Vector2d d = (p[j] - p[i]).normalized();
                    double s = 0;
                    for (const auto &q : p)
                        s += std::abs(d.x() * (q.y() - p[i].y()) - d.y() * (q.x() - p[i].x()));
                    best = std::min(best, s);
                }
            QVERIFY(near(LineExact::fit(p).totalDistance(p), best, 1e-9));
        }
    }

    void circleHeuristic()
    {
        const Points2 p = table52();
        const FormationResult r = CircleHeuristic::solve(p);
        QVERIFY(r.ok());
        QVERIFY(r.targets[4] == p[4]); // R_max fixed
        const Eigen::Vector2d c(375, 303.5);
        const double radius = 0.5 * std::hypot(496, 477);
        for (const auto &t : r.targets)
            QVERIFY(near((t - c).norm(), radius, 1e-9));
        // Table 5.4: 882. Derived independently: 881.47 with the text's reading.
        QVERIFY2(near(r.totalDisplacement, 881.47, 0.01), qPrintable(QString::number(r.totalDisplacement)));
        const FormationResult m = CircleHeuristic::solve(p, {CircleHeuristic::Fixed::FixMinX, 0.0, {}});
        QVERIFY(m.targets[0] == p[0]);
        QVERIFY(near(m.totalDisplacement, 1016.02, 0.01)); // does not match the table
        const FormationResult a = CircleHeuristic::solve(p, {CircleHeuristic::Fixed::NoneFixed, 0.0, {}});
        QVERIFY(a.ok());
        for (const auto &t : a.targets)
            QVERIFY(near((t - c).norm(), radius, 1e-9));
    }

    void circleExactAgainstFineGrid()
    {
        const Points2 p = table52();
        const CircleExact::Fit f = CircleExact::fit(p, {});
        QVERIFY(f.gap <= 1e-6 * f.cost);
        // An independent coarse-to-fine grid over centres (radius = median distance).
        const auto cost = [&](double x, double y) {
            std::vector<double> d;
            for (const auto &q : p)
                d.push_back(std::hypot(q.x() - x, q.y() - y));
            std::sort(d.begin(), d.end());
            double s = 0;
            for (double v : d)
                s += std::abs(v - d[2]);
            return s;
        };
        const CircleSearchBox box = CircleSearchBox::around(p);
        double best = 1e300, bx = 0, by = 0;
        for (double x = box.cxMin; x <= box.cxMax; x += 2.0)
            for (double y = box.cyMin; y <= box.cyMax; y += 2.0) {
                const double v = cost(x, y);
                if (v < best) {
                    best = v;
                    bx = x;
                    by = y;
                }
            }
        for (double h = 1.0; h > 1e-4; h /= 4) // refine around the grid minimum
            for (double x = bx - 8 * h; x <= bx + 8 * h; x += h)
                for (double y = by - 8 * h; y <= by + 8 * h; y += h)
                    if (cost(x, y) < best) {
                        best = cost(x, y);
                        bx = x;
                        by = y;
                    }
        QVERIFY2(f.cost <= best + 1e-6, qPrintable(QString("%1 vs grid %2").arg(f.cost).arg(best)));
        QVERIFY(f.cost >= best - 0.05); // the grid gets close: the bound is not fooling us
        // The thesis's brute force reports 434; the true optimum in this box is far lower.
        QVERIFY(f.cost < 434.0 * 0.6);
        const FormationResult g = CircleBruteForce::solve(p);
        QVERIFY(g.totalDisplacement >= f.cost - 1e-9);
    }

    void badInput()
    {
        QVERIFY(!LineHeuristic::solve({{0, 0}}).ok());
        QVERIFY(!CircleHeuristic::solve({{0, 0}, {1, 0}}).ok());
        QVERIFY(QString::fromStdString(CircleExact::solve({{0, 0}, {1, 0}}).error).contains("at least 3"));
        QVERIFY(QString::fromStdString(LineExact::solve({{0, 0}, {0, 0}}).error).contains("same position"));
        QVERIFY(QString::fromStdString(LineLeastSquares::solve({{0, 0}, {std::nan(""), 1}}).error).contains("non-finite"));
        // Degenerate but valid: all on a vertical line.
        const FormationResult v = LineLeastSquares::solve({{1, 0}, {1, 1}, {1, 3}});
        QVERIFY(v.ok());
        QVERIFY(near(v.totalDisplacement, 0.0, 1e-9));
        QVERIFY(near(LineHeuristic::solve({{1, 0}, {1, 1}, {1, 3}}).totalDisplacement, 0.5, 1e-9));
    }
};

QTEST_APPLESS_MAIN(TestFormationThesis)
#include "tst_formation_thesis.moc"
