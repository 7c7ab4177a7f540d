// The wheel workflow of thesis ch. 3 on the built-in simulator, the robots'
// real firmware in the loop, virtual time: a step test identifies a motor
// whose constants are not the thesis's, gains designed from that fit are
// loaded and verified with a closed-loop step against H(z), gains outside the
// stability region are refused by the robot and by the station's own Jury
// check, lost chunks are asked for again, HALT stops the wheel mid-test.
#include "loop/Engine.h"
#include "lti/ClosedLoopVerification.h"
#include "lti/ControllerDesign.h"
#include "loop/RobotWheelConfigFile.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::loop;

namespace {

// A motor unlike the thesis's (45 Hz/V, 46.5 ms): K_m = 38 Hz/V, τ_m = 70 ms.
constexpr double kMotorGain_HzPerV = 38.0;
constexpr double kMotorTau_s = 0.070;
constexpr double kActuatorGain_VPerStep = 0.02; // 12 V / 600 steps (eq. 3.19)
// duty → Hall Hz: K = K_act K_m = 0.76 Hz per duty step.
constexpr double kPlantGain_HzPerStep = kActuatorGain_VPerStep * kMotorGain_HzPerV;
constexpr double kTs_s = 0.002;
const RobotId kRobot{Team::Blue, 0};

sim::Scenario scenario()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    sim::Scenario s = *load.scenario;
    s.wheelMotorTau_s = kMotorTau_s;
    s.wheelMotorGain_HzPerV = kMotorGain_HzPerV;
    return s;
}

struct Rig
{
    std::shared_ptr<sim::SimulationSession> session = std::make_shared<sim::SimulationSession>(scenario());
    Engine engine;
    Rig()
    {
        engine.useSimulation(session);
        engine.runFor(0.2); // the robots report
    }
    const WheelTestReport &report() const { return engine.wheelTests().report(); }
    // Runs until the step test is over (bounded: 5 s of simulated time).
    void runStep()
    {
        for (int i = 0; i < 500 && !report().step.finished(); ++i)
            engine.runFor(0.01);
    }
    void runGains()
    {
        for (int i = 0; i < 200 && !(report().gains && report().gains->finished()); ++i)
            engine.runFor(0.01);
    }
    fw::HostRobot &firmware() { return session->world().robot(kRobot)->firmware(); }
};

WheelStepRequest openLoop(int wheel, int duty, double duration_s)
{
    WheelStepRequest r;
    r.robot = kRobot;
    r.wheel = wheel;
    r.dutySteps = duty;
    r.duration_s = duration_s;
    r.robotLifted = true;
    return r;
}

// The fitted plant as a design configuration, as "Use fit as plant" makes it.
lti::WheelMotorConfig designFrom(const lti::FopdtModel &f, double kpDis, double kdDis)
{
    lti::WheelMotorConfig c;
    c.motorGain_HzPerV = f.gain / c.actuatorGain_VPerStep;
    c.motorTau_s = f.tau_s;
    c.responseDelay_s = f.delay_s;
    c.kpDis = kpDis;
    c.kdDis = kdDis;
    return c;
}

} // namespace

class TestWheelTest : public QObject
{
    Q_OBJECT

    // The fit of the first test, for the design tests.
    std::optional<lti::FopdtModel> m_fit;

private Q_SLOTS:
    void stepTestRecoversTheMotor()
    {
        Rig rig;
        rig.engine.wheelTest(openLoop(2, 300, 0.5));
        QVERIFY2(rig.report().refusal.isEmpty(), qPrintable(rig.report().refusal));
        QCOMPARE(rig.report().step.state, WheelStepStatus::State::Running);
        rig.engine.runFor(0.1);
        // the wheel runs at the duty, the others rest; progress grows as chunks arrive
        QCOMPARE(rig.firmware().drive().commandedDuty(2), int16_t(300));
        QCOMPARE(rig.firmware().drive().commandedDuty(0), int16_t(0));
        QVERIFY(rig.report().step.receivedSamples > 0);
        QVERIFY(rig.report().step.receivedSamples < 500);
        rig.runStep();
        const WheelStepStatus &s = rig.report().step;
        QCOMPARE(s.state, WheelStepStatus::State::Done);
        QCOMPARE(s.samples.size(), size_t(500));
        QCOMPARE(s.resendRequests, 0);
        QVERIFY(s.fit && s.fit->model);
        const lti::FopdtModel &f = *s.fit->model;
        qInfo("fit K = %.4f Hz/step (true %.4f), tau = %.1f ms (true %.1f), delay = %.1f ms, rmse %.2f Hz", f.gain,
              kPlantGain_HzPerStep, f.tau_s * 1e3, kMotorTau_s * 1e3, f.delay_s * 1e3, f.rmse);
        QVERIFY(std::abs(f.gain / kPlantGain_HzPerStep - 1.0) < 0.05);
        QVERIFY(std::abs(f.tau_s / kMotorTau_s - 1.0) < 0.05);
        QVERIFY(s.fit63 && s.fit63->model);
        // after the test the wheel is at rest again and the robot back on the ground
        QCOMPARE(rig.firmware().drive().commandedDuty(2), int16_t(0));
        QVERIFY(!rig.session->world().robot(kRobot)->lifted());
        m_fit = f;
    }

    void designedGainsAreAcceptedAndVerified()
    {
        QVERIFY(m_fit);
        // Design by hand: Kp for a loop crossover of 1/(50 ms) (Kp K / τ),
        // the PI zero at twice the fitted motor pole (Ki/Kp = 2/τ); the
        // firmware's gains are Kd_dis = Kp Ts, Kp_dis = Ki Ts (eq. 3.45).
        constexpr double kTauClosed_s = 0.05;
        constexpr double kZeroFactor = 2.0;
        const double kp = m_fit->tau_s / (m_fit->gain * kTauClosed_s);
        const double kdDis = kp * kTs_s;
        const double kpDis = kZeroFactor * kp / m_fit->tau_s * kTs_s;
        const lti::WheelMotorConfig design = designFrom(*m_fit, kpDis, kdDis);
        lti::ControllerDesignOptions o;
        o.includeDelay = true;
        QVERIFY(lti::ControllerDesign::analyse(design, o).discrete.stable); // the station's Jury check

        Rig rig;
        WheelGainsRequest g;
        g.robots = {kRobot};
        g.kpDis = kpDis;
        g.kdDis = kdDis;
        rig.engine.wheelTest(g);
        rig.runGains();
        QVERIFY(rig.report().gains);
        const GainsVerdict &v = rig.report().gains->robots.at(0);
        QCOMPARE(v.state, GainsVerdict::State::Accepted);
        QCOMPARE(v.reportedSequence, v.sequence);
        QVERIFY(std::abs(double(rig.firmware().firmware().gains().kdDis) - kdDis) < 1e-6);

        constexpr double kSetpoint_hz = 300.0; // the duty reaches the clamp: the prediction has it too
        WheelStepRequest r = openLoop(1, 0, 0.3);
        r.setpoint_hz = kSetpoint_hz;
        rig.engine.wheelTest(r);
        rig.runStep();
        const WheelStepStatus &s = rig.report().step;
        QCOMPARE(s.state, WheelStepStatus::State::Done);
        QVERIFY(!s.fit); // closed loop: nothing to identify
        const lti::ClosedLoopVerification cmp = lti::verifyClosedLoopStep(s.samples, design, kSetpoint_hz, true);
        qInfo("overshoot %.2f %% (predicted %.2f), settling %.1f ms (predicted %.1f), rise %.1f ms (predicted %.1f)",
              cmp.measuredMetrics.overshoot_pct, cmp.predictedMetrics.overshoot_pct,
              cmp.measuredMetrics.settlingTime_s * 1e3, cmp.predictedMetrics.settlingTime_s * 1e3,
              cmp.measuredMetrics.riseTime_s * 1e3, cmp.predictedMetrics.riseTime_s * 1e3);
        QVERIFY(std::abs(cmp.overshootDifference_pts) <= 2.0);
        QVERIFY(std::abs(cmp.settlingRatio - 1.0) <= 0.10);
        // no steady-state error (the PI's integrator)
        QVERIFY(std::abs(s.samples.value.back() - kSetpoint_hz) < 0.02 * kSetpoint_hz);
    }

    void gainsOutsideTheRegionAreRefusedByBoth()
    {
        // Kd_dis = 0.2 > 0.10889 − 0.001 Kp_dis (eq. 3.46, the robot's check) …
        constexpr double kpDis = 0.1, kdDis = 0.2;
        lti::WheelMotorConfig thesis;
        thesis.kpDis = kpDis;
        thesis.kdDis = kdDis;
        QVERIFY(!lti::ControllerDesign::analyse(thesis).discrete.stable); // … and the station's Jury table
        Rig rig;
        WheelGainsRequest g; // all robots that report
        g.kpDis = kpDis;
        g.kdDis = kdDis;
        rig.engine.wheelTest(g);
        rig.runGains();
        QCOMPARE(rig.report().gains->robots.size(), size_t(2));
        for (const GainsVerdict &v : rig.report().gains->robots) {
            QCOMPARE(v.state, GainsVerdict::State::Rejected);
            QCOMPARE(v.reportedSequence, uint16_t(0)); // still the boot gains
        }
        QCOMPARE(rig.firmware().firmware().gains().kdDis, 0.004f);
    }

    void lostChunksAreAskedForAgain()
    {
        Rig rig;
        sim::RadioLinkParams lossy = rig.session->world().radio().params();
        lossy.lossProbability = 0.25; // both ways: requests, chunks and reports
        rig.session->world().setRadioParams(lossy);
        rig.engine.wheelTest(openLoop(3, 300, 0.5));
        rig.runStep();
        const WheelStepStatus &s = rig.report().step;
        QCOMPARE(s.state, WheelStepStatus::State::Done);
        QVERIFY(s.resendRequests + s.requestRepeats > 0);
        QCOMPARE(s.samples.size(), size_t(500));
        // every sample in place: the index is the time
        for (size_t i = 0; i < s.samples.size(); ++i)
            QCOMPARE(s.samples.t[i], double(i) * 1e-3);
        QVERIFY(s.fit && s.fit->model);
        QVERIFY(std::abs(s.fit->model->gain / kPlantGain_HzPerStep - 1.0) < 0.05);
    }

    void haltMidTestStopsTheWheel()
    {
        Rig rig;
        rig.engine.wheelTest(openLoop(0, -400, 1.0));
        rig.engine.runFor(0.2);
        QCOMPARE(rig.firmware().drive().commandedDuty(0), int16_t(-400));
        rig.engine.setIntent(HaltIntent{});
        QCOMPARE(rig.report().step.state, WheelStepStatus::State::Aborted);
        rig.engine.runFor(0.02); // the halt crosses the radio (4 ± 1 ms)
        QCOMPARE(rig.firmware().drive().commandedDuty(0), int16_t(0));
        QVERIFY(!rig.firmware().firmware().stepTest().active());
        // halted: no new test until the game resumes
        rig.engine.wheelTest(openLoop(0, 300, 0.1));
        QVERIFY(rig.report().refusal.contains(QLatin1String("halted")));
    }

    void operatorAbortStopsTheWheel()
    {
        Rig rig;
        rig.engine.wheelTest(openLoop(1, 250, 1.0));
        rig.engine.runFor(0.1);
        rig.engine.wheelTest(WheelTestAbort{});
        rig.engine.runFor(0.02);
        QCOMPARE(rig.report().step.state, WheelStepStatus::State::Aborted);
        QCOMPARE(rig.firmware().drive().commandedDuty(1), int16_t(0));
    }

    // One file per robot: stored gains go to a robot that reports others
    // (here: the boot gains, sequence 0); accepted gains are written back.
    void perRobotFilesAreSentAndKept()
    {
        QTemporaryDir dir;
        RobotWheelConfig c;
        c.robot = kRobot;
        c.plantGain_HzPerStep = 0.76;
        c.plantTau_s = 0.07;
        c.plantDelay_s = 0.0;
        c.kpDis = 0.1;
        c.kdDis = 0.002;
        c.gainsSequence = 500;
        QVERIFY(RobotWheelConfigFile::save(c, dir.filePath("blue0.json")).isEmpty());
        QFile bad(dir.filePath("blue1.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "ssl-station robot wheel", "version": 1, "robot": "blue1", "gains": {"kp_dis": 0.1}})");
        bad.close();

        Rig rig;
        QSignalSpy messages(&rig.engine, &Engine::message);
        rig.engine.setRobotConfigFolder(dir.path());
        QCOMPARE(messages.count(), 1); // blue1.json: gains.kd_dis missing
        QVERIFY2(messages.at(0).at(0).toString().contains("kd_dis"), qPrintable(messages.at(0).at(0).toString()));
        rig.engine.runFor(0.3);
        QCOMPARE(rig.firmware().firmware().gains().kpDis, 0.1f);
        QCOMPARE(rig.firmware().firmware().gains().kdDis, 0.002f);
        QCOMPARE(rig.engine.radio().page(kRobot)->telemetry->report.gainsSequence, uint16_t(500));

        WheelGainsRequest g;
        g.robots = {kRobot};
        g.kpDis = 0.15;
        g.kdDis = 0.003;
        rig.engine.wheelTest(g);
        rig.runGains();
        QCOMPARE(rig.report().gains->robots.at(0).state, GainsVerdict::State::Accepted);
        const RobotWheelConfigLoad back = RobotWheelConfigFile::load(dir.filePath("blue0.json"));
        QVERIFY2(back.config, qPrintable(back.error));
        QCOMPARE(back.config->kpDis, 0.15);
        QCOMPARE(back.config->gainsSequence, rig.report().gains->robots.at(0).sequence);
        QCOMPARE(*back.config->plantTau_s, 0.07); // the plant is kept
        // the station does not fight the new gains
        rig.engine.runFor(1.5);
        QCOMPARE(rig.firmware().firmware().gains().kpDis, 0.15f);
    }

    void badRequestsAreRefused_data()
    {
        QTest::addColumn<int>("wheel");
        QTest::addColumn<int>("duty");
        QTest::addColumn<double>("duration");
        QTest::addColumn<bool>("lifted");
        QTest::addColumn<int>("robotId");
        QTest::addColumn<QString>("why");
        QTest::newRow("wheel 4") << 4 << 300 << 0.3 << true << 0 << "wheel 4";
        QTest::newRow("duty 700") << 0 << 700 << 0.3 << true << 0 << "duty 700";
        QTest::newRow("duty 0") << 0 << 0 << 0.3 << true << 0 << "duty 0";
        QTest::newRow("2 s") << 0 << 300 << 2.0 << true << 0 << "duration";
        QTest::newRow("not lifted") << 0 << 300 << 0.3 << false << 0 << "lifted";
        QTest::newRow("silent robot") << 0 << 300 << 0.3 << true << 7 << "does not report";
    }
    void badRequestsAreRefused()
    {
        QFETCH(int, wheel);
        QFETCH(int, duty);
        QFETCH(double, duration);
        QFETCH(bool, lifted);
        QFETCH(int, robotId);
        QFETCH(QString, why);
        Rig rig;
        WheelStepRequest r = openLoop(wheel, duty, duration);
        r.robotLifted = lifted;
        r.robot = {Team::Blue, robotId};
        rig.engine.wheelTest(r);
        QVERIFY2(rig.report().refusal.contains(why), qPrintable(rig.report().refusal));
        QCOMPARE(rig.report().step.state, WheelStepStatus::State::Idle);
    }
};

QTEST_GUILESS_MAIN(TestWheelTest)
#include "tst_wheeltest.moc"
