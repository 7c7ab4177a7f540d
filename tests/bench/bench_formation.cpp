// Formation methods: every method on the five robots of thesis Table 5.2
// against the thesis's times (10–25 ms line, 0.16 s / 22.8 s circle) and
// against the brute-force grids measured in the same run (the baseline),
// then scaling at n = 11, 22, 100, 1000 (time and displacement; displacement
// ratio against the thesis heuristic), and the trajectory planner.
// Usage: bench_formation [--smoke]
#include "BenchTimer.h"

#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTrajectoryPlanner.h"
#include "ai/formation/ShapeFit.h"

#include <algorithm>
#include <numeric>

#include <cstdio>
#include <cstring>
#include <map>
#include <random>

using namespace ssl::ai;

namespace {

Points2 randomRobots(std::mt19937 &rng, int n)
{
    // Spread over a Division B field (9 m × 6 m), or wider for many robots, ≥ 0.25 m apart.
    const double half = n <= 22 ? 1.0 : std::sqrt(n / 22.0);
    std::uniform_real_distribution<double> ux(-4.5 * half, 4.5 * half), uy(-3.0 * half, 3.0 * half);
    Points2 p;
    while (static_cast<int>(p.size()) < n) {
        const Eigen::Vector2d c(ux(rng), uy(rng));
        bool ok = true;
        for (const auto &q : p)
            ok = ok && (q - c).norm() >= 0.25;
        if (ok)
            p.push_back(c);
    }
    return p;
}

double timeUs(int reps, const FormationRequest &r, const std::string &m, FormationResult &out)
{
    return 1000.0 * medianMs(reps, [&] { out = FormationSolver::solve(r, m); });
}

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const int reps = smoke ? 1 : 9;

    // --- n = 5, thesis Table 5.2 (units = cm) ---------------------------------------------
    FormationRequest thesis;
    thesis.positions = {{127, 65}, {189, 221}, {284, 360}, {432, 184}, {623, 542}};
    thesis.minSpacing = 20.0; // 0.2 m in cm
    const std::map<std::string, double> thesisLineMs{{"heuristic", 25}, {"brute_force", 17}, {"least_squares", 10}};
    const std::map<std::string, double> thesisCircleMs{{"heuristic", 160}, {"brute_force", 22800}};
    for (const FormationShape shape : {FormationShape::Line, FormationShape::Circle}) {
        thesis.shape = shape;
        FormationResult base;
        const double baseUs = timeUs(smoke ? 1 : 3, thesis, "brute_force", base);
        std::printf("\n%s, n = 5 (Table 5.2), baseline = our brute-force grid %.0f µs, total %.1f\n",
                    shape == FormationShape::Line ? "line" : "circle", baseUs, base.totalDisplacement);
        std::printf("  %-15s %10s %10s %10s %14s %16s\n", "method", "time µs", "total", "max", "vs our grid", "vs thesis time");
        const auto &th = shape == FormationShape::Line ? thesisLineMs : thesisCircleMs;
        for (const auto &m : FormationSolver::methods(shape)) {
            FormationResult r;
            const double us = m == "brute_force" ? baseUs : timeUs(reps, thesis, m, r);
            if (m == "brute_force")
                r = base;
            const auto t = th.find(m);
            char vsThesis[32] = "—";
            if (t != th.end())
                std::snprintf(vsThesis, sizeof vsThesis, "%.0f× faster", t->second * 1000.0 / us);
            std::printf("  %-15s %10.1f %10.1f %10.1f %13.4f× %16s\n", m.c_str(), us, r.totalDisplacement,
                        r.maxDisplacement, us / baseUs, vsThesis);
        }
    }

    // --- joint fit vs exhaustive assignment (baseline: every n! assignment, pose optimal for each) ---
    {
        std::mt19937 g(7);
        std::printf("\noptimal_spaced vs exhaustive assignment (n! pose fits), circle, random sets\n");
        std::printf("  %3s %14s %16s %8s %16s\n", "n", "ours µs", "exhaustive µs", "speed-up", "total ours/best");
        for (const int n : smoke ? std::vector<int>{5} : std::vector<int>{5, 6, 7}) {
            const Points2 p = randomRobots(g, n);
            const auto slots = ShapeFit::polygonSlots(static_cast<size_t>(n));
            ShapeFit::Options o;
            o.starts = ShapeFit::Starts::Circle;
            ShapeFit::Fit ours;
            const double oursUs = 1000.0 * medianMs(reps, [&] { ours = ShapeFit::fit(p, slots, o); });
            double best = 1e300;
            const double exUs = 1000.0 * medianMs(1, [&] {
                ShapeFit::Options e = o;
                e.poseIterations = 300;
                std::vector<int> perm(static_cast<size_t>(n));
                std::iota(perm.begin(), perm.end(), 0);
                do
                    best = std::min(best, ShapeFit::fitPose(p, slots, perm, e).total);
                while (std::next_permutation(perm.begin(), perm.end()));
            });
            std::printf("  %3d %14.1f %16.1f %7.0f× %16.6f\n", n, oursUs, exUs, exUs / oursUs, ours.total / best);
        }
    }

    // --- scaling ---------------------------------------------------------------------------
    std::mt19937 rng(2026);
    const std::vector<int> sizes = smoke ? std::vector<int>{11} : std::vector<int>{11, 22, 100, 1000};
    for (const FormationShape shape : {FormationShape::Line, FormationShape::Circle}) {
        std::printf("\n%s scaling (m; ratio = total / thesis heuristic's total, < 1 is better)\n",
                    shape == FormationShape::Line ? "line" : "circle");
        std::printf("  %5s %-15s %12s %12s %10s %8s\n", "n", "method", "time µs", "total m", "min gap m", "ratio");
        for (const int n : sizes) {
            FormationRequest r;
            r.shape = shape;
            r.positions = randomRobots(rng, n);
            FormationResult heuristic;
            timeUs(1, r, "heuristic", heuristic);
            for (const auto &m : FormationSolver::methods(shape)) {
                // The grids are O(grid · n): only the thesis's own scale.
                if (m == "brute_force" && n > 22)
                    continue;
                if (m == "exact" && shape == FormationShape::Circle && n > 100)
                    continue;
                if (m == "min_max" && n > 100)
                    continue; // bottleneck assignment by binary search: too slow at 1000
                FormationResult res;
                const double us = timeUs(n >= 1000 || m == "brute_force" ? 1 : reps, r, m, res);
                std::printf("  %5d %-15s %12.1f %12.3f %10.3f %8.3f\n", n, m.c_str(), us, res.totalDisplacement,
                            res.minSpacing, res.totalDisplacement / heuristic.totalDisplacement);
            }
        }
    }

    // --- execution ---------------------------------------------------------------------------
    std::printf("\ntrajectory planner (2 m/s, 3 m/s², clearance 0.2 m) into optimal_spaced circles\n");
    std::printf("  %5s %12s %14s %10s %8s\n", "n", "plan ms", "to formation s", "min gap m", "ok");
    for (const int n : smoke ? std::vector<int>{5} : std::vector<int>{5, 11, 22}) {
        FormationRequest r;
        r.shape = FormationShape::Circle;
        r.positions = randomRobots(rng, n);
        const FormationResult f = FormationSolver::solve(r, "optimal_spaced");
        FormationPlan plan;
        const double ms = medianMs(smoke ? 1 : 3, [&] { plan = FormationTrajectoryPlanner().plan(r.positions, f.targets); });
        std::printf("  %5d %12.2f %14.2f %10.3f %8s\n", n, ms, plan.timeToFormation, plan.minClearance,
                    plan.collisionFree ? "yes" : "NO");
    }
    return 0;
}
