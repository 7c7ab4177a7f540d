// Our formation methods: Hungarian against all permutations, the joint
// pose + assignment fit against exhaustive search over every assignment
// (n ≤ 7), invariants of the shapes, hand-checked small cases.
#include "ai/formation/FormationSolver.h"
#include "ai/formation/HungarianAssignment.h"
#include "ai/formation/ShapeFit.h"

#include <QtTest>

#include <algorithm>
#include <numeric>
#include <limits>
#include <random>

using namespace ssl::ai;

namespace {

Points2 randomPoints(std::mt19937 &rng, int n, double half)
{
    std::uniform_real_distribution<double> u(-half, half);
    Points2 p;
    for (int i = 0; i < n; ++i)
        p.emplace_back(u(rng), u(rng));
    return p;
}

// Best objective over every assignment of robots to slots (pose optimal for each).
double exhaustive(const Points2 &p, const std::vector<ShapeFit::Complex> &slots, const ShapeFit::Options &options)
{
    ShapeFit::Options o = options;
    o.poseIterations = o.objective == ShapeFit::Objective::MaxDisplacement ? 150 : 300;
    std::vector<int> perm(p.size());
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
        const ShapeFit::Fit f = ShapeFit::fitPose(p, slots, perm, o);
        best = std::min(best, o.objective == ShapeFit::Objective::MaxDisplacement ? f.max : f.total);
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
}

FormationRequest request(FormationShape shape, Points2 p, double minSpacing)
{
    FormationRequest r;
    r.shape = shape;
    r.positions = std::move(p);
    r.minSpacing = minSpacing;
    return r;
}

} // namespace

class TestShapeFit : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void hungarianAgainstPermutations()
    {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(0, 10);
        for (int trial = 0; trial < 60; ++trial) {
            const int n = 1 + trial % 6, m = n + (trial / 6) % 3;
            Eigen::MatrixXd c(n, m);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < m; ++j)
                    c(i, j) = std::floor(u(rng)); // ties on purpose
            std::vector<int> cols(static_cast<size_t>(m));
            std::iota(cols.begin(), cols.end(), 0);
            double best = 1e300;
            do { // the first n columns of every permutation of m
                double s = 0;
                for (int i = 0; i < n; ++i)
                    s += c(i, cols[static_cast<size_t>(i)]);
                best = std::min(best, s);
            } while (std::next_permutation(cols.begin(), cols.end()));
            const std::vector<int> a = HungarianAssignment::solve(c);
            QCOMPARE(static_cast<int>(a.size()), n);
            std::vector<int> sorted = a;
            std::sort(sorted.begin(), sorted.end());
            QVERIFY(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
            QVERIFY(std::abs(HungarianAssignment::cost(c, a) - best) < 1e-9);
        }
    }

    void hungarianRefusesWhatItCannotSolve()
    {
        QVERIFY(HungarianAssignment::solve(Eigen::MatrixXd::Zero(3, 2)).empty()); // rows > columns
        Eigen::MatrixXd c = Eigen::MatrixXd::Constant(2, 2, std::numeric_limits<double>::infinity());
        QVERIFY(HungarianAssignment::solve(c).empty()); // terminates
        FormationRequest r = request(FormationShape::Line, {{0, 0}, {1e300, 0}}, 0.2);
        QVERIFY(QString::fromStdString(FormationSolver::solve(r, "optimal_spaced").error).contains("far away"));
    }

    void handCheckedLine()
    {
        // Two robots 1 m apart: already a line with spacing 1 ≥ 0.2, nobody moves.
        FormationResult r = FormationSolver::solve(request(FormationShape::Line, {{0, 0}, {1, 0}}, 0.2), "optimal_spaced");
        QVERIFY(r.ok());
        QVERIFY(r.totalDisplacement < 1e-6);
        // Spacing 2 m demanded: each moves 0.5 m outwards along the line.
        r = FormationSolver::solve(request(FormationShape::Line, {{0, 0}, {1, 0}}, 2.0), "optimal_spaced");
        QVERIFY2(std::abs(r.totalDisplacement - 1.0) < 1e-6, qPrintable(QString::number(r.totalDisplacement)));
        QVERIFY(std::abs(r.minSpacing - 2.0) < 1e-9);
        // Three collinear robots at 0, 1, 3. Errors eᵢ = xᵢ − tᵢ of an equally spaced line have
        // e₀ − 2e₁ + e₂ = x₀ − 2x₁ + x₂ = 1, so Σ|eᵢ| ≥ 1/2 (attained: targets 0, 1.5, 3) and
        // max|eᵢ| ≥ 1/4 (attained: targets −0.25, 1.25, 2.75).
        r = FormationSolver::solve(request(FormationShape::Line, {{0, 0}, {1, 0}, {3, 0}}, 0.2), "optimal_spaced");
        QVERIFY2(std::abs(r.totalDisplacement - 0.5) < 1e-6, qPrintable(QString::number(r.totalDisplacement)));
        r = FormationSolver::solve(request(FormationShape::Line, {{0, 0}, {1, 0}, {3, 0}}, 0.2), "min_max");
        QVERIFY2(std::abs(r.maxDisplacement - 0.25) < 1e-4, qPrintable(QString::number(r.maxDisplacement)));
    }

    void handCheckedCircle()
    {
        // An equilateral triangle is a regular polygon already.
        Points2 p;
        for (int k = 0; k < 3; ++k)
            p.emplace_back(2 + std::cos(0.3 + 2 * M_PI * k / 3), -1 + std::sin(0.3 + 2 * M_PI * k / 3));
        const FormationResult r = FormationSolver::solve(request(FormationShape::Circle, p, 0.2), "optimal_spaced");
        QVERIFY2(r.totalDisplacement < 1e-6, qPrintable(QString::number(r.totalDisplacement)));
        // Too small for the spacing: radius forced to 2/(2 sin 60°) = 1.1547, each moves 0.1547.
        const FormationResult s = FormationSolver::solve(request(FormationShape::Circle, p, 2.0), "optimal_spaced");
        QVERIFY2(std::abs(s.totalDisplacement - 3 * (2 / std::sqrt(3.0) - 1)) < 1e-6,
                 qPrintable(QString::number(s.totalDisplacement)));
        QVERIFY(std::abs(s.minSpacing - 2.0) < 1e-9);
    }

    void optimalAgainstExhaustiveAssignment()
    {
        std::mt19937 rng(42);
        for (int trial = 0; trial < 36; ++trial) {
            const int n = 3 + trial % 5; // 3 … 7
            const Points2 p = randomPoints(rng, n, 3.0);
            for (const bool circle : {false, true}) {
                for (const auto objective : {ShapeFit::Objective::TotalDisplacement, ShapeFit::Objective::MaxDisplacement}) {
                    if (n == 7 && objective == ShapeFit::Objective::MaxDisplacement && trial % 2)
                        continue; // Lawson per permutation is slow-ish: half of the n = 7 cases
                    ShapeFit::Options o;
                    o.objective = objective;
                    o.starts = circle ? ShapeFit::Starts::Circle : ShapeFit::Starts::Line;
                    const auto slots = circle ? ShapeFit::polygonSlots(p.size()) : ShapeFit::lineSlots(p.size());
                    const ShapeFit::Fit f = ShapeFit::fit(p, slots, o);
                    const double ours = objective == ShapeFit::Objective::MaxDisplacement ? f.max : f.total;
                    const double best = exhaustive(p, slots, o);
                    const double tol = objective == ShapeFit::Objective::MaxDisplacement ? 1e-3 : 1e-6;
                    QVERIFY2(ours <= best * (1 + tol) + 1e-9,
                             qPrintable(QString("n=%1 circle=%2 max=%3: ours %4, exhaustive %5")
                                            .arg(n)
                                            .arg(circle)
                                            .arg(objective == ShapeFit::Objective::MaxDisplacement)
                                            .arg(ours, 0, 'g', 10)
                                            .arg(best, 0, 'g', 10)));
                }
            }
        }
    }

    void invariants()
    {
        std::mt19937 rng(3);
        for (int trial = 0; trial < 40; ++trial) {
            const int n = 2 + trial % 12;
            // Clustered robots (0.3 m box) so that the spacing constraint is active half the time.
            const Points2 p = randomPoints(rng, n, trial % 2 ? 0.3 : 3.0);
            const double spacing = 0.2;
            for (const auto &method : {std::string("optimal_spaced"), std::string("min_max")}) {
                const FormationResult l = FormationSolver::solve(request(FormationShape::Line, p, spacing), method);
                QVERIFY(l.ok());
                QVERIFY(l.minSpacing >= spacing - 1e-9);
                // On one line, equally spaced: sorted projections are an arithmetic progression.
                const Eigen::Vector2d a = l.targets[0];
                Eigen::Vector2d far = l.targets[0];
                for (const auto &t : l.targets)
                    if ((t - a).norm() > (far - a).norm())
                        far = t;
                const Eigen::Vector2d u = (far - a).normalized();
                std::vector<double> s;
                for (const auto &t : l.targets) {
                    QVERIFY(std::abs(u.x() * (t - a).y() - u.y() * (t - a).x()) < 1e-9);
                    s.push_back(u.dot(t - a));
                }
                std::sort(s.begin(), s.end());
                for (size_t k = 1; k + 1 < s.size(); ++k)
                    QVERIFY(std::abs((s[k + 1] - s[k]) - (s[1] - s[0])) < 1e-9);
                if (n < 3)
                    continue;
                const FormationResult c = FormationSolver::solve(request(FormationShape::Circle, p, spacing), method);
                QVERIFY(c.ok());
                QVERIFY2(c.minSpacing >= spacing - 1e-9, qPrintable(QString::number(c.minSpacing)));
                Eigen::Vector2d centre = Eigen::Vector2d::Zero();
                for (const auto &t : c.targets)
                    centre += t;
                centre /= n;
                const double radius = (c.targets[0] - centre).norm();
                for (const auto &t : c.targets)
                    QVERIFY(std::abs((t - centre).norm() - radius) < 1e-9);
                QVERIFY(std::abs(c.minSpacing - 2 * radius * std::sin(M_PI / n)) < 1e-9);
            }
        }
    }

    void templateRecoversAPose()
    {
        // A "V" of five points; the robots stand on a rotated, scaled, shifted copy, shuffled.
        const Points2 v{{0, 0}, {1, 1}, {2, 2}, {-1, 1}, {-2, 2}};
        const double th = 0.7, s = 0.4;
        const Eigen::Vector2d shift(1.5, -2.0);
        const std::vector<int> order{3, 0, 4, 1, 2};
        Points2 robots;
        for (int k : order) {
            const Eigen::Vector2d q = v[static_cast<size_t>(k)];
            robots.emplace_back(shift + s * Eigen::Vector2d(std::cos(th) * q.x() - std::sin(th) * q.y(),
                                                            std::sin(th) * q.x() + std::cos(th) * q.y()));
        }
        FormationRequest r = request(FormationShape::Template, robots, 0.2);
        r.templatePoints = v;
        FormationResult f = FormationSolver::solve(r, "optimal_spaced");
        QVERIFY(f.ok());
        QVERIFY2(f.totalDisplacement < 1e-6, qPrintable(QString::number(f.totalDisplacement)));
        // Without scaling the template stays 1.41 between neighbours: robots must move.
        r.templateScaling = false;
        f = FormationSolver::solve(r, "optimal_spaced");
        QVERIFY(f.ok());
        QVERIFY(f.totalDisplacement > 0.1);
        QVERIFY(std::abs(f.minSpacing - std::sqrt(2.0)) < 1e-9);
        // Too few template points is an error, not a crash.
        r.templatePoints = {{0, 0}, {1, 0}};
        QVERIFY(!FormationSolver::solve(r, "optimal_spaced").ok());
        QVERIFY(!FormationSolver::solve(r, "heuristic").ok());
    }

    void templateWithSpareSlots()
    {
        // Six template points, four robots standing on four of them (shifted by (2, 1)):
        // the rectangular assignment picks those four and nobody moves.
        const Points2 t{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
        FormationRequest r = request(FormationShape::Template, {{2, 1}, {4, 2}, {3, 1}, {2, 2}}, 0.2);
        r.templatePoints = t;
        r.templateScaling = false;
        const FormationResult f = FormationSolver::solve(r, "optimal_spaced");
        QVERIFY(f.ok());
        QVERIFY2(f.totalDisplacement < 1e-6, qPrintable(QString::number(f.totalDisplacement)));
    }

    void oursNeverWorseThanTheirsWhereComparable()
    {
        // optimal_spaced places robots equally spaced like the heuristics, so it must
        // not need more total displacement than them (the heuristic is one feasible pose).
        std::mt19937 rng(11);
        for (int trial = 0; trial < 30; ++trial) {
            const int n = 3 + trial % 8;
            const Points2 p = randomPoints(rng, n, 3.0);
            const FormationRequest line = request(FormationShape::Line, p, 0.0);
            const double ours = FormationSolver::solve(line, "optimal_spaced").totalDisplacement;
            const double theirs = FormationSolver::solve(line, "heuristic").totalDisplacement;
            QString pts;
            for (const auto &q : p)
                pts += QString("%1,%2;").arg(q.x(), 0, 'g', 17).arg(q.y(), 0, 'g', 17);
            QVERIFY2(ours <= theirs * (1 + 1e-7), qPrintable(QString("%1 > %2 for %3").arg(ours, 0, 'g', 12).arg(theirs, 0, 'g', 12).arg(pts)));
            const FormationRequest circle = request(FormationShape::Circle, p, 0.0);
            QVERIFY(FormationSolver::solve(circle, "optimal_spaced").totalDisplacement <=
                    FormationSolver::solve(circle, "heuristic").totalDisplacement * (1 + 1e-7));
        }
    }
};

QTEST_APPLESS_MAIN(TestShapeFit)
#include "tst_shapefit.moc"
