// End to end in the simulator: the five robots of thesis Table 5.2 (running
// their firmware, commanded over the simulated radio at 60 Hz) follow the
// planned trajectories into the optimal_spaced line and circle, and never
// touch each other. The tracking controller here is a stand-in for the match
// loop's go-to-point: feed-forward velocity plus a proportional correction.
#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTrajectoryPlanner.h"
#include "net/StationRadioFrames.h"
#include "sim/ScenarioFile.h"
#include "sim/WorldSimulator.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::ai;

class TestFormationSimulation : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void fiveRobotsFormLineAndCircle_data()
    {
        QTest::addColumn<int>("shape");
        QTest::addColumn<bool>("crowded");
        QTest::newRow("Table 5.2, line") << static_cast<int>(FormationShape::Line) << false;
        QTest::newRow("Table 5.2, circle") << static_cast<int>(FormationShape::Circle) << false;
        // Crowded: 0.25 m apart (0.07 m between bodies), so paths cross and robots must wait.
        QTest::newRow("crowded, line") << static_cast<int>(FormationShape::Line) << true;
        QTest::newRow("crowded, circle") << static_cast<int>(FormationShape::Circle) << true;
    }

    void fiveRobotsFormLineAndCircle()
    {
        QFETCH(int, shape);
        QFETCH(bool, crowded);
        const Points2 crowd{{0, 0}, {0.25, 0.0}, {0.0, 0.25}, {0.25, 0.25}, {0.5, 0.1}};
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-table-5-2"));
        QVERIFY2(load.scenario, qPrintable(load.error));
        const sim::Scenario &s = *load.scenario;
        sim::WorldSimulatorConfig config;
        config.field = s.field;
        config.seed = s.seed;
        config.body = s.body;
        sim::WorldSimulator world(config);
        FormationRequest request;
        request.shape = static_cast<FormationShape>(shape);
        for (size_t i = 0; i < s.robots.size(); ++i) {
            const Eigen::Vector2d p = crowded ? crowd[i] : s.robots[i].position_m;
            world.addRobot(s.robots[i].id, p, 0.0);
            request.positions.push_back(p);
        }
        const FormationResult f = FormationSolver::solve(request, "optimal_spaced");
        QVERIFY(f.ok());
        FormationTrajectoryPlanner::Limits limits;
        limits.maxSpeed = 1.5;
        limits.maxAcceleration = 2.0;
        limits.margin = 0.02;
        const FormationPlan plan = FormationTrajectoryPlanner(limits).plan(request.positions, f.targets);
        QVERIFY2(plan.collisionFree, plan.error.c_str());

        constexpr double kPeriod = 1.0 / 60.0; // command rate, as from the camera loop
        constexpr double kGain = 4.0;          // 1/s, position correction
        double minDistance = 1e9;
        uint16_t seq = 0;
        const double end = plan.timeToFormation + 1.5;
        while (world.time() < end) {
            const double t = world.time();
            for (size_t i = 0; i < s.robots.size(); ++i) {
                const sim::SimRobot *robot = world.robot(s.robots[i].id);
                const Eigen::Vector2d p = robot->position();
                const RobotTrajectory &tr = plan.trajectories[i];
                // Look one period ahead: the command acts until the next one.
                const Eigen::Vector2d v = tr.velocityAt(t + kPeriod) + kGain * (tr.positionAt(t + kPeriod) - p);
                const double th = robot->orientation();
                const double vx = std::cos(th) * v.x() + std::sin(th) * v.y();
                const double vy = -std::sin(th) * v.x() + std::cos(th) * v.y();
                const auto frame = net::StationRadioFrames::transmitRequest(
                    net::StationRadioFrames::velocityCommand(s.robots[i].id, vx, vy, -3.0 * th, seq),
                    sim::WorldSimulator::moduleAddress(s.robots[i].id));
                world.stationTransmit(frame.data(), frame.size());
            }
            ++seq;
            const double until = t + kPeriod;
            while (world.time() < until - 1e-9) {
                world.step();
                for (size_t i = 0; i < s.robots.size(); ++i)
                    for (size_t j = i + 1; j < s.robots.size(); ++j)
                        minDistance = std::min(minDistance, (world.robot(s.robots[i].id)->position() -
                                                             world.robot(s.robots[j].id)->position()).norm());
            }
        }
        QCOMPARE(world.robotCollisions(), std::uint64_t(0));
        QVERIFY2(minDistance >= 2 * FormationRequest::kRobotRadius_m, qPrintable(QString::number(minDistance)));
        for (size_t i = 0; i < s.robots.size(); ++i) {
            const double error = (world.robot(s.robots[i].id)->position() - f.targets[i]).norm();
            QVERIFY2(error < 0.05, qPrintable(QString("robot %1 is %2 m from its target").arg(i + 1).arg(error)));
        }
    }
};

QTEST_GUILESS_MAIN(TestFormationSimulation)
#include "tst_formation_simulation.moc"
