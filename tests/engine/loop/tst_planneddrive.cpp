// PlannedDrive's order of planning under STOP: a robot too close to the
// ball is planned before our others (after the goalie), so they keep clear
// of its way out instead of it braking behind their plans. One frame, by
// hand: no simulator.
#include "loop/PlannedDrive.h"
#include "motion/BallKeepOut.h"

#include <QtTest>

using namespace ssl;
using namespace ssl::loop;

namespace {

const RobotId kBlue0{Team::Blue, 0}, kBlue1{Team::Blue, 1};

tracking::TrackedRobot at(RobotId id, const Eigen::Vector2d &p)
{
    tracking::TrackedRobot r;
    r.robot = id;
    r.position_m = p;
    r.visible = true;
    return r;
}

// STOP, the ball at rest on the centre mark. Blue 1 stands 0.25 m from it
// (inside the circle) and gets out along +x to (2, 0); blue 0, clear of
// the ball, crosses that way from (1.2, 0.95) to (1.2, −0.95) as blue 1 gets there.
struct Frame
{
    World world;
    motion::BallKeepOut keepOut{Eigen::Vector2d(0.0, 0.0)};
    PlannedDrive::Input input;
    Frame()
    {
        world.field = FieldGeometry::divisionB();
        world.mode = GameMode::Stopped;
        world.predicted.robots = {at(kBlue0, {1.2, 0.95}), at(kBlue1, {0.25, 0.0})};
        world.predicted.ball = tracking::TrackedBall{};
        world.tracked = world.predicted;
        input.world = &world;
        input.keepOut = &keepOut;
        PlannedDrive::Goal crossing, out;
        crossing.robot = kBlue0;
        crossing.target.position_m = {1.2, -0.95};
        out.robot = kBlue1;
        out.target.position_m = {2.0, 0.0};
        input.goals = {crossing, out};
    }
};

} // namespace

class TestPlannedDrive : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aRobotTooCloseToTheBallIsPlannedFirst()
    {
        using State = motion::TrajectoryPlanner::State;
        Frame frame;
        QVERIFY(frame.keepOut.inside(frame.world.predicted.robot(kBlue1)->position_m));
        PlannedDrive::Config first;
        QVERIFY(first.escapersFirst); // the default
        PlannedDrive drive(first);
        const auto results = drive.plan(frame.input);
        QCOMPARE(results.size(), size_t(2));
        QCOMPARE(results[1].robot, kBlue1);
        // Planned first, it sees blue 0 where it stands, off its way: straight out.
        QCOMPARE(results[1].plan.state, State::Direct);
        // Blue 0, planned after it, gives way (its straight crossing would
        // meet blue 1) and keeps clear of that way.
        QVERIFY(results[0].plan.state != State::Direct);
        const auto &escape = results[1].plan.trajectory, &cross = results[0].plan.trajectory;
        double closest = 1e9;
        for (double t = 0.0; t <= 2.0; t += 0.005)
            closest = std::min(closest, (escape.position(t) - cross.position(t)).norm());
        QVERIFY2(closest >= 2.0 * RobotSpec::kSslRadius_m, qPrintable(QString::number(closest)));

        // By id (the order before): blue 0 goes straight across and blue 1,
        // planned round blue 0's trajectory, cannot take the straight way.
        PlannedDrive::Config byId;
        byId.escapersFirst = false;
        PlannedDrive old(byId);
        const auto before = old.plan(frame.input);
        QCOMPARE(before[0].plan.state, State::Direct);
        QVERIFY(before[1].plan.state != State::Direct);
    }
};

QTEST_GUILESS_MAIN(TestPlannedDrive)
#include "tst_planneddrive.moc"
