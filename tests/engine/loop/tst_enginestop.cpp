// STOP on the simulator (virtual time, fixed seeds): robots keep 0.5 m
// between their bodies and the ball — centres at least 0.5 + 0.09 = 0.59 m,
// the engine aims for 0.64 m (5 cm margin) — at no more than 1.5 m/s; goals
// inside the circle end on it, paths go around it, the circle follows the
// ball, and after the restart the original goals are reached. Every case
// runs twice: with the planner (the ball's circle one of its obstacles, and
// while the ball rolls its predicted path inflated to the rule's distance) and
// with the thesis's go-to-point (the keep-out's steering round the circle).
#include "loop/Engine.h"
#include "net/RefereeState.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QtTest>

#include <cmath>

using namespace ssl;
using namespace ssl::loop;

namespace {

constexpr double kRuleDistance_m = 0.5 + 0.09; // ball to robot centre, SSL rules + robot radius
constexpr double kAim_m = 0.64;                // + the engine's 5 cm margin
constexpr double kStopSpeed_mps = 1.5;
constexpr double kSpeedSlack_mps = 0.05;       // the firmware's speed loop overshoots a little (as in tst_engine)

sim::Scenario testbed(const std::vector<sim::Scenario::Robot> &robots, const Eigen::Vector2d &ball)
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    sim::Scenario s = *load.scenario;
    s.robots = robots;
    s.ball = ball;
    return s;
}

const sim::RobotTruth *truthOf(const sim::WorldTruth &w, RobotId id)
{
    for (const auto &r : w.robots)
        if (r.robot == id)
            return &r;
    return nullptr;
}

QByteArray show(const Eigen::Vector2d &v)
{
    return "(" + QByteArray::number(v.x(), 'f', 3) + ", " + QByteArray::number(v.y(), 'f', 3) + ")";
}

// Runs the engine in 20 ms slices and records, from `settle_s` on, the
// closest any robot came to the ball and the fastest any robot moved or was
// told to move.
struct Watch
{
    double closest_m = 1e9;
    double fastest_mps = 0.0;
    double fastestCommand_mps = 0.0;
    double maxY_m = -1e9; // of the first robot, to see which way it went

    void run(Engine &engine, sim::SimulationSession &session, double seconds, double settle_s = 0.0)
    {
        const double t0 = session.time();
        while (session.time() < t0 + seconds - 1e-9) {
            engine.runFor(0.02);
            const auto truth = session.truth();
            QVERIFY(truth.ball);
            for (const auto &r : truth.robots) {
                fastest_mps = std::max(fastest_mps, r.velocity_mps.norm());
                if (session.time() >= t0 + settle_s)
                    closest_m = std::min(closest_m, (r.position_m - truth.ball->position_m.head<2>()).norm());
            }
            if (!truth.robots.empty())
                maxY_m = std::max(maxY_m, truth.robots.front().position_m.y());
            for (const auto &r : engine.snapshot()->robots)
                if (r.command)
                    fastestCommand_mps = std::max(fastestCommand_mps, std::hypot(r.command->vx_mps, r.command->vy_mps));
        }
    }
};

// The motion mode of this pass over the cases (see main()).
MotionMode g_mode = MotionMode::Planned;

EngineConfig configForPass()
{
    EngineConfig c;
    c.motionMode = g_mode;
    return c;
}

// A testbed world with these robots and the ball, under the engine, tracks started.
struct Rig
{
    std::shared_ptr<sim::SimulationSession> session;
    Engine engine{configForPass()};

    Rig(const std::vector<sim::Scenario::Robot> &robots, const Eigen::Vector2d &ball)
        : session(std::make_shared<sim::SimulationSession>(testbed(robots, ball)))
    {
        engine.useSimulation(session);
        engine.runFor(0.2);
    }
};

net::RefereeState refereeCommand(net::RefereeState::Command c, std::uint32_t counter)
{
    net::RefereeState s;
    s.command = c;
    s.commandCounter = counter;
    s.stage = net::RefereeState::Stage::NormalFirstHalf;
    return s;
}

} // namespace

class TestEngineStop : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void goalsInsideTheCircleEndOnItAndResumeRestoresThem()
    {
        const RobotId a{Team::Blue, 0}, b{Team::Blue, 1}, d{Team::Blue, 2};
        // a west of the ball with a goal next to it, b south with its goal on
        // the ball, d idle inside the circle (0.42 m out on the diagonal).
        Rig rig({{a, {-1.5, 0.0}, 0.0}, {b, {0.0, -1.5}, 0.0}, {d, {0.3, 0.3}, 0.0}}, {0.0, 0.0});
        Engine &engine = rig.engine;
        const auto &session = rig.session;
        engine.setIntent(StopIntent{});
        engine.setIntent(GoToIntent{a, {{-0.3, 0.0}, std::nullopt}});
        engine.setIntent(GoToIntent{b, {{0.0, 0.0}, std::nullopt}});
        Watch w;
        w.run(engine, *session, 4.0, 1.0);
        const auto truth = session->truth();
        // By hand: a's goal 0.3 m west of the ball goes radially out to
        // 0.64 m west; b's goal on the ball goes out on b's side (south);
        // d leaves along its own diagonal: 0.64·(1, 1)/√2 = (0.4525, 0.4525).
        const Eigen::Vector2d pa = truthOf(truth, a)->position_m, pb = truthOf(truth, b)->position_m,
                              pd = truthOf(truth, d)->position_m;
        qInfo("a %s b %s d %s; closest %.3f m after 1 s, fastest %.3f m/s (command %.3f)", show(pa).constData(),
              show(pb).constData(), show(pd).constData(), w.closest_m, w.fastest_mps, w.fastestCommand_mps);
        QVERIFY2((pa - Eigen::Vector2d(-kAim_m, 0.0)).norm() < 0.02, show(pa));
        QVERIFY2((pb - Eigen::Vector2d(0.0, -kAim_m)).norm() < 0.02, show(pb));
        QVERIFY2((pd - Eigen::Vector2d(0.4525, 0.4525)).norm() < 0.02, show(pd));
        QVERIFY2(w.closest_m >= kRuleDistance_m, QByteArray::number(w.closest_m));
        QVERIFY2(w.fastest_mps < kStopSpeed_mps + kSpeedSlack_mps, QByteArray::number(w.fastest_mps));
        QVERIFY(w.fastestCommand_mps <= kStopSpeed_mps + 1e-9);
        // The snapshot says where the circle is and where the goals went.
        const auto snap = engine.snapshot();
        QCOMPARE(snap->mode, GameMode::Stopped);
        QCOMPARE(snap->ballKeepOut_m, 0.5);
        QVERIFY((snap->robot(a)->target->position_m - Eigen::Vector2d(-kAim_m, 0.0)).norm() < 0.01);
        // The restart: a reaches its own goal again (b's is on the ball: b
        // would only push it, so b is sent elsewhere).
        engine.setIntent(IdleIntent{b});
        engine.setIntent(ResumeIntent{});
        engine.runFor(2.0);
        const Eigen::Vector2d after = truthOf(session->truth(), a)->position_m;
        QVERIFY2((after - Eigen::Vector2d(-0.3, 0.0)).norm() < 0.02, show(after));
        QCOMPARE(engine.snapshot()->ballKeepOut_m, 0.0);
    }

    void aPathAcrossTheBallGoesAroundIt()
    {
        const RobotId a{Team::Blue, 0};
        Rig rig({{a, {-2.0, 0.1}, 0.0}}, {0.0, 0.0});
        Engine &engine = rig.engine;
        const auto &session = rig.session;
        // The game controller's STOP, as the referee receiver would deliver it.
        engine.applyReferee(refereeCommand(net::RefereeState::Command::Stop, 1));
        QCOMPARE(engine.mode(), GameMode::Stopped);
        // Straight to (2, 0.1) would pass 0.1 m from the ball; the goal lies
        // a little above the line through the ball, so the shorter way round
        // is over the top.
        engine.setIntent(GoToIntent{a, {{2.0, 0.1}, std::nullopt}});
        Watch w;
        w.run(engine, *session, 6.0);
        const Eigen::Vector2d p = truthOf(session->truth(), a)->position_m;
        qInfo("end %s, closest %.3f m, highest y %.3f m, fastest %.3f m/s", show(p).constData(), w.closest_m, w.maxY_m,
              w.fastest_mps);
        QVERIFY2((p - Eigen::Vector2d(2.0, 0.1)).norm() < 0.02, show(p));
        QVERIFY2(w.closest_m >= kRuleDistance_m, QByteArray::number(w.closest_m));
        QVERIFY2(w.maxY_m > kAim_m - 0.02, QByteArray::number(w.maxY_m)); // over the top of the circle
        QVERIFY2(w.fastest_mps < kStopSpeed_mps + kSpeedSlack_mps, QByteArray::number(w.fastest_mps));
        QVERIFY(w.fastestCommand_mps <= kStopSpeed_mps + 1e-9);
        // Back to normal play: the straight way to the start point again.
        engine.applyReferee(refereeCommand(net::RefereeState::Command::ForceStart, 2));
        QCOMPARE(engine.mode(), GameMode::Running);
    }

    void aRobotAlreadyMovingWhenStopComesBrakesAndGoesAround()
    {
        const RobotId a{Team::Blue, 0};
        Rig rig({{a, {-2.5, -0.2}, 0.0}}, {0.0, 0.0});
        Engine &engine = rig.engine;
        const auto &session = rig.session;
        // Running: heads for (2.0, 0) at full speed, through the ball's circle.
        // (Not further: in STOP the planner keeps the rule's 0.2 m from the
        // defense area, whose grown edge is at x = 3.025 − 0.5 − 0.2 = 2.325.)
        engine.setIntent(GoToIntent{a, {{2.0, 0.0}, std::nullopt}});
        engine.runFor(0.7); // the planner's robot is past 1.5 m/s by then, still well left of the circle
        const auto *r = truthOf(session->truth(), a);
        QVERIFY2(r->velocity_mps.norm() > 1.5, QByteArray::number(r->velocity_mps.norm())); // faster than STOP allows
        QVERIFY(r->position_m.x() < -kAim_m - 0.3);
        engine.setIntent(StopIntent{});
        Watch w;
        w.run(engine, *session, 6.0);
        const Eigen::Vector2d p = truthOf(session->truth(), a)->position_m;
        qInfo("end %s, closest %.3f m", show(p).constData(), w.closest_m);
        QVERIFY2(w.closest_m >= kRuleDistance_m, QByteArray::number(w.closest_m));
        QVERIFY2((p - Eigen::Vector2d(2.0, 0.0)).norm() < 0.02, show(p));
    }

    void theCircleFollowsAMovedBall()
    {
        const RobotId a{Team::Blue, 0};
        Rig rig({{a, {-1.5, 0.0}, 0.0}}, {0.0, 0.0});
        Engine &engine = rig.engine;
        const auto &session = rig.session;
        engine.setIntent(StopIntent{});
        engine.setIntent(GoToIntent{a, {{-0.3, 0.0}, std::nullopt}});
        engine.runFor(3.0);
        QVERIFY((truthOf(session->truth(), a)->position_m - Eigen::Vector2d(-kAim_m, 0.0)).norm() < 0.02);
        // Someone puts the ball down exactly on a's goal, 0.34 m from a: a is
        // inside the circle, its goal is on the ball, so it goes out on its
        // own side: (−0.3 − 0.64, 0) = (−0.94, 0).
        session->placeBall({-0.3, 0.0});
        Watch w;
        w.run(engine, *session, 3.0, 1.0);
        const Eigen::Vector2d p = truthOf(session->truth(), a)->position_m;
        qInfo("after the ball moved: %s, closest %.3f m after 1 s", show(p).constData(), w.closest_m);
        QVERIFY2((p - Eigen::Vector2d(-0.94, 0.0)).norm() < 0.02, show(p));
        QVERIFY2(w.closest_m >= kRuleDistance_m, QByteArray::number(w.closest_m));
        // The ball rolls slowly towards a (0.3 m/s): a backs off in front of it.
        session->placeBall({-0.3, 0.0}, {-0.3, 0.0});
        Watch rolling;
        rolling.run(engine, *session, 2.0, 0.5);
        qInfo("rolling ball: closest %.3f m", rolling.closest_m);
        QVERIFY2(rolling.closest_m >= kRuleDistance_m, QByteArray::number(rolling.closest_m));
    }

    void manualDriveCannotEnterTheCircle()
    {
        // Manual drive is the operator's, but under STOP it loses the part
        // that would close in on the ball faster than it can stop at the
        // circle: driving straight at the ball ends on the circle.
        const RobotId a{Team::Blue, 0};
        Rig rig({{a, {-1.5, 0.0}, 0.0}}, {0.0, 0.0});
        Engine &engine = rig.engine;
        const auto &session = rig.session;
        engine.setIntent(StopIntent{});
        double closest = 1e9;
        for (int i = 0; i < 40; ++i) {
            engine.setIntent(ManualDriveIntent{a, 1.0, 0.0, 0.0}); // facing +x: straight at the ball
            engine.runFor(0.1);
            closest = std::min(closest, truthOf(session->truth(), a)->position_m.norm());
        }
        const Eigen::Vector2d p = truthOf(session->truth(), a)->position_m;
        qInfo("manual: end %s, closest %.3f m", show(p).constData(), closest);
        QVERIFY2(closest >= kRuleDistance_m, QByteArray::number(closest));
        QVERIFY2(p.norm() < kAim_m + 0.05, show(p)); // it did get there
        // Sideways (robot y = field +y) is still allowed.
        for (int i = 0; i < 5; ++i) {
            engine.setIntent(ManualDriveIntent{a, 0.0, 0.5, 0.0});
            engine.runFor(0.1);
        }
        QVERIFY(truthOf(session->truth(), a)->position_m.y() > 0.1);
    }
};

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    int failures = 0;
    for (const MotionMode mode : {MotionMode::Planned, MotionMode::Thesis}) {
        g_mode = mode;
        qInfo("motion mode: %s", qPrintable(motionModeName(mode)));
        TestEngineStop test;
        failures += QTest::qExec(&test, argc, argv);
    }
    return failures;
}
#include "tst_enginestop.moc"
