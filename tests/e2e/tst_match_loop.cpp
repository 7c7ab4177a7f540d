// The whole loop on the simulator's rendered camera frames: synthetic
// cameras (lighting gradient, sensor noise, lens distortion) → vision →
// tracker → go-to-point → simulated radio → the robots' firmware. Fixed
// seeds, virtual time.
#include "loop/Engine.h"
#include "loop/SimulatedVisionSource.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "vision/ThresholdsFile.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::loop;

namespace {

sim::Scenario testbed()
{
    const auto load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    return *load.scenario;
}

const sim::RobotTruth *truthOf(const sim::WorldTruth &w, RobotId id)
{
    for (const auto &r : w.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}
} // namespace

class TestMatchLoop : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void twoRobotsReachTheirGoalsThroughCamerasAndVision()
    {
        sim::SimulationSession::Options o;
        o.output = sim::SimulationSession::Output::CameraFrames;
        o.camera.realism.lightingGradient = sim::RealismKnob::on();
        o.camera.realism.sensorNoise = sim::RealismKnob::on();
        o.camera.realism.seed = 3;
        auto session = std::make_shared<sim::SimulationSession>(testbed(), o);
        const auto thresholds = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath());
        QVERIFY2(thresholds.thresholds, qPrintable(thresholds.error));
        auto vision = std::make_shared<SimulatedVisionSource>(session, *thresholds.thresholds);
        Engine engine;
        engine.useSimulation(session);
        engine.setSource(vision);
        engine.runFor(0.2);
        const RobotId a{Team::Blue, 0}, b{Team::Blue, 1};
        QVERIFY(engine.snapshot() && engine.snapshot()->robot(a) && engine.snapshot()->robot(a)->tracked);
        engine.setIntent(GoToIntent{a, {{1.0, -1.0}, 0.5 * kPi}});
        engine.setIntent(GoToIntent{b, {{0.5, 1.2}, std::nullopt}});
        engine.runFor(4.0);
        const auto t = session->truth();
        const auto *ra = truthOf(t, a);
        const auto *rb = truthOf(t, b);
        qInfo("a (%.4f, %.4f) %.2f°, b (%.4f, %.4f) %.2f°; vision %.0f us per frame pair", ra->position_m.x(),
              ra->position_m.y(), ra->orientation_rad * 180 / kPi, rb->position_m.x(), rb->position_m.y(),
              rb->orientation_rad * 180 / kPi, vision->lastVisionTime_us());
        QVERIFY((ra->position_m - Eigen::Vector2d(1.0, -1.0)).norm() < 0.02);
        QVERIFY(std::abs(std::remainder(ra->orientation_rad - 0.5 * kPi, 2 * kPi)) < 2.0 * kPi / 180);
        QVERIFY((rb->position_m - Eigen::Vector2d(0.5, 1.2)).norm() < 0.02);
        QVERIFY(std::abs(std::remainder(rb->orientation_rad, 2 * kPi)) < 2.0 * kPi / 180);
        // Both cameras contribute, and the robots are at rest.
        const auto snap = engine.snapshot();
        QVERIFY(snap->robot(a)->arrived && snap->robot(b)->arrived);
        const Eigen::Vector2d pa = ra->position_m;
        engine.runFor(0.5);
        QVERIFY((truthOf(session->truth(), a)->position_m - pa).norm() < 0.005);
        QVERIFY(!vision->snapshot(0, 0.5).image.empty());
        QCOMPARE(vision->snapshot(0, 0.5).image.type(), CV_8UC3);
    }
};

QTEST_GUILESS_MAIN(TestMatchLoop)
#include "tst_match_loop.moc"
