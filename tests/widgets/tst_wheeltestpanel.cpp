// The wheel test panel's flow on the built-in simulator (firmware in the
// loop, virtual time, offscreen): refused without the lifted confirmation,
// progress and a live plot while the chunks arrive, the fit at once and into
// the design panel, the CSV record with its header, gains sent with the
// firmware's and the station's verdicts side by side, and the closed-loop
// verification against the prediction.
#include "loop/Engine.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/controller/WheelTestPanel.h"
#include "widgets/plots/PlotBase.h"

#include <QFile>
#include <QProgressBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ssl;
using namespace ssl::widgets;

namespace {
// The operating point of tst_wheeltest's verification (loop/tst_wheeltest).
constexpr double kMotorTau_s = 0.070;
constexpr double kMotorGain_HzPerV = 38.0; // K = 0.02 × 38 = 0.76 Hz per duty step
const RobotId kRobot{Team::Blue, 1};
} // namespace

class TestWheelTestPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void flow()
    {
        const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-testbed"));
        QVERIFY(load.scenario);
        sim::Scenario scenario = *load.scenario;
        scenario.wheelMotorTau_s = kMotorTau_s;
        scenario.wheelMotorGain_HzPerV = kMotorGain_HzPerV;
        auto session = std::make_shared<sim::SimulationSession>(scenario);
        loop::Engine engine;
        engine.useSimulation(session);
        engine.runFor(0.2);

        QTemporaryDir dir;
        ControllerDesignPanel design;
        WheelTestPanel panel(&design);
        panel.resize(700, 900);
        panel.setRecordFolder(dir.path());
        connect(&panel, &WheelTestPanel::wheelRequest, &engine, &loop::Engine::wheelTest);
        connect(&engine, &loop::Engine::wheelTestChanged, &panel, &WheelTestPanel::setReport);
        panel.setRobots(engine.radio().reporting());
        panel.setTest(kRobot, 2, 300, 400);
        const auto runUntil = [&](const std::function<bool()> &done) {
            for (int i = 0; i < 500 && !done(); ++i)
                engine.runFor(0.01);
        };

        // Not lifted: nothing is sent.
        QString asked;
        panel.setConfirm([&](const QString &q) {
            asked = q;
            return false;
        });
        panel.runStepTest();
        QVERIFY(asked.contains("blue1"));
        QVERIFY(panel.statusText().contains("lifted"));
        QCOMPARE(engine.wheelTests().report().step.state, loop::WheelStepStatus::State::Idle);

        // Lifted: progress and the plot fill as the chunks arrive.
        panel.setConfirm([](const QString &) { return true; });
        panel.runStepTest();
        engine.runFor(0.15);
        QVERIFY(panel.progress()->value() > 0 && panel.progress()->value() < 100);
        const int partial = panel.plot()->curveSamples("measured").size();
        QVERIFY(partial > 0 && partial < 400);
        runUntil([&] { return engine.wheelTests().report().step.finished(); });
        QCOMPARE(panel.progress()->value(), 100);
        QCOMPARE(panel.plot()->curveSamples("measured").size(), 400);
        QVERIFY(panel.plot()->hasCurve("fit"));
        QVERIFY2(panel.fitText().contains("K = 0.76"), qPrintable(panel.fitText()));

        // The record next to the motor configuration, with its header.
        QVERIFY(QFile::exists(panel.lastCsvPath()));
        QFile csv(panel.lastCsvPath());
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QByteArray text = csv.readAll();
        QVERIFY(text.contains("# robot: blue1"));
        QVERIFY(text.contains("# wheel: 2"));
        QVERIFY(text.contains("# duty_steps: 300"));
        QVERIFY(text.contains("# date: "));
        QVERIFY(text.contains("# firmware: protocol version 1"));
        QVERIFY(text.contains("t_s,hall_hz"));

        // Use fit as plant: the design panel gets the motor (K_act 0.02 kept).
        panel.useFitAsPlant();
        QVERIFY(std::abs(design.config().motorTau_s / kMotorTau_s - 1.0) < 0.05);
        QVERIFY(std::abs(design.config().motorGain_HzPerV / kMotorGain_HzPerV - 1.0) < 0.05);

        // Gains by hand from the fit (crossover 1/(50 ms), PI zero at 2/τ; eq. 3.45).
        const double kp = kMotorTau_s / (0.76 * 0.05);
        design.setMode(ControllerDesignPanel::Mode::IncrementalPd);
        design.setGains(2.0 * kp / kMotorTau_s * 0.002, kp * 0.002);
        panel.sendToRobot();
        runUntil([&] { return engine.wheelTests().report().gains && engine.wheelTests().report().gains->finished(); });
        QTableWidget *v = panel.verdicts();
        QCOMPARE(v->rowCount(), 1);
        QCOMPARE(v->item(0, 0)->text(), QString("blue1"));
        QCOMPARE(v->item(0, 1)->text(), QString("accepted"));
        QCOMPARE(v->item(0, 2)->text(), QString("stable"));
        QCOMPARE(v->item(0, 3)->text(), QString::number(engine.wheelTests().report().gains->robots[0].sequence));

        // Verification step over the prediction, from rest: a turning wheel is refused.
        panel.setVerifySetpoint(300.0);
        const auto wheel2 = [&] { return engine.radio().page(kRobot)->telemetry->report.wheelSpeedDeciHz[2]; };
        if (wheel2() != 0) {
            panel.runVerification();
            QVERIFY2(panel.statusText().contains("still turns"), qPrintable(panel.statusText()));
        }
        runUntil([&] { return wheel2() == 0; });
        panel.runVerification();
        runUntil([&] { return engine.wheelTests().report().step.finished(); });
        QVERIFY(panel.plot()->hasCurve("predicted (design, as measured)"));
        QTableWidget *t = panel.verification();
        for (int r = 0; r < 3; ++r)
            QVERIFY(t->item(r, 0) && t->item(r, 1));
        const double measuredOvershoot = t->item(1, 0)->text().section(' ', 0, 0).toDouble();
        const double predictedOvershoot = t->item(1, 1)->text().section(' ', 0, 0).toDouble();
        // The measured column is the record's own overshoot (10 % … past the setpoint).
        const lti::TimeSeries &rec = engine.wheelTests().report().step.samples;
        const double peak = *std::max_element(rec.value.begin(), rec.value.end());
        QVERIFY(std::abs(measuredOvershoot - (peak - 300.0) / 300.0 * 100.0) < 0.01);
        // Close to the prediction (the tight check, 2 points from a start at rest,
        // is loop/tst_wheeltest; here the wheel has just coasted down).
        QVERIFY2(std::abs(measuredOvershoot - predictedOvershoot) <= 5.0,
                 qPrintable(QString("%1 vs %2").arg(measuredOvershoot).arg(predictedOvershoot)));
        panel.grab().save(QDir::temp().filePath("wheeltestpanel.png"));

        // Outside the region: both sides say no, side by side.
        design.setGains(0.1, 0.5); // far outside both: the thesis plant (robot) and the fitted one (station)
        panel.sendToAll();
        runUntil([&] { return engine.wheelTests().report().gains && engine.wheelTests().report().gains->finished(); });
        QCOMPARE(v->rowCount(), 2);
        for (int r = 0; r < 2; ++r) {
            QCOMPARE(v->item(r, 1)->text(), QString("rejected"));
            QCOMPARE(v->item(r, 2)->text(), QString("unstable"));
        }
    }
};

QTEST_MAIN(TestWheelTestPanel)
#include "tst_wheeltestpanel.moc"
