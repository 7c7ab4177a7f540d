// The engine drives with the motion planner (MotionMode::Planned): robots
// reach their goals at the planner's limits, go round an opponent standing
// on the straight path, stop next to a goal that lies on an opponent (goal
// blocked) instead of circling it, keep out of the defense areas, and cross
// through each other without contact. Virtual time, the simulator with the
// robots' firmware in the loop.
#include "loop/Engine.h"
#include "sim/ScenarioFile.h"
#include "../../common/CrowdCrossing.h"
#include "sim/SimulationSession.h"
#include "sim/WorldSimulator.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>


Q_DECLARE_METATYPE(Eigen::Vector2d)

using namespace ssl;
using namespace ssl::loop;

namespace {

const RobotId kBlue0{Team::Blue, 0}, kBlue1{Team::Blue, 1};

sim::Scenario testbed()
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath(QStringLiteral("thesis-testbed")));
    if (!load.scenario)
        qFatal("%s", qPrintable(load.error));
    return *load.scenario;
}

const RobotId kYellow0{Team::Yellow, 0};

// One engine on its own simulation of `scenario`.
struct Rig
{
    explicit Rig(const sim::Scenario &scenario, MotionMode mode = MotionMode::Planned)
        : session(std::make_shared<sim::SimulationSession>(scenario))
    {
        EngineConfig config;
        config.motionMode = mode;
        engine = std::make_unique<Engine>(config);
        engine->useSimulation(session);
        engine->runFor(0.2);
    }
    sim::RobotTruth truth(RobotId id) const
    {
        const sim::WorldTruth w = session->truth();
        for (const auto &r : w.robots)
            if (r.robot == id)
                return r;
        return {};
    }
    std::shared_ptr<sim::SimulationSession> session;
    std::unique_ptr<Engine> engine;
};

sim::Scenario withOpponent(const Eigen::Vector2d &opponent)
{
    sim::Scenario s = testbed();
    s.robots = {{kBlue0, {-1.5, 0.0}, 0.0}, {kYellow0, opponent, kPi}};
    return s;
}

} // namespace

class TestPlannedMotion : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // On an empty field the planner's robot arrives sooner than go-to-point's
    // (thesis limits 2 m/s, 2 m/s² braking; the planner's 3 m/s, 4 up, 5
    // down), without overshooting more than 12 mm — never sooner than the 1-D
    // time-optimal bound at the planner's limits.
    void fasterThanGoToPointOnTheSameMove_data()
    {
        QTest::addColumn<Eigen::Vector2d>("from");
        QTest::addColumn<Eigen::Vector2d>("to");
        QTest::addColumn<double>("maxRatio");
        // Along the robot's x (its strongest axis): the planner's limits are
        // what the robot can do; at least 25 % sooner.
        QTest::newRow("straight, 3.5 m along x") << Eigen::Vector2d(-2.0, -0.5) << Eigen::Vector2d(1.5, -0.5) << 0.75;
        QTest::newRow("straight, 1.1 m along x") << Eigen::Vector2d(-1.0, 0.5) << Eigen::Vector2d(-2.1, 0.5) << 0.75;
        // Diagonal: the simulated robot accelerates sideways less than the
        // planner assumes, so it falls behind the plan; still sooner.
        QTest::newRow("diagonal, 3.7 m") << Eigen::Vector2d(-2.0, -0.5) << Eigen::Vector2d(1.5, 0.8) << 0.97;
    }
    void fasterThanGoToPointOnTheSameMove()
    {
        QFETCH(Eigen::Vector2d, from);
        QFETCH(Eigen::Vector2d, to);
        QFETCH(double, maxRatio);
        double times[2] = {0, 0};
        for (const MotionMode mode : {MotionMode::Planned, MotionMode::Thesis}) {
            sim::Scenario s = testbed();
            s.robots = {{kBlue0, from, 0.0}};
            Rig rig(s, mode);
            rig.engine->setIntent(GoToIntent{kBlue0, {to, std::nullopt}});
            double overshoot = 0.0;
            const Eigen::Vector2d dir = (to - from).normalized();
            const double start = rig.session->time();
            double arrivedAt = -1.0;
            while (rig.session->time() - start < 6.0 && arrivedAt < 0.0) {
                rig.engine->runFor(1.0 / 120.0);
                overshoot = std::max(overshoot, (rig.truth(kBlue0).position_m - to).dot(dir));
                if (rig.engine->snapshot()->robot(kBlue0)->arrived)
                    arrivedAt = rig.session->time() - start;
            }
            QVERIFY2(arrivedAt > 0.0, qPrintable(motionModeName(mode)));
            QVERIFY2(overshoot < 0.012, qPrintable(QStringLiteral("%1 overshoots %2 m").arg(motionModeName(mode)).arg(overshoot)));
            QVERIFY((rig.truth(kBlue0).position_m - to).norm() < 0.01);
            times[mode == MotionMode::Planned ? 0 : 1] = arrivedAt;
        }
        qInfo("planned %.2f s, go-to-point %.2f s (ratio %.2f)", times[0], times[1], times[0] / times[1]);
        QVERIFY(times[0] < maxRatio * times[1]);
        const double d = (to - from).norm(), v = 3.0;
        const double bound = d > v * v / 8.0 + v * v / 10.0 ? v / 4.0 + v / 5.0 + (d - v * v / 8.0 - v * v / 10.0) / v
                                                             : std::sqrt(2.0 * d * (1.0 / 4.0 + 1.0 / 5.0));
        // A sanity check, not a tight one: the commands lead the plan by the
        // lookahead, "arrived" counts 5 mm early and the simulated robot can
        // briefly exceed 4 m/s², so it may beat the bound by a few frames.
        QVERIFY2(times[0] > 0.9 * bound, qPrintable(QString::number(bound)));
    }

    // A robot's own file (RobotWheelConfigFile "motion") limits what the
    // planner asks of it; a file with an impossible limit is refused by name.
    void aRobotsFileLimitsItsMotion()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const auto write = [&](const QByteArray &motion) {
            QFile f(dir.filePath(QStringLiteral("blue0.json")));
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(R"({"format": "ssl-station robot wheel", "version": 1, "robot": "blue0",
                        "gains": {"kp_dis": 0.21, "kd_dis": 0.004, "sequence": 3},
                        "motion": )" + motion + "}");
        };
        write(R"({"max_speed_mps": 1.0, "max_acceleration_mps2": 2.0, "max_deceleration_mps2": 2.5,
                  "max_angular_speed_radps": 5, "max_angular_acceleration_radps2": 20})");
        sim::Scenario s = testbed();
        s.robots = {{kBlue0, {-2.0, -0.5}, 0.0}};
        Rig rig(s);
        rig.engine->setRobotConfigFolder(dir.path());
        rig.engine->setIntent(GoToIntent{kBlue0, {{1.5, -0.5}, std::nullopt}});
        const double start = rig.session->time();
        double fastest = 0.0;
        int commands = 0, over = 0;
        for (int i = 0; i < 300 && !rig.engine->snapshot()->robot(kBlue0)->arrived; ++i) {
            rig.engine->runFor(0.02);
            fastest = std::max(fastest, rig.truth(kBlue0).velocity_mps.norm());
            if (const auto &c = rig.engine->snapshot()->robot(kBlue0)->command) {
                ++commands;
                over += std::hypot(c->vx_mps, c->vy_mps) > 1.03 ? 1 : 0;
            }
        }
        qInfo("fastest %.3f m/s, %d of %d commands 3 %% over a 1 m/s file limit", fastest, over, commands);
        QVERIFY(rig.engine->snapshot()->robot(kBlue0)->arrived);
        // The plan keeps to the limit, but starts from the tracked state: when
        // the velocity estimate's noise puts the robot over it, the plan brakes
        // down from there (a frame or two, not a faster cruise; 3 m/s without the file).
        QVERIFY2(over <= commands / 50, qPrintable(QString::number(over)));
        // The wheels' speed loop overshoots its step by up to ~8 %; far below the default 3 m/s.
        QVERIFY2(fastest < 1.1, qPrintable(QString::number(fastest)));
        QVERIFY(fastest > 0.9);
        // 3.5 m at 1 m/s after 2 m/s² up and 2.5 m/s² down: 0.5 + 3.05 + 0.4 = 3.95 s
        // (less a few frames: commands lead the plan, "arrived" counts 5 mm early);
        // the default limits take 1.84 s.
        QVERIFY2(rig.session->time() - start > 0.9 * 3.95, qPrintable(QString::number(rig.session->time() - start)));

        write(R"({"max_speed_mps": 0, "max_acceleration_mps2": 2.0, "max_deceleration_mps2": 2.5,
                  "max_angular_speed_radps": 5, "max_angular_acceleration_radps2": 20})");
        QSignalSpy messages(rig.engine.get(), &Engine::message);
        rig.engine->setRobotConfigFolder(dir.path());
        QCOMPARE(messages.count(), 1);
        const QString why = messages.first().first().toString();
        QVERIFY2(why.contains(QLatin1String("blue0.json")) && why.contains(QLatin1String("max_speed_mps")), qPrintable(why));
    }

    // An opponent standing on the straight path: the robot goes round it
    // (a detour, never touching it) and arrives.
    void detoursAroundAnOpponentOnThePath()
    {
        Rig rig(withOpponent({0.0, 0.0}));
        rig.engine->setIntent(GoToIntent{kBlue0, {{1.5, 0.0}, std::nullopt}});
        double closest = 1e9;
        bool sawDetour = false;
        const double start = rig.session->time();
        double arrivedAt = -1.0;
        while (rig.session->time() - start < 6.0 && arrivedAt < 0.0) {
            rig.engine->runFor(1.0 / 120.0);
            closest = std::min(closest, (rig.truth(kBlue0).position_m - rig.truth(kYellow0).position_m).norm());
            const auto *r = rig.engine->snapshot()->robot(kBlue0);
            sawDetour = sawDetour || (r->plan && r->plan->state == PlanStatus::State::Detour);
            if (r->arrived)
                arrivedAt = rig.session->time() - start;
        }
        QVERIFY(sawDetour);
        QVERIFY2(arrivedAt > 0.0 && arrivedAt < 3.0, qPrintable(QString::number(arrivedAt)));
        QVERIFY2(closest > 2.0 * RobotSpec::kSslRadius_m + 0.01, qPrintable(QString::number(closest)));
        QCOMPARE(rig.session->world().robotCollisions(), std::uint64_t(0));
    }

    // A goal on top of an opponent cannot be reached: the robot stops next to
    // it (nearest free point), says "goal blocked", never counts as arrived
    // and does not circle it — in both modes.
    void goalOnAnOpponentIsBlockedNotCircled()
    {
        for (const MotionMode mode : {MotionMode::Planned, MotionMode::Thesis}) {
            Rig rig(withOpponent({0.5, 0.3}), mode);
            rig.engine->setIntent(GoToIntent{kBlue0, {{0.5, 0.3}, std::nullopt}});
            rig.engine->runFor(4.0);
            const Eigen::Vector2d settled = rig.truth(kBlue0).position_m;
            double wander = 0.0; // circling would carry it round the opponent, metres away
            for (int i = 0; i < 240; ++i) {
                rig.engine->runFor(1.0 / 120.0);
                wander = std::max(wander, (rig.truth(kBlue0).position_m - settled).norm());
            }
            const auto *r = rig.engine->snapshot()->robot(kBlue0);
            const QString name = motionModeName(mode);
            QVERIFY2(r->goalBlocked, qPrintable(name));
            QVERIFY2(!r->arrived, qPrintable(name));
            QVERIFY2(wander < 0.02, qPrintable(QStringLiteral("%1: %2 m from where it settled, 2 s later").arg(name).arg(wander)));
            const double gap = (settled - Eigen::Vector2d(0.5, 0.3)).norm();
            QVERIFY2(gap > 2.0 * RobotSpec::kSslRadius_m && gap < 0.35, qPrintable(QStringLiteral("%1: %2 m").arg(name).arg(gap)));
            QCOMPARE(rig.session->world().robotCollisions(), std::uint64_t(0));
        }
    }

    // A goal inside the opponents' defense area: the robot waits at its edge
    // (with the margin) and never enters.
    void defenseAreaIsRespected()
    {
        sim::Scenario s = testbed();
        s.robots = {{kBlue1, {1.0, 0.0}, 0.0}};
        Rig rig(s);
        const FieldGeometry f = s.field;
        const double areaX = f.halfLength() - f.defenseAreaDepth_m; // our goal at −x: theirs at +x
        rig.engine->setIntent(GoToIntent{kBlue1, {{f.halfLength() - 0.1, 0.0}, std::nullopt}});
        double deepest = -1e9;
        for (int i = 0; i < 480; ++i) {
            rig.engine->runFor(1.0 / 120.0);
            deepest = std::max(deepest, rig.truth(kBlue1).position_m.x() + RobotSpec::kSslRadius_m - areaX);
        }
        QVERIFY2(deepest < 0.0, qPrintable(QStringLiteral("body %1 m into the area").arg(deepest)));
        QVERIFY(deepest > -0.15); // it did get there: at the edge with the margin
        QVERIFY(rig.engine->snapshot()->robot(kBlue1)->goalBlocked);
    }

    // STOP (rules: 0.2 m from their defense area): a robot already inside
    // that band, 0.1 m from the area's front, heads for a spot beside the
    // area; the straight way cuts the area's corner. The area must stay an
    // obstacle while the robot gets out (it used to be dropped as for a
    // robot inside the area, and the robot drove through the corner).
    void inStopsBandRoundTheirAreaItGoesNoCloser()
    {
        sim::Scenario s = testbed();
        const FieldGeometry f = s.field;
        const double R = RobotSpec::kSslRadius_m, areaX = f.halfLength() - f.defenseAreaDepth_m, areaY = 0.5 * f.defenseAreaWidth_m;
        const Eigen::Vector2d start(areaX - R - 0.1, 0.3), goal(areaX + 0.3, areaY + R + 0.25);
        s.robots = {{kBlue1, start, 0.0}};
        s.ball = Eigen::Vector2d(-1.5, -1.0);
        Rig rig(s);
        net::RefereeState stop;
        stop.command = net::RefereeState::Command::Stop;
        stop.commandCounter = 1;
        stop.stage = net::RefereeState::Stage::NormalFirstHalf;
        rig.engine->applyReferee(stop);
        QCOMPARE(rig.engine->mode(), GameMode::Stopped);
        rig.engine->setIntent(GoToIntent{kBlue1, {goal, std::nullopt}});
        // The body's distance to the area (x from areaX to the goal line, |y| ≤ areaY).
        const auto gap = [&](const Eigen::Vector2d &p) {
            const double dx = std::max({areaX - p.x(), 0.0, p.x() - f.halfLength()}), dy = std::max(std::abs(p.y()) - areaY, 0.0);
            return std::hypot(dx, dy) - R;
        };
        double closest = 1e9;
        for (int i = 0; i < 600; ++i) {
            rig.engine->runFor(0.01);
            closest = std::min(closest, gap(rig.truth(kBlue1).position_m));
        }
        const Eigen::Vector2d end = rig.truth(kBlue1).position_m;
        qInfo("closest %.3f m to the area, end (%.3f, %.3f)", closest, end.x(), end.y());
        // No closer than at the start, less the planner's slack and tracking (2.5 cm).
        QVERIFY2(closest >= 0.1 - 0.025, qPrintable(QString::number(closest)));
        QVERIFY2((end - goal).norm() < 0.05, qPrintable(QStringLiteral("(%1, %2)").arg(end.x()).arg(end.y())));
    }

    // Boxed in by a ring of opponents too tight to pass: the planner brakes
    // and the robot stays inside without touching any of them.
    void brakesWhenBoxedIn()
    {
        sim::Scenario s = testbed();
        s.robots = {{kBlue0, {0.0, 0.0}, 0.0}};
        for (int i = 0; i < 8; ++i) {
            const double a = 2.0 * kPi * i / 8;
            s.robots.push_back({RobotId{Team::Yellow, i}, {0.3 * std::cos(a), 0.3 * std::sin(a)}, 0.0});
        }
        Rig rig(s);
        rig.engine->setIntent(GoToIntent{kBlue0, {{1.5, 0.2}, std::nullopt}});
        bool braking = false;
        for (int i = 0; i < 240; ++i) {
            rig.engine->runFor(1.0 / 120.0);
            const auto *r = rig.engine->snapshot()->robot(kBlue0);
            braking = braking || (r->plan && r->plan->state == PlanStatus::State::Braking);
        }
        QVERIFY(braking);
        QVERIFY(rig.truth(kBlue0).position_m.norm() < 0.05);
        QCOMPARE(rig.session->world().robotCollisions(), std::uint64_t(0));
    }

    // The bench's proof that a contact was certain (testing::certainContactFor)
    // on a head-on approach, by hand: ours at speed v towards an opponent
    // coming at u (closing w = u + v). Δ before the contact, wherever ours
    // can be τ later is the disk round its ballistic centre, radius ½·a·τ²,
    // and the centres are 2R + w·Δ − w·τ apart: the contact is certain when
    // for some τ, |2R + w·Δ − w·τ| + ½·a·τ² ≤ 2R. While the centres have not
    // met, the left side is least at τ = w/a (backing straight off), giving
    // Δ ≤ w/(2a); if they meet before that (τ = Δ + 2R/w < w/a), at their
    // meeting: ½·a·(Δ + 2R/w)² ≤ 2R, Δ ≤ √(4R/a) − 2R/w. The check's grid
    // keeps 2 × 3.5 mm spare (up to 0.007/w less) and steps 5 ms.
    void contactProofMatchesTheRetreatByHand_data()
    {
        QTest::addColumn<double>("ours_mps");
        QTest::addColumn<double>("opponent_mps");
        QTest::newRow("standing, rammed at 0.8 m/s") << 0.0 << 0.8;
        QTest::newRow("0.7 m/s into one at 0.8 m/s") << 0.7 << 0.8;
    }
    void contactProofMatchesTheRetreatByHand()
    {
        QFETCH(double, ours_mps);
        QFETCH(double, opponent_mps);
        constexpr double R = 0.09, a = 5.0, dt = 1e-3;
        const double w = ours_mps + opponent_mps;
        std::vector<testing::CrowdTruthStep> history;
        size_t contact = 0;
        for (int k = 0; k < 2000 && !contact; ++k) {
            const double t = k * dt;
            testing::CrowdTruthStep h;
            h.time_s = t;
            h.position_m = {{ours_mps * t, 0.0}, {1.0 - opponent_mps * t, 0.0}};
            h.velocity_mps = {{ours_mps, 0.0}, {-opponent_mps, 0.0}};
            history.push_back(h);
            if ((h.position_m[0] - h.position_m[1]).norm() < 2.0 * R)
                contact = history.size() - 1;
        }
        QVERIFY(contact > 0);
        const double certain = testing::certainContactFor(history, contact, 0, {1}, R, a);
        const double retreat = w / (2.0 * a), meet = std::sqrt(4.0 * R / a) - 2.0 * R / w;
        const double byHand = w / a <= retreat + 2.0 * R / w ? retreat : meet;
        QVERIFY2(certain <= byHand + dt && certain >= byHand - 0.007 / w - 0.005 - dt,
                 qPrintable(QString("certain %1 s before, by hand %2 s").arg(certain).arg(byHand)));
    }

    // Six of ours swap sides through six wandering opponents: no contact,
    // everyone arrives, nobody stuck; the planner's states and cost reach
    // the snapshot and the engine's summary.
    void crowdCrossingWithoutContact()
    {
        const testing::CrowdResult planned = testing::runCrowdCrossing(6, 3, MotionMode::Planned, 12.0);
        const testing::CrowdResult thesis = testing::runCrowdCrossing(6, 3, MotionMode::Thesis, 12.0);
        qInfo("6 through 6, seed 3: planned %d contacts, all arrived at %.2f s, stuck %.2f s, closest %.3f m, plan "
              "tracking p99 %.1f mm | go-to-point + guard %d contacts, all arrived at %.2f s, stuck %.2f s",
              planned.ourContacts, planned.allArrived_s, planned.longestStuck_s, planned.minClearance_m,
              planned.planTrackingP99_m * 1e3, thesis.ourContacts, thesis.allArrived_s, thesis.longestStuck_s);
        QCOMPARE(planned.ourContacts, 0);
        QVERIFY(planned.allArrived_s > 0.0);
        QVERIFY(planned.longestStuck_s < 2.0);
    }
};

QTEST_GUILESS_MAIN(TestPlannedMotion)
#include "tst_plannedmotion.moc"
