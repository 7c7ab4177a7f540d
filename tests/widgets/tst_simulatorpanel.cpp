// The simulator dock's panel against the built-in simulator: each change the
// panel asks for is handed to a SimulationSession as the engine thread does
// (EngineController::setSimRealism → SimulationSession::setRealism), and the
// effect is measured in what the simulation then produces over virtual
// frames — expected numbers from the knobs' meaning (a ball rolling at v
// stops after v²/2a; a miss rate p leaves 1 − p of the detections), not
// from the code.
#include "widgets/sim/SimulatorPanel.h"

#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <stdexcept>

using namespace ssl;
using namespace ssl::widgets;
using Knob = SimulatorPanel::Knob;

namespace {
sim::Scenario testbed()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    return *load.scenario;
}

// The panel wired to a session the way the window wires it to the engine.
struct Rig
{
    sim::SimulationSession session;
    SimulatorPanel panel;
    explicit Rig(const sim::Scenario &s)
        : session(s)
    {
        panel.accept(session.realism());
        QObject::connect(&panel, &SimulatorPanel::realismRequested, &panel, [this](const sim::SimRealism &r) {
            try {
                session.setRealism(r);
                panel.accept(session.realism());
            } catch (const std::invalid_argument &e) {
                panel.refuse(QString::fromUtf8(e.what()));
            }
        });
    }
    // Types a value into a knob's spin box as an operator does (Enter commits it).
    void type(Knob knob, double value)
    {
        QDoubleSpinBox *s = panel.spinBox(knob);
        s->selectAll();
        QTest::keyClicks(s, QString::number(value));
        QTest::keyClick(s, Qt::Key_Enter);
    }
};
} // namespace

class TestSimulatorPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { qRegisterMetaType<sim::SimRealism>("ssl::sim::SimRealism"); }

    void showsTheKnobsWithUnitsAndDefaults()
    {
        SimulatorPanel p;
        QCOMPARE(p.spinBox(Knob::VisionDelay)->suffix(), QStringLiteral(" ms"));
        QCOMPARE(p.spinBox(Knob::BallRolling)->suffix(), QStringLiteral(" m/s²"));
        QCOMPARE(p.spinBox(Knob::BallSliding)->value(), 3.0); // README: 3 m/s²
        QCOMPARE(p.spinBox(Knob::BallRolling)->value(), 0.5);
        QCOMPARE(p.spinBox(Knob::PositionNoise)->value(), 2.0);
        QCOMPARE(p.spinBox(Knob::WallBounce)->value(), 0.6);
        QVERIFY(p.dribblerUnlimitedBox()->isChecked());
        QStringList defaults;
        for (QLabel *l : p.findChildren<QLabel *>())
            if (l->text().startsWith(QStringLiteral("default")))
                defaults << l->text();
        QVERIFY(defaults.contains(QStringLiteral("default 0.5 m/s²")));
        QVERIFY(defaults.contains(QStringLiteral("default 300 mm")));
        QVERIFY(defaults.contains(QStringLiteral("default glued")));
    }

    void rollingDecelerationReachesTheBall()
    {
        // Rolling at 1.5 m/s: 1.5² / (2 · 1) = 1.125 m at 1 m/s² (2.25 m at the default 0.5).
        sim::Scenario s = testbed();
        s.robots.clear();
        Rig rig(s);
        rig.type(Knob::BallRolling, 1.0);
        QCOMPARE(rig.session.world().ball().params().rollingDeceleration_mps2, 1.0);
        rig.session.placeBall({-2.0, 1.0}, {1.5, 0.0});
        rig.session.advance(3.0);
        double last = 0.0;
        for (const DetectionFrame &f : rig.session.takeDetections())
            if (!f.balls.empty())
                last = f.balls.front().position_m.x();
        qInfo("rolling 1 m/s² from the dock: the 1.5 m/s ball stopped after %.4f m", last + 2.0);
        QVERIFY2(std::abs(last - (-2.0 + 1.125)) < 0.01, qPrintable(QString::number(last)));
    }

    void missRateReachesTheDetections()
    {
        // 0.4 miss rate: blue 0 in 0.6 of 600 frames (σ = 12 frames).
        Rig rig(testbed());
        rig.type(Knob::MissRate, 0.4);
        rig.session.advance(10.0);
        int frames = 0, seen = 0;
        for (const DetectionFrame &f : rig.session.takeDetections()) {
            ++frames;
            for (const RobotDetection &d : f.robots)
                seen += d.robot == RobotId{Team::Blue, 0} ? 1 : 0;
        }
        QVERIFY(std::abs(frames - 600) <= 1);
        qInfo("miss rate 0.4 from the dock: blue 0 in %d of %d frames", seen, frames);
        QVERIFY2(std::abs(seen - 360) < 45, qPrintable(QString::number(seen)));
        // Back to 0 from the dock: every frame has it again.
        rig.type(Knob::MissRate, 0.0);
        rig.session.advance(1.0);
        seen = 0;
        frames = 0;
        for (const DetectionFrame &f : rig.session.takeDetections()) {
            ++frames;
            seen += static_cast<int>(f.robots.size());
        }
        QCOMPARE(seen, 2 * frames);
    }

    void commandDelayReachesTheRobots()
    {
        // 200 ms blue command delay: a 1 m/s command leaves blue 0 still for 0.2 s.
        Rig rig(testbed());
        rig.type(Knob::BlueDelay, 200.0);
        QCOMPARE(rig.session.realism().blueLink.delay_s, 0.2);
        RobotCommand c = RobotCommand::stop({Team::Blue, 0});
        c.vx_mps = 1.0;
        double firstMove = -1.0;
        const Eigen::Vector2d start = rig.session.truth().robots[0].position_m;
        for (int i = 0; i < 60 && firstMove < 0.0; ++i) {
            rig.session.sendCommands({c});
            for (int k = 0; k < 10 && firstMove < 0.0; ++k) {
                rig.session.advance(0.001);
                if ((rig.session.truth().robots[0].position_m - start).norm() > 0.001)
                    firstMove = rig.session.time();
            }
        }
        // Radio 4 ± 1 ms, wheels start within a few ms: moving 1 mm takes ~30 ms more.
        qInfo("blue delay 200 ms from the dock: blue 0 first moved 1 mm at %.3f s", firstMove);
        QVERIFY2(firstMove > 0.2 && firstMove < 0.3, qPrintable(QString::number(firstMove)));
    }

    void badValuesAreRefusedAndTheLastGoodStays()
    {
        Rig rig(testbed());
        rig.panel.cameraNoiseEdit()->setText(QStringLiteral("1.5, 4"));
        Q_EMIT rig.panel.cameraNoiseEdit()->editingFinished();
        QCOMPARE(rig.session.realism().visionRealism.cameraNoise_m, (std::vector<double>{0.0015, 0.004}));
        QVERIFY(rig.panel.messageLabel()->isHidden());
        // Not numbers: the panel says so, nothing reaches the simulation.
        rig.panel.cameraNoiseEdit()->setText(QStringLiteral("2, x"));
        Q_EMIT rig.panel.cameraNoiseEdit()->editingFinished();
        QVERIFY(!rig.panel.messageLabel()->isHidden());
        QVERIFY(rig.panel.messageLabel()->text().contains(QStringLiteral("per camera")));
        QCOMPARE(rig.panel.cameraNoiseEdit()->text(), QStringLiteral("1.5, 4"));
        // A value the engine refuses (negative σ): its message, the last good values back.
        rig.panel.cameraNoiseEdit()->setText(QStringLiteral("2, -3"));
        Q_EMIT rig.panel.cameraNoiseEdit()->editingFinished();
        QVERIFY(rig.panel.messageLabel()->text().contains(QStringLiteral("camera noise -3 mm")));
        QCOMPARE(rig.session.realism().visionRealism.cameraNoise_m, (std::vector<double>{0.0015, 0.004}));
        QCOMPARE(rig.panel.cameraNoiseEdit()->text(), QStringLiteral("1.5, 4"));
        // A good change clears the message.
        rig.type(Knob::FalseBalls, 5.0);
        QVERIFY(rig.panel.messageLabel()->isHidden());
        QCOMPARE(rig.session.realism().visionRealism.falseBallRate_hz, 5.0);
    }

    void externalSimulatorDisablesTheKnobs()
    {
        SimulatorPanel p;
        QSignalSpy asked(&p, &SimulatorPanel::realismRequested);
        p.setTarget(SimulatorPanel::Target::External, QStringLiteral("grsim:127.0.0.1:20011"));
        for (Knob k : {Knob::VisionDelay, Knob::BallSliding, Knob::BlueLoss, Knob::KickNoise}) {
            QVERIFY(!p.spinBox(k)->isEnabled());
            QVERIFY(p.spinBox(k)->toolTip().contains(QStringLiteral("Only the built-in simulator")));
            QVERIFY(p.spinBox(k)->toolTip().contains(QStringLiteral("grsim:127.0.0.1:20011")));
        }
        QVERIFY(!p.cameraNoiseEdit()->isEnabled());
        QVERIFY(!p.camerasBox()->isEnabled());
        QVERIFY(p.targetLabel()->text().contains(QStringLiteral("External")));
        p.spinBox(Knob::MissRate)->setValue(0.5); // programmatic: still nothing is asked
        QCOMPARE(asked.count(), 0);
        // Back on the built-in simulator: enabled, the knob's own tooltip back.
        p.setTarget(SimulatorPanel::Target::BuiltIn);
        QVERIFY(p.spinBox(Knob::VisionDelay)->isEnabled());
        QVERIFY(p.spinBox(Knob::VisionDelay)->toolTip().contains(QStringLiteral("Capture")));
        QVERIFY(!p.spinBox(Knob::DribblerStrength)->isEnabled()); // glued
        p.dribblerUnlimitedBox()->setChecked(false);
        QVERIFY(p.spinBox(Knob::DribblerStrength)->isEnabled());
        QCOMPARE(asked.count(), 1);
        QVERIFY(std::isfinite(asked.last().at(0).value<sim::SimRealism>().dribblerMaxAcceleration_mps2));
    }
};

QTEST_MAIN(TestSimulatorPanel)
#include "tst_simulatorpanel.moc"
