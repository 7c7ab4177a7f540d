// The simulator behind the engine's ports: detections at the camera rate,
// commands over the simulated radio into the firmware, telemetry back,
// pacing and controls.
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::sim;

namespace {

Scenario testbed()
{
    const ScenarioLoad load = ScenarioFile::load(ScenarioFile::builtInPath("thesis-testbed"));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    return *load.scenario;
}

RobotCommand forward(RobotId id, double v)
{
    RobotCommand c;
    c.robot = id;
    c.vx_mps = v;
    return c;
}

} // namespace

class TestSimulationSession : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void detectionsAtTheFrameRateWithTheScenarioNoise()
    {
        Scenario s = testbed();
        s.vision.position_m = 0.002;
        SimulationSession session(s);
        session.advance(2.0);
        const auto frames = session.takeDetections();
        QCOMPARE(int(frames.size()), 120); // 60 Hz for 2 s
        for (size_t i = 0; i < frames.size(); ++i) {
            QVERIFY(std::abs(frames[i].captureTime_s - double(i) / 60.0) <= 0.001 + 1e-9); // on the 1 ms grid
            QCOMPARE(frames[i].robots.size(), size_t(2));
            QCOMPARE(frames[i].balls.size(), size_t(1));
        }
        // Robots at rest: the spread of the detections is the configured σ.
        double sum = 0.0, sumSq = 0.0;
        int n = 0;
        for (const auto &f : frames)
            for (const auto &r : f.robots) {
                const double e = r.position_m.x() - (-1.0);
                sum += e;
                sumSq += e * e;
                ++n;
            }
        const double sigma = std::sqrt(sumSq / n - (sum / n) * (sum / n));
        QVERIFY2(std::abs(sigma - 0.002) < 0.0004, qPrintable(QString::number(sigma)));
        QVERIFY(session.takeDetections().empty()); // taken once
    }

    void commandsDriveTheRobotsAndTelemetryComesBack()
    {
        SimulationSession session(testbed());
        const RobotId id{Team::Blue, 0};
        for (int k = 0; k < 100; ++k) { // 1 s at 100 Hz
            session.sendCommands({forward(id, 1.0)});
            session.advance(0.01);
        }
        const RobotTruth r = session.truth().robots[0];
        QVERIFY2(std::abs(r.velocity_mps.x() - 1.0) < 0.03, qPrintable(QString::number(r.velocity_mps.x())));
        QVERIFY(r.position_m.x() > -1.0 + 0.8);
        // The other robot got no command and stayed.
        QVERIFY(session.truth().robots[1].velocity_mps.norm() < 1e-6);
        const auto telemetry = session.takeTelemetry();
        QVERIFY(telemetry.size() > 50); // the firmware reports every 10 ms
        int fromRobot0 = 0;
        for (const auto &t : telemetry) {
            if (t.robot != id)
                continue;
            ++fromRobot0;
        }
        QVERIFY(fromRobot0 > 50);
        const RobotTelemetry &last = [&]() -> const RobotTelemetry & {
            for (auto it = telemetry.rbegin(); it != telemetry.rend(); ++it)
                if (it->robot == id)
                    return *it;
            return telemetry.back();
        }();
        QVERIFY(!last.failsafe());
        // Wheel 4 (23°) turns at cos 23° · 1 m/s: Hall Hz = v · pole pairs · gear / (2π r).
        const fw::RobotGeometry g;
        const double expectedHz = std::cos(23.0 * M_PI / 180.0) * g.polePairs * g.gearRatio / (2.0 * M_PI * g.wheelRadiusM);
        QVERIFY2(std::abs(last.report.wheelSpeedDeciHz[3] / 10.0 - expectedHz) < 0.03 * expectedHz,
                 qPrintable(QString::number(last.report.wheelSpeedDeciHz[3] / 10.0)));
        // Silence: the failsafe trips and the telemetry says so.
        session.advance(0.3);
        const auto later = session.takeTelemetry();
        QVERIFY(!later.empty());
        QVERIFY(later.back().failsafe());
    }

    void pacingPauseAndSpeed()
    {
        SimulationSession session(testbed());
        session.advanceWallClock(0.1);
        QVERIFY(std::abs(session.time() - 0.1) < 1e-9);
        session.pause();
        session.advanceWallClock(1.0);
        QVERIFY(std::abs(session.time() - 0.1) < 1e-9);
        session.step(); // single step while paused
        QVERIFY(std::abs(session.time() - 0.101) < 1e-9);
        session.resume();
        session.setSpeedFactor(4.0);
        // Many small wall-clock slices add up without drift.
        for (int i = 0; i < 1000; ++i)
            session.advanceWallClock(0.00025);
        QVERIFY2(std::abs(session.time() - 1.101) < 1e-9, qPrintable(QString::number(session.time(), 'g', 12)));
        QVERIFY_EXCEPTION_THROWN(session.setSpeedFactor(0.0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(session.setSpeedFactor(1000.0), std::invalid_argument);
    }

    void placeAndReset()
    {
        SimulationSession session(testbed());
        session.placeRobot({Team::Blue, 1}, {2.0, 1.0}, 1.0);
        session.placeBall({0.5, 0.5}, {1.0, 0.0});
        session.advance(0.1);
        QVERIFY(std::abs(session.truth().robots[1].position_m.x() - 2.0) < 1e-6);
        QVERIFY(session.truth().ball->position_m.x() > 0.55);
        session.reset();
        QCOMPARE(session.time(), 0.0);
        QCOMPARE(session.truth().robots[1].position_m.x(), -1.0);
        QCOMPARE(session.truth().ball->position_m.x(), 0.0);
    }

    void cameraFramesCarryTimeAndTruth()
    {
        SimulationSession::Options o;
        o.output = SimulationSession::Output::CameraFrames;
        o.rig.width_px = 780;
        o.rig.height_px = 580;
        SimulationSession session(testbed(), o);
        session.advance(0.05);
        const auto frames = session.takeCameraFrames();
        QCOMPARE(int(frames.size()), 2 * 3); // two cameras, frames at 0, 1/60, 2/60 s
        QVERIFY(session.takeDetections().empty());
        for (const auto &f : frames) {
            QCOMPARE(f.image.cols, 780);
            QCOMPARE(f.image.rows, 580);
        }
        QCOMPARE(frames[2].frameNumber, std::uint64_t(1));
        QVERIFY(std::abs(frames[2].captureTime_s - 1.0 / 60.0) <= 0.001 + 1e-9);
        // Both robots sit at x = −1 m: the thesis's left camera sees them.
        bool leftSeesBoth = false;
        for (const auto &f : frames) {
            int robots = 0;
            for (const auto &t : f.truth)
                robots += t.kind == ObjectTruth::Kind::Robot && std::abs(t.position_m.x() + 1.0) < 1e-9 ? 1 : 0;
            leftSeesBoth = leftSeesBoth || robots >= 2;
        }
        QVERIFY(leftSeesBoth);
    }

    void badOptionsAreRefused()
    {
        SimulationSession::Options o;
        o.frameRate_hz = 0.0;
        QVERIFY_EXCEPTION_THROWN(SimulationSession(testbed(), o), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(TestSimulationSession)
#include "tst_simulationsession.moc"
