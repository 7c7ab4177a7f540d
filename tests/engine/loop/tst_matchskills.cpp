// The match AI's skills in the simulator, one at a time (Engine::setDrill),
// through the whole engine — tracker, planner, safety, the radio and the
// robots' firmware with its kicker and dribbler — on virtual time:
// receive a rolling ball, kick at a chosen speed, pass and receive between
// two robots, chip over a robot.
#include "ai/skills/BallPath.h"
#include "ai/skills/GoToPose.h"
#include "ai/skills/KickSkill.h"
#include "ai/skills/PassSkill.h"
#include "ai/skills/Receive.h"
#include "../../common/MatchRig.h"

#include <QtTest>

#include <cmath>
#include <memory>

using namespace ssl;
using namespace ssl::ai;
using ssl::testing::MatchRig;

namespace {
const RobotId kBlue1{Team::Blue, 1}, kBlue2{Team::Blue, 2}, kYellow0{Team::Yellow, 0};
constexpr double kBallRadius_m = 0.0215;

const tracking::TrackedRobot *me(const MatchView &v, RobotId id)
{
    return v.robotState(id);
}
} // namespace

class TestMatchSkills : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // A ball rolls across in front of a robot: it gets onto the ball's path
    // and takes the ball on its dribbler, long before the ball would stop.
    void receiveARollingBall()
    {
        MatchRig rig({{kBlue1, {0.0, -1.2}, kPi / 2}}, {-3.0, 3.0}, loop::Playbook::Operator);
        auto receive = std::make_shared<Receive>();
        rig.engine->setDrill([receive](const MatchView &v, const std::vector<RobotId> &) {
            std::vector<RobotOrder> out;
            const auto *r = me(v, kBlue1);
            const auto *b = v.ball();
            if (r && b) {
                out.push_back(receive->step(v, *r, v.ballPath()));
                if (qEnvironmentVariableIsSet("DEBUG_DRILL"))
                    qInfo("t %.3f me (%.3f %.3f %.1f) v (%.2f %.2f) ball (%.3f %.3f) v (%.2f %.2f) target (%.3f %.3f %.1f)", v.time_s,
                          r->position_m.x(), r->position_m.y(), r->orientation_rad * 57.3, r->velocity_mps.x(), r->velocity_mps.y(),
                          b->position_m.x(), b->position_m.y(), v.ballVelocity().x(), v.ballVelocity().y(), out.back().target_m.x(),
                          out.back().target_m.y(), out.back().heading_rad.value_or(0) * 57.3);
            }
            return out;
        });
        rig.engine->runFor(0.3);
        // 2.5 m/s along +x at y = 0 (0.5 m/s² rolling): it would stop 6.25 m on, after 5 s.
        rig.session->placeBall({-2.0, 0.0}, {2.5, 0.0});
        const double start = rig.time();
        const bool caught = rig.runUntil(5.0, [&] { return rig.holds(kBlue1); });
        // The robot reaches its spot early and overshoots it a little while
        // braking; it must hold there (the ball meets it anyway), not run
        // to ever later points and lose the ball at their defense area.
        QVERIFY2(caught, qPrintable(QStringLiteral("ball at (%1, %2)").arg(rig.ball().x()).arg(rig.ball().y())));
        const double t = rig.time() - start;
        qInfo("caught after %.2f s at (%.2f, %.2f)", t, rig.ball().x(), rig.ball().y());
        // While it still rolls: by hand it would stop after v/a = 5 s, 6.25 m on.
        QVERIFY(t < 4.0);
        // On the ball's line (its path was y = 0; the dribbler may pull it by a few cm).
        QVERIFY(std::abs(rig.ball().y()) < 0.08);
        // The ball is slowed to the robot's speed, not bounced away.
        rig.runUntil(0.3, [] { return false; });
        QVERIFY(rig.holds(kBlue1));
    }

    // A straight kick at a chosen speed: the ball leaves at that speed
    // (plus the robot's own, which is small when it fires from the turn).
    void kickAtAChosenSpeed_data()
    {
        QTest::addColumn<double>("speed");
        QTest::newRow("2 m/s") << 2.0;
        QTest::newRow("4 m/s") << 4.0;
        QTest::newRow("6 m/s") << 6.0;
    }
    void kickAtAChosenSpeed()
    {
        QFETCH(double, speed);
        MatchRig rig({{kBlue1, {-1.5, -0.6}, 0.0}}, {-1.0, 0.0}, loop::Playbook::Operator);
        auto kick = std::make_shared<KickSkill>();
        const Eigen::Vector2d target(2.0, 1.0);
        rig.engine->setDrill([kick, target, speed](const MatchView &v, const std::vector<RobotId> &) {
            std::vector<RobotOrder> out;
            if (const auto *r = me(v, kBlue1))
                out.push_back(kick->step(v, *r, target, speed, false, SkillKind::Kick));
            return out;
        });
        const Eigen::Vector2d from = rig.ball().head<2>();
        const bool kicked = rig.runUntil(8.0, [&] { return rig.kicks(kBlue1) > 0 && rig.ballVelocity().norm() > 0.5; });
        QVERIFY(kicked);
        const Eigen::Vector2d v = rig.ballVelocity().head<2>();
        qInfo("kicked at %.2f m/s, direction %.1f deg (target %.1f deg)", v.norm(), std::atan2(v.y(), v.x()) * 180 / kPi,
              std::atan2(target.y() - from.y(), target.x() - from.x()) * 180 / kPi);
        QVERIFY2(std::abs(v.norm() - speed) < 0.15 + 0.05 * speed, qPrintable(QString::number(v.norm())));
        // Towards the target within the aim tolerance and the ball's offset on the front.
        const Eigen::Vector2d want = (target - rig.ball().head<2>()).normalized();
        QVERIFY(std::acos(std::clamp(v.normalized().dot(want), -1.0, 1.0)) < 0.12);
        QCOMPARE(rig.kicks(kBlue1), 1u); // one kick, none wasted in the air
    }

    // Pass and receive between two robots: the passer kicks (straight, the
    // lane is free) to arrive at 1.5 m/s, the receiver stands on the path
    // and takes it on its dribbler.
    void passAndReceive()
    {
        MatchRig rig({{kBlue1, {-1.4, 0.2}, 0.0}, {kBlue2, {1.2, 1.0}, kPi}}, {-1.0, 0.0}, loop::Playbook::Operator);
        auto pass = std::make_shared<PassSkill>();
        auto receive = std::make_shared<Receive>();
        const Eigen::Vector2d spot(1.2, 1.0);
        // Passed once the passer's kicker fired (the firmware's count, not the request).
        rig.engine->setDrill([pass, receive, spot, &rig](const MatchView &v, const std::vector<RobotId> &) {
            const bool passed = rig.kicks(kBlue1) > 0;
            std::vector<RobotOrder> out;
            const auto *p = me(v, kBlue1);
            const auto *q = me(v, kBlue2);
            const auto *b = v.ball();
            if (!p || !q || !b)
                return out;
            if (!passed) {
                out.push_back(pass->step(v, *p, kBlue2, q->position_m));
                if (qEnvironmentVariableIsSet("DEBUG_DRILL"))
                    qInfo("t %.3f phase %d kick %.2f me (%.3f %.3f %.1f) v %.2f ball (%.3f %.3f) v (%.2f %.2f) truth ball (%.3f %.3f) robot (%.3f %.3f %.1f)",
                          v.time_s, int(pass->phase()), out.back().kickSpeed_mps, p->position_m.x(), p->position_m.y(),
                          p->orientation_rad * 57.3, p->velocity_mps.norm(), b->position_m.x(), b->position_m.y(), b->velocity_mps.x(),
                          b->velocity_mps.y(), rig.ball().x(), rig.ball().y(), rig.robot(kBlue1).position().x(),
                          rig.robot(kBlue1).position().y(), rig.robot(kBlue1).orientation() * 57.3);
            } else {
                out.push_back(GoToPose::order(kBlue1, p->position_m, p->orientation_rad));
            }
            const BallPath path = v.ballPath();
            if (passed && path.speed() > 0.3) {
                out.push_back(receive->step(v, *q, path));
                if (qEnvironmentVariableIsSet("DEBUG_DRILL"))
                    qInfo("t %.3f recv (%.3f %.3f %.1f) ball (%.3f %.3f) v (%.2f %.2f) target (%.3f %.3f %.1f)", v.time_s,
                          q->position_m.x(), q->position_m.y(), q->orientation_rad * 57.3, b->position_m.x(), b->position_m.y(),
                          v.ballVelocity().x(), v.ballVelocity().y(), out.back().target_m.x(), out.back().target_m.y(),
                          out.back().heading_rad.value_or(0) * 57.3);
            }
            else
                out.push_back(GoToPose::order(kBlue2, spot, GoToPose::headingTowards(spot, b->position_m)));
            return out;
        });
        const bool received = rig.runUntil(8.0, [&] { return rig.kicks(kBlue1) > 0 && rig.holds(kBlue2); });
        QVERIFY2(received, qPrintable(QStringLiteral("kicks %1, ball at (%2, %3)").arg(rig.kicks(kBlue1)).arg(rig.ball().x()).arg(rig.ball().y())));
        QCOMPARE(rig.kicks(kBlue1), 1u);
        QVERIFY(!rig.holds(kBlue1));
        QVERIFY((rig.ball().head<2>() - rig.robot(kBlue2).position()).norm() < 0.15);
    }

    // A chip over an opponent standing on the line: the ball is higher than
    // the robot (0.15 m) where it passes it, lands about v²/g from the
    // kick, and the opponent never touches it.
    void chipOverARobot()
    {
        MatchRig rig({{kBlue1, {-1.4, 0.0}, 0.0}, {kYellow0, {0.0, 0.0}, kPi}}, {-1.0, 0.0}, loop::Playbook::Operator);
        auto kick = std::make_shared<KickSkill>();
        const double distance = 2.0;
        const Eigen::Vector2d target(-1.0 + distance, 0.0);
        rig.engine->setDrill([kick, target, distance](const MatchView &v, const std::vector<RobotId> &) {
            std::vector<RobotOrder> out;
            if (const auto *r = me(v, kBlue1))
                out.push_back(kick->step(v, *r, target, KickSkill::chipSpeedFor(distance), true, SkillKind::Chip));
            return out;
        });
        QVERIFY(rig.runUntil(8.0, [&] { return rig.kicks(kBlue1) > 0 && rig.ballVelocity().norm() > 0.5; }));
        const Eigen::Vector2d kickedAt = rig.ball().head<2>();
        double heightOverRobot = -1.0, landing = -1.0, peak = 0.0;
        bool flying = false;
        rig.runUntil(3.0, [&] {
            const Eigen::Vector3d b = rig.ball();
            peak = std::max(peak, b.z());
            if (b.z() > kBallRadius_m + 0.01)
                flying = true;
            if (std::abs(b.x()) < 0.02 && heightOverRobot < 0.0)
                heightOverRobot = b.z() - kBallRadius_m; // its underside over the robot's centre
            if (flying && landing < 0.0 && b.z() <= kBallRadius_m + 1e-3)
                landing = (b.head<2>() - kickedAt).norm();
            return landing > 0.0 && b.x() > 0.3;
        });
        qInfo("chip: peak %.2f m, %.2f m above the robot's centre, first bounce %.2f m out", peak, heightOverRobot, landing);
        QVERIFY(heightOverRobot > 0.15);
        QVERIFY2(std::abs(landing - distance) < 0.25 * distance, qPrintable(QString::number(landing)));
        QVERIFY(rig.ball().x() > 0.3); // beyond the opponent
        // The opponent did not move (it was not hit).
        QVERIFY((rig.robot(kYellow0).position() - Eigen::Vector2d(0.0, 0.0)).norm() < 0.02);
    }
};

QTEST_MAIN(TestMatchSkills)
#include "tst_matchskills.moc"
