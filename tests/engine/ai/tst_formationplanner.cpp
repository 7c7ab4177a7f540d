// Trajectories into a formation: collision-free on random sets (checked
// independently at a fine step), speed and acceleration limits, the moving
// virtual structure.
#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTrajectoryPlanner.h"
#include "ai/formation/VirtualStructure.h"

#include <QtTest>

#include <random>

using namespace ssl::ai;

namespace {
// Robots spread over a 4 m × 3 m area, at least `gap` apart.
Points2 randomStarts(std::mt19937 &rng, int n, double gap)
{
    std::uniform_real_distribution<double> ux(-2, 2), uy(-1.5, 1.5);
    Points2 p;
    while (static_cast<int>(p.size()) < n) {
        const Eigen::Vector2d c(ux(rng), uy(rng));
        bool free = true;
        for (const auto &q : p)
            free = free && (q - c).norm() >= gap;
        if (free)
            p.push_back(c);
    }
    return p;
}
} // namespace

class TestFormationPlanner : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void straightLineProfile()
    {
        // One robot, 3 m at 2 m/s, 3 m/s²: accelerate 2/3 s (0.667 m), cruise 1.667 m (0.833 s),
        // brake 2/3 s: 2.1667 s in all.
        FormationTrajectoryPlanner planner;
        const FormationPlan p = planner.plan({{0, 0}}, {{3, 0}});
        QVERIFY(p.collisionFree);
        QVERIFY(std::abs(p.timeToFormation - (4.0 / 3.0 + 5.0 / 6.0)) < 1e-9);
        QVERIFY((p.positionsAt(10)[0] - Eigen::Vector2d(3, 0)).norm() < 1e-12);
        QVERIFY(std::abs(p.trajectories[0].positionAt(1.0 / 3).x() - 0.5 * 3 / 9) < 1e-12);
        // Short move: triangular, 2·√(L/a).
        const FormationPlan q = planner.plan({{0, 0}}, {{0, 0.75}});
        QVERIFY(std::abs(q.timeToFormation - 1.0) < 1e-9);
    }

    void swapNeedsToAvoid()
    {
        // Two robots swap places head-on: the straight paths collide, the plan must not.
        FormationTrajectoryPlanner planner;
        const FormationPlan p = planner.plan({{-1, 0}, {1, 0}}, {{1, 0}, {-1, 0}});
        QVERIFY2(p.collisionFree, p.error.c_str());
        QVERIFY(FormationTrajectoryPlanner::minimumDistance(p.trajectories, 1e-3) >= planner.clearance() - 1e-9);
    }

    void chainsAndRotations()
    {
        FormationTrajectoryPlanner planner;
        // Five robots 0.25 m apart on a line, each taking its right neighbour's place
        // (the last one goes to the front): targets are occupied at t = 0.
        Points2 starts, targets;
        for (int i = 0; i < 5; ++i)
            starts.emplace_back(0.25 * i, 0.0);
        for (int i = 0; i < 5; ++i)
            targets.push_back(starts[static_cast<size_t>((i + 1) % 5)]);
        FormationPlan p = planner.plan(starts, targets);
        QVERIFY2(p.collisionFree, p.error.c_str());
        QVERIFY(FormationTrajectoryPlanner::minimumDistance(p.trajectories, 1e-3) >= planner.clearance() - 1e-9);
        // Six robots on a circle of radius 0.5 each moving one place round.
        starts.clear();
        targets.clear();
        for (int i = 0; i < 6; ++i)
            starts.emplace_back(0.5 * std::cos(i * M_PI / 3), 0.5 * std::sin(i * M_PI / 3));
        for (int i = 0; i < 6; ++i)
            targets.push_back(starts[static_cast<size_t>((i + 1) % 6)]);
        p = planner.plan(starts, targets);
        QVERIFY2(p.collisionFree, p.error.c_str());
        QVERIFY(FormationTrajectoryPlanner::minimumDistance(p.trajectories, 1e-3) >= planner.clearance() - 1e-9);
    }

    void randomSetsAreCollisionFree()
    {
        std::mt19937 rng(5);
        FormationTrajectoryPlanner::Limits limits;
        FormationTrajectoryPlanner planner(limits);
        int planned = 0;
        for (int trial = 0; trial < 24; ++trial) {
            const int n = 3 + trial % 9;
            FormationRequest r;
            r.shape = trial % 2 ? FormationShape::Circle : FormationShape::Line;
            r.positions = randomStarts(rng, n, planner.clearance() + 0.01);
            const FormationResult f = FormationSolver::solve(r, trial % 3 ? "optimal_spaced" : "min_max");
            QVERIFY(f.ok());
            const FormationPlan p = planner.plan(r.positions, f.targets);
            QVERIFY2(p.collisionFree, qPrintable(QString("trial %1: %2").arg(trial).arg(p.error.c_str())));
            ++planned;
            // Independent check at a 1 ms step: clearance, start, end, speed and acceleration.
            const double dt = 1e-3;
            QVERIFY(FormationTrajectoryPlanner::minimumDistance(p.trajectories, dt) >= planner.clearance() - 1e-9);
            for (int i = 0; i < n; ++i) {
                const RobotTrajectory &t = p.trajectories[static_cast<size_t>(i)];
                QVERIFY((t.positionAt(0) - r.positions[static_cast<size_t>(i)]).norm() < 1e-12);
                QVERIFY((t.positionAt(p.timeToFormation) - f.targets[static_cast<size_t>(i)]).norm() < 1e-9);
                Eigen::Vector2d previousV = Eigen::Vector2d::Zero();
                for (double s = 0; s < t.endTime(); s += dt) {
                    const Eigen::Vector2d v = (t.positionAt(s + dt) - t.positionAt(s)) / dt;
                    QVERIFY(v.norm() <= limits.maxSpeed + 1e-6);
                    QVERIFY((v - previousV).norm() / dt <= limits.maxAcceleration * 1.01 + 1e-6);
                    previousV = v;
                }
            }
        }
        QCOMPARE(planned, 24);
    }

    void badInput()
    {
        FormationTrajectoryPlanner planner;
        QVERIFY(!planner.plan({{0, 0}, {0.1, 0}}, {{0, 1}, {1, 1}}).error.empty());   // starts too close
        QVERIFY(!planner.plan({{0, 0}, {1, 0}}, {{0, 1}, {0.05, 1}}).error.empty());  // targets too close
        QVERIFY(!planner.plan({{0, 0}}, {}).error.empty());
    }

    void virtualStructureKeepsSlots()
    {
        const Points2 targets{{0, 0}, {1, 0}, {2, 0}};
        VirtualStructure s = VirtualStructure::fromTargets(targets);
        s.setMotion({0.5, 0}, M_PI / 2); // 0.5 m/s along x, quarter turn per second
        const Points2 at1 = s.targetsAt(1.0);
        // Centre (1, 0) → (1.5, 0); slots (−1, 0), (0, 0), (1, 0) rotated by 90°: (0, −1), (0, 0), (0, 1).
        QVERIFY((at1[0] - Eigen::Vector2d(1.5, -1)).norm() < 1e-12);
        QVERIFY((at1[1] - Eigen::Vector2d(1.5, 0)).norm() < 1e-12);
        QVERIFY((at1[2] - Eigen::Vector2d(1.5, 1)).norm() < 1e-12);
        // Shape preserved at every time; velocities match finite differences.
        for (double t = 0; t < 3; t += 0.37) {
            const Points2 p = s.targetsAt(t);
            QVERIFY(std::abs((p[0] - p[2]).norm() - 2.0) < 1e-12);
            const Points2 v = s.velocitiesAt(t), later = s.targetsAt(t + 1e-6);
            for (size_t i = 0; i < 3; ++i)
                QVERIFY(((later[i] - p[i]) / 1e-6 - v[i]).norm() < 1e-4);
        }
    }
};

QTEST_APPLESS_MAIN(TestFormationPlanner)
#include "tst_formationplanner.moc"
