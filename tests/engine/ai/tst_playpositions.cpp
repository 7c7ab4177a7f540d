// Every set piece's positions against the SSL rules, by geometry: the
// targets MatchPlaybook gives our robots for each referee command, in both
// divisions, both halves, several ball positions, for both playbooks.
// The rules are written out here from the rulebook (not from the code):
//  - STOP / their free kick / their kickoff: every robot's body ≥ 0.5 m from the ball;
//  - kickoff: every robot in its own half; outside the centre circle but our kicker;
//  - penalty: all but the kicker and the defending keeper ≥ 1 m behind the ball;
//    the defending keeper touches its goal line, between the posts;
//  - their ball placement: ≥ 0.5 m from the ball and from the segment to the target;
//  - free kicks: ≥ 0.2 m from the opponents' defense area.
#include "ai/plays/MatchPlaybook.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>

using namespace ssl;
using namespace ssl::ai;
using Command = net::RefereeState::Command;

Q_DECLARE_METATYPE(Command)
Q_DECLARE_METATYPE(Eigen::Vector2d)

namespace {

constexpr double R = RobotSpec::kSslRadius_m;

struct Scene
{
    FieldGeometry field;
    tracking::TrackedWorld world;
    net::RefereeState ref;
    FieldSide ourSide = FieldSide::Negative;

    Scene(const FieldGeometry &f, int perTeam, const Eigen::Vector2d &ball, FieldSide side) : field(f), ourSide(side)
    {
        // Ours spread over the field (some deliberately near the ball), theirs too.
        for (int i = 0; i < perTeam; ++i) {
            const double a = 2.0 * M_PI * i / perTeam;
            tracking::TrackedRobot r;
            r.robot = {Team::Blue, i};
            r.position_m = ball + Eigen::Vector2d(std::cos(a), std::sin(a)) * (0.3 + 0.25 * i);
            r.position_m.x() = std::clamp(r.position_m.x(), -f.halfLength() + 0.2, f.halfLength() - 0.2);
            r.position_m.y() = std::clamp(r.position_m.y(), -f.halfWidth() + 0.2, f.halfWidth() - 0.2);
            r.visible = true;
            world.robots.push_back(r);
        }
        for (int i = 0; i < perTeam; ++i) {
            tracking::TrackedRobot r;
            r.robot = {Team::Yellow, i};
            r.position_m = {0.6 * f.halfLength() * ((i % 2) ? 1 : -1), -f.halfWidth() + 0.5 + 0.6 * i};
            r.visible = true;
            world.robots.push_back(r);
        }
        tracking::TrackedBall b;
        b.position_m = ball;
        b.visible = true;
        world.ball = b;
        ref.blue.goalkeeper = 0;
        ref.yellow.goalkeeper = 0;
        ref.blueTeamOnPositiveHalf = side == FieldSide::Positive;
    }
    MatchView view(double t) const
    {
        MatchView v;
        v.time_s = t;
        v.world = &world;
        v.field = &field;
        v.ourTeam = Team::Blue;
        v.ourSide = ourSide;
        v.mode = ref.command == Command::Stop ? GameMode::Stopped : ref.command == Command::Halt ? GameMode::Halted : GameMode::Running;
        v.referee = &ref;
        v.goalieId = 0;
        return v;
    }
    std::vector<RobotId> ours() const
    {
        std::vector<RobotId> ids;
        for (const auto &r : world.robots)
            if (r.robot.team == Team::Blue)
                ids.push_back(r.robot);
        return ids;
    }
};

// Body distance to the ball centre.
double bodyToBall(const Eigen::Vector2d &p, const Eigen::Vector2d &ball)
{
    return (p - ball).norm() - R;
}

double segmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

// Inside a defense area grown by m (x measured towards that goal).
bool nearDefenseArea(const FieldGeometry &f, const Eigen::Vector2d &p, double goalSign, double m)
{
    return goalSign * p.x() > f.halfLength() - f.defenseAreaDepth_m - m && std::abs(p.y()) < 0.5 * f.defenseAreaWidth_m + m;
}

} // namespace

class TestPlayPositions : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void setPiecesObeyTheRules_data()
    {
        QTest::addColumn<bool>("divisionA");
        QTest::addColumn<bool>("positive");
        QTest::addColumn<Command>("previous");
        QTest::addColumn<Command>("command");
        QTest::addColumn<Eigen::Vector2d>("ball");
        QTest::addColumn<bool>("baseline");
        const struct
        {
            const char *name;
            Command previous, command;
            Eigen::Vector2d ball;
        } cases[] = {
            {"stop, centre", Command::Halt, Command::Stop, {0.3, 0.4}},
            {"stop, near our area", Command::Halt, Command::Stop, {-3.0, 0.5}},
            {"stop, corner", Command::Halt, Command::Stop, {3.9, -2.7}},
            {"kickoff ours", Command::Stop, Command::PrepareKickoffBlue, {0.0, 0.0}},
            {"kickoff theirs", Command::Stop, Command::PrepareKickoffYellow, {0.0, 0.0}},
            {"kickoff theirs, started", Command::PrepareKickoffYellow, Command::NormalStart, {0.0, 0.0}},
            {"penalty ours", Command::Stop, Command::PreparePenaltyBlue, {2.0, 0.0}},
            {"penalty theirs", Command::Stop, Command::PreparePenaltyYellow, {-2.0, 0.0}},
            {"free kick theirs, midfield", Command::Stop, Command::DirectFreeYellow, {-0.5, 1.0}},
            {"free kick theirs, near our area", Command::Stop, Command::DirectFreeYellow, {-3.0, -1.3}},
            {"free kick ours, near their area", Command::Stop, Command::DirectFreeBlue, {3.0, 1.4}},
            {"placement theirs", Command::Stop, Command::BallPlacementYellow, {1.0, -1.0}},
            {"placement ours", Command::Stop, Command::BallPlacementBlue, {1.0, -1.0}},
        };
        for (const bool a : {false, true})
            for (const bool positive : {false, true})
                for (const bool baseline : {false, true})
                    for (const auto &c : cases) {
                        // Ball positions are given for our goal at −x (mirrored for +x).
                        Eigen::Vector2d ball = c.ball;
                        if (a)
                            ball *= 1.3;
                        if (positive)
                            ball.x() = -ball.x();
                        QTest::addRow("%s, %s, our goal %s, %s", c.name, a ? "A" : "B", positive ? "+x" : "-x",
                                      baseline ? "baseline" : "station")
                            << a << positive << c.previous << c.command << ball << baseline;
                    }
    }
    void setPiecesObeyTheRules()
    {
        QFETCH(bool, divisionA);
        QFETCH(bool, positive);
        QFETCH(Command, previous);
        QFETCH(Command, command);
        QFETCH(Eigen::Vector2d, ball);
        QFETCH(bool, baseline);
        const FieldGeometry f = divisionA ? FieldGeometry::divisionA() : FieldGeometry::divisionB();
        Scene scene(f, divisionA ? 11 : 6, ball, positive ? FieldSide::Positive : FieldSide::Negative);
        const Eigen::Vector2d designated = ball + Eigen::Vector2d(-1.2, 0.8) * (positive ? -1.0 : 1.0);
        scene.ref.designatedPosition_m = designated;
        MatchPlaybook book(baseline ? MatchPlaybook::Style::Baseline : MatchPlaybook::Style::Station);
        // The command before, then the one under test (a new counter).
        scene.ref.command = previous;
        scene.ref.commandCounter = 1;
        book.step(scene.view(0.0), scene.ours());
        scene.ref.command = command;
        scene.ref.commandCounter = 2;
        // A few frames (hysteresis settles; positions do not depend on time here).
        std::vector<RobotOrder> orders;
        for (int k = 0; k < 3; ++k)
            orders = book.step(scene.view(0.1 * k), scene.ours());

        const double s = positive ? 1.0 : -1.0; // our goal's side
        const double goalLine = s * f.halfLength();
        const PlayKind play = book.play();
        int kickers = 0;
        for (const RobotOrder &o : orders) {
            QVERIFY2(o.motion == RobotOrder::Motion::GoTo, qPrintable(QStringLiteral("blue%1 has no goal in %2").arg(o.robot.id).arg(playName(play))));
            const Eigen::Vector2d p = o.target_m;
            const bool goalie = o.role == Role::Goalie;
            const bool kicker = o.role == Role::Kicker || o.role == Role::Placer;
            kickers += kicker ? 1 : 0;
            const QString who = QStringLiteral("blue%1 (%2) at (%3, %4) in %5")
                                    .arg(o.robot.id)
                                    .arg(roleName(o.role))
                                    .arg(p.x(), 0, 'f', 3)
                                    .arg(p.y(), 0, 'f', 3)
                                    .arg(playName(play));
            // Always inside the field lines (the goalie's centre: it may touch its goal line) —
            // but a robot too close to the ball gets out first, into the run-off if that is the
            // way out (robotsNearTheBallGetStraightOut): inside the walls.
            // (At their placement: near the ball's way, kept kPlacementWayDistance_m.)
            const Eigen::Vector2d at = scene.world.robot(o.robot)->position_m;
            const Eigen::Vector2d way = designated - ball;
            const double u = std::clamp((at - ball).dot(way) / way.squaredNorm(), 0.0, 1.0);
            const bool escaping = (at - ball).norm() - R < 0.5 + MatchPlaybook::kEscapeMargin_m ||
                                  (play == PlayKind::PlacementTheirs &&
                                   (at - (ball + u * way)).norm() - R < MatchPlaybook::kPlacementWayDistance_m + MatchPlaybook::kEscapeMargin_m);
            const double lineX = escaping ? f.halfLength() + f.boundaryWidth_m : f.halfLength();
            const double lineY = escaping ? f.halfWidth() + f.boundaryWidth_m : f.halfWidth();
            QVERIFY2(std::abs(p.x()) <= lineX - (goalie ? 0.0 : R) + 1e-9 && std::abs(p.y()) <= lineY - R + 1e-9,
                     qPrintable(who));
            // Only the goalie in our defense area — and a robot too close to the
            // ball whose only way out crosses it (told so: the planner opens it) —;
            // nobody in theirs.
            if (!goalie && !(play == PlayKind::PlacementOurs && kicker) && !(escaping && o.mayEnterDefenseAreas))
                QVERIFY2(!nearDefenseArea(f, p, s, R), qPrintable(who));
            if (!(play == PlayKind::PlacementOurs && kicker) && !(play == PlayKind::FreeKickOurs && kicker))
                QVERIFY2(!nearDefenseArea(f, p, -s, R + (play == PlayKind::FreeKickOurs || play == PlayKind::FreeKickTheirs ? 0.2 : 0.0)), qPrintable(who));
            switch (command) {
            case Command::Stop:
            case Command::DirectFreeYellow:
                QVERIFY2(bodyToBall(p, ball) >= 0.5, qPrintable(who));
                break;
            case Command::PrepareKickoffBlue:
            case Command::PrepareKickoffYellow:
            case Command::NormalStart:
                // Own half, the whole body.
                QVERIFY2(s * p.x() >= R, qPrintable(who));
                if (!kicker)
                    QVERIFY2(p.norm() >= f.centerCircleRadius_m + R, qPrintable(who));
                else
                    QVERIFY2((p - ball).norm() > 0.0215 + 0.073, qPrintable(who)); // not touching the ball before the start
                if (command != Command::PrepareKickoffBlue)
                    QVERIFY2(bodyToBall(p, ball) >= 0.5, qPrintable(who));
                break;
            case Command::PreparePenaltyBlue:
                // We attack the goal at −s: "behind" the ball is towards our own goal.
                if (!kicker && !goalie)
                    QVERIFY2(-s * p.x() <= -s * ball.x() - 1.0 - R, qPrintable(who));
                break;
            case Command::PreparePenaltyYellow:
                if (goalie) {
                    // Touching our goal line, between the posts.
                    QVERIFY2(std::abs(p.x() - goalLine) <= R, qPrintable(who));
                    QVERIFY2(std::abs(p.y()) <= 0.5 * f.goalWidth_m, qPrintable(who));
                } else {
                    // They attack our goal: behind the ball is away from it.
                    QVERIFY2(s * p.x() <= s * ball.x() - 1.0 - R, qPrintable(who));
                }
                break;
            case Command::BallPlacementYellow:
                QVERIFY2(bodyToBall(p, ball) >= 0.5 && segmentDistance(p, ball, designated) - R >= 0.5, qPrintable(who));
                break;
            case Command::BallPlacementBlue:
                if (!kicker)
                    QVERIFY2(segmentDistance(p, ball, designated) - R >= 0.5, qPrintable(who));
                break;
            default:
                break;
            }
        }
        const bool needsKicker = command == Command::PrepareKickoffBlue || command == Command::PreparePenaltyBlue ||
                                 command == Command::DirectFreeBlue || command == Command::BallPlacementBlue;
        QCOMPARE(kickers, needsKicker ? 1 : 0);
        // The goalie is the referee's goalkeeper (blue0).
        QCOMPARE(orders.front().robot.id, 0);
        if (command != Command::BallPlacementBlue)
            QCOMPARE(orders.front().role, Role::Goalie);
    }

    // The referee's command → the play, in the same frame; a new command is
    // seen by its counter (the same command twice is a new one).
    void commandPicksPlay_data()
    {
        QTest::addColumn<Command>("previous");
        QTest::addColumn<Command>("command");
        QTest::addColumn<int>("play");
        const struct
        {
            Command previous, command;
            PlayKind play;
        } rows[] = {
            {Command::Stop, Command::Halt, PlayKind::Halt},
            {Command::Halt, Command::Stop, PlayKind::Stop},
            {Command::Stop, Command::ForceStart, PlayKind::Running},
            {Command::Stop, Command::PrepareKickoffBlue, PlayKind::KickoffOursPrepare},
            {Command::Stop, Command::PrepareKickoffYellow, PlayKind::KickoffTheirsPrepare},
            {Command::PrepareKickoffBlue, Command::NormalStart, PlayKind::KickoffOurs},
            {Command::PrepareKickoffYellow, Command::NormalStart, PlayKind::KickoffTheirs},
            {Command::Stop, Command::PreparePenaltyBlue, PlayKind::PenaltyOursPrepare},
            {Command::Stop, Command::PreparePenaltyYellow, PlayKind::PenaltyTheirsPrepare},
            {Command::PreparePenaltyBlue, Command::NormalStart, PlayKind::PenaltyOurs},
            {Command::PreparePenaltyYellow, Command::NormalStart, PlayKind::PenaltyTheirs},
            {Command::Stop, Command::NormalStart, PlayKind::Running},
            {Command::Stop, Command::DirectFreeBlue, PlayKind::FreeKickOurs},
            {Command::Stop, Command::DirectFreeYellow, PlayKind::FreeKickTheirs},
            {Command::Stop, Command::IndirectFreeYellow, PlayKind::FreeKickTheirs},
            {Command::Stop, Command::BallPlacementBlue, PlayKind::PlacementOurs},
            {Command::Stop, Command::BallPlacementYellow, PlayKind::PlacementTheirs},
            {Command::Stop, Command::TimeoutBlue, PlayKind::Timeout},
            {Command::Stop, Command::TimeoutYellow, PlayKind::Timeout},
            {Command::Stop, Command::GoalBlue, PlayKind::Stop},
        };
        for (const auto &r : rows)
            QTest::addRow("%s after %s", qPrintable(net::RefereeState::commandName(r.command)),
                          qPrintable(net::RefereeState::commandName(r.previous)))
                << r.previous << r.command << static_cast<int>(r.play);
    }
    void commandPicksPlay()
    {
        QFETCH(Command, previous);
        QFETCH(Command, command);
        QFETCH(int, play);
        for (const Team team : {Team::Blue, Team::Yellow}) {
            Scene scene(FieldGeometry::divisionB(), 6, {0.5, 0.5}, FieldSide::Negative);
            MatchPlaybook book;
            scene.ref.command = previous;
            scene.ref.commandCounter = 7;
            MatchView v = scene.view(0.0);
            v.ourTeam = team;
            book.step(v, scene.ours());
            // Our team yellow: "ours" and "theirs" swap.
            const auto mirrored = [&](Command c) {
                if (team == Team::Blue)
                    return c;
                const int i = static_cast<int>(c);
                if (c >= Command::PrepareKickoffYellow && c <= Command::BallPlacementBlue && c != Command::GoalYellow && c != Command::GoalBlue)
                    return static_cast<Command>(i % 2 == 0 ? i + 1 : i - 1);
                return c;
            };
            scene.ref.command = mirrored(previous);
            scene.ref.commandCounter = 7;
            book.clear();
            v = scene.view(0.0);
            v.ourTeam = team;
            book.step(v, scene.ours());
            scene.ref.command = mirrored(command);
            scene.ref.commandCounter = 8;
            v = scene.view(0.1);
            v.ourTeam = team;
            book.step(v, scene.ours());
            QCOMPARE(static_cast<int>(book.play()), play);
            QVERIFY(book.selector().changed());
        }
    }

    // The same command issued again is a new command (command_counter): a
    // free kick whose ball moved (→ running) starts over.
    void counterRestartsTheCommand()
    {
        Scene scene(FieldGeometry::divisionB(), 6, {0.5, 0.5}, FieldSide::Negative);
        MatchPlaybook book;
        scene.ref.command = Command::DirectFreeYellow;
        scene.ref.commandCounter = 3;
        book.step(scene.view(0.0), scene.ours());
        QCOMPARE(book.play(), PlayKind::FreeKickTheirs);
        scene.world.ball->position_m += Eigen::Vector2d(0.1, 0.0); // kicked: in play
        book.step(scene.view(0.1), scene.ours());
        QCOMPARE(book.play(), PlayKind::Running);
        scene.ref.commandCounter = 4; // the same command again
        book.step(scene.view(0.2), scene.ours());
        QCOMPARE(book.play(), PlayKind::FreeKickTheirs);
    }

    // A robot already too close to the ball (it dribbled the ball out, the
    // ball rolls at it) gets out first: to a point the rule allows, inside
    // the walls, never coming closer to the ball's way than it is — not
    // braking where it is because its spot lies past the ball.
    void robotsNearTheBallGetStraightOut_data()
    {
        QTest::addColumn<Eigen::Vector2d>("ball");
        QTest::addColumn<Eigen::Vector2d>("ballVelocity");
        QTest::addColumn<Eigen::Vector2d>("robot");
        QTest::addColumn<Command>("command");
        QTest::addColumn<bool>("boxed"); // deeper in a corner than the ball: no way out keeps its distance
        QTest::addColumn<bool>("divisionA");
        const Eigen::Vector2d still(0.0, 0.0);
        QTest::newRow("between the ball and the touch-line wall") << Eigen::Vector2d(3.227, -3.034) << still
                                                                  << Eigen::Vector2d(3.296, -3.135) << Command::Stop << false << false;
        QTest::newRow("between the ball and our goal line, beside our area")
            << Eigen::Vector2d(-4.112, 1.393) << still << Eigen::Vector2d(-4.355, 1.386) << Command::Stop << false << false;
        QTest::newRow("in a rolling ball's way") << Eigen::Vector2d(-1.0, 1.0) << Eigen::Vector2d(0.0, -1.5)
                                                 << Eigen::Vector2d(-0.95, -0.5) << Command::Stop << false << false;
        QTest::newRow("at the ball of their free kick") << Eigen::Vector2d(1.0, 0.5) << still << Eigen::Vector2d(1.12, 0.5)
                                                        << Command::DirectFreeYellow << false << false;
        QTest::newRow("in the corner behind the ball") << Eigen::Vector2d(4.45, -2.95) << still
                                                       << Eigen::Vector2d(4.6, -3.1) << Command::Stop << true << false;
        // Division A, a ball gone out over our goal line beside the goal: the robot at it in the run-off,
        // the wall 0.14 m behind, our defense area below (a1 of the matches). Every line
        // keeping its distance meets the wall or the area: the one coming least closer (1 cm).
        QTest::newRow("behind our goal line, beside the goal") << Eigen::Vector2d(-6.096, 2.296) << still
                                                               << Eigen::Vector2d(-6.163, 2.127) << Command::Stop << true << true;
        // Division A, the ball rolled out over their goal line beside their
        // area and came to rest against the robot standing there (a3 of the
        // matches, mirrored): the area above, the wall behind, the ball below.
        // The way out passes the ball along the area's side, a few mm closer
        // at first (within the dip the planner allows), and ends out of
        // the area's 0.2 m band; straight lines that keep the distance
        // exactly all meet the wall or the band.
        QTest::newRow("behind their goal line, beside their area, the ball against it")
            << Eigen::Vector2d(6.093, 2.160) << still << Eigen::Vector2d(6.101, 2.056) << Command::Stop << false << true;
    }
    void robotsNearTheBallGetStraightOut()
    {
        QFETCH(Eigen::Vector2d, ball);
        QFETCH(Eigen::Vector2d, ballVelocity);
        QFETCH(Eigen::Vector2d, robot);
        QFETCH(Command, command);
        QFETCH(bool, boxed);
        QFETCH(bool, divisionA);
        const FieldGeometry f = divisionA ? FieldGeometry::divisionA() : FieldGeometry::divisionB();
        Scene scene(f, 6, ball, FieldSide::Negative);
        scene.world.ball->velocity_mps = ballVelocity;
        for (auto &r : scene.world.robots)
            if (r.robot == RobotId{Team::Blue, 1})
                r.position_m = robot;
        // The ball's way: it rolls straight on at 0.5 m/s² until it rests
        // (the rows keep it off the walls).
        const double speed = ballVelocity.norm();
        const Eigen::Vector2d rest =
            speed > 0.0 ? Eigen::Vector2d(ball + ballVelocity.normalized() * speed * speed / (2.0 * 0.5)) : ball;
        const auto way = [&](const Eigen::Vector2d &p) { return segmentDistance(p, ball, rest) - R; };
        MatchPlaybook book;
        scene.ref.command = command;
        scene.ref.commandCounter = 1;
        const auto orders = book.step(scene.view(0.0), scene.ours());
        int escaping = 0;
        for (const RobotOrder &o : orders) {
            const Eigen::Vector2d from = scene.world.robot(o.robot)->position_m;
            const double gap0 = way(from);
            if (gap0 >= 0.5)
                continue;
            ++escaping;
            const Eigen::Vector2d to = o.target_m;
            const QString who = QStringLiteral("blue%1 from (%2, %3) to (%4, %5)")
                                    .arg(o.robot.id)
                                    .arg(from.x(), 0, 'f', 3)
                                    .arg(from.y(), 0, 'f', 3)
                                    .arg(to.x(), 0, 'f', 3)
                                    .arg(to.y(), 0, 'f', 3);
            QVERIFY2(way(to) >= 0.5, qPrintable(who));
            QVERIFY2(std::abs(to.x()) <= f.halfLength() + f.boundaryWidth_m - R &&
                         std::abs(to.y()) <= f.halfWidth() + f.boundaryWidth_m - R,
                     qPrintable(who));
            // Our area: no rule keeps robots off it, the planner's margin (0.05 m) does.
            if (o.role != Role::Goalie)
                QVERIFY2(!nearDefenseArea(f, to, -1.0, R + PlayGeometry::kOwnDefenseAreaPassMargin_m), qPrintable(who));
            QVERIFY2(!nearDefenseArea(f, to, 1.0, R + 0.2), qPrintable(who));
            for (int k = 1; k <= 200 && !(boxed && o.robot.id == 1); ++k) {
                const Eigen::Vector2d q = from + (to - from) * (k / 200.0);
                QVERIFY2(way(q) >= gap0 - MatchPlaybook::kEscapeDip_m - 1e-6,
                         qPrintable(who + QStringLiteral(": closer to the ball on the way")));
            }
        }
        QVERIFY(escaping >= 1); // blue1 at least
    }

    // STOP with the ball just out over our goal line beside our defense
    // area (b3 of the matches): blue1 between the ball and the area's
    // corner gets out along the area's edge, but teammates already clear
    // stand on that way, 0.75 m from the ball. They move on along it,
    // past its end (else blue1 brakes behind them, still too close, and
    // fouls when the grace ends).
    void aTeammateOnTheWayOutMakesWay()
    {
        const FieldGeometry f = FieldGeometry::divisionB();
        const Eigen::Vector2d ball(-4.704, 1.551);
        Scene scene(f, 6, ball, FieldSide::Negative);
        const std::map<int, Eigen::Vector2d> at{{0, {-4.313, -0.458}}, {1, {-4.466, 1.280}}, {2, {0.584, -0.600}},
                                                {3, {-3.994, 1.653}}, {4, {-3.684, 1.523}}, {5, {-3.960, 1.397}}};
        for (auto &r : scene.world.robots)
            if (r.robot.team == Team::Blue)
                r.position_m = at.at(r.robot.id);
        scene.ref.command = Command::Stop;
        scene.ref.commandCounter = 1;
        MatchPlaybook book;
        std::vector<RobotOrder> orders;
        for (int k = 0; k < 3; ++k)
            orders = book.step(scene.view(0.1 * k), scene.ours());
        const RobotOrder *out = nullptr;
        for (const RobotOrder &o : orders)
            if (o.robot == RobotId{Team::Blue, 1})
                out = &o;
        QVERIFY(out);
        const Eigen::Vector2d from = at.at(1), to = out->target_m;
        QVERIFY2((to - ball).norm() - R >= 0.5, qPrintable(QStringLiteral("to (%1, %2)").arg(to.x()).arg(to.y())));
        // Nobody's spot on blue1's way: bodies pass (2R) with the planner's 0.02 m.
        for (const RobotOrder &o : orders) {
            if (o.robot == out->robot)
                continue;
            const double d = segmentDistance(o.target_m, from, to);
            QVERIFY2(d >= 2.0 * R + 0.02, qPrintable(QStringLiteral("blue%1's spot (%2, %3) is %4 m from blue1's way to (%5, %6)")
                                                           .arg(o.robot.id)
                                                           .arg(o.target_m.x())
                                                           .arg(o.target_m.y())
                                                           .arg(d)
                                                           .arg(to.x())
                                                           .arg(to.y())));
            // …and still by the rule.
            QVERIFY((o.target_m - ball).norm() - R >= 0.5);
        }
    }

    // Yellow cards: more robots than max_allowed_bots — the extra ones leave
    // the field (their bodies beyond the touch line), the goalie stays.
    void substitutesLeaveTheField()
    {
        Scene scene(FieldGeometry::divisionB(), 6, {0.5, 0.5}, FieldSide::Negative);
        scene.ref.command = Command::Stop;
        scene.ref.blue.maxAllowedBots = 4;
        MatchPlaybook book;
        const auto orders = book.step(scene.view(0.0), scene.ours());
        int off = 0, on = 0;
        for (const auto &o : orders) {
            if (o.role == Role::Substitute) {
                ++off;
                QVERIFY(std::abs(o.target_m.y()) >= scene.field.halfWidth() + R);
            } else {
                ++on;
            }
        }
        QCOMPARE(off, 2);
        QCOMPARE(on, 4);
        QCOMPARE(orders.front().role, Role::Goalie);
    }

    // Our attacker, far from their goal, passes; the receiver (now holding the
    // ball, 4 m from an open goal) shoots. The playbook once kept the pass as
    // decided while "the attacker" held the ball, so the receiver passed to
    // itself, turning on the spot with the ball (b3 of the matches: 130 s).
    void theReceiverOfAPassDecidesAfresh()
    {
        const FieldGeometry f = FieldGeometry::divisionB();
        const double contact = RobotSpec().frontDistance_m + 0.0215;
        Scene scene(f, 0, {-2.0, 0.0}, FieldSide::Negative); // we attack +x
        const auto robot = [](int id, const Eigen::Vector2d &p, double heading) {
            tracking::TrackedRobot r;
            r.robot = {Team::Blue, id};
            r.position_m = p;
            r.orientation_rad = heading;
            r.visible = true;
            return r;
        };
        // Division B: goalie, attacker, two defenders (3, 4 at our area), two supporters (2, 5).
        scene.world.robots = {robot(0, {-4.3, 0.0}, 0.0),  robot(1, {-2.0 - contact - 0.3, 0.0}, 0.0),
                              robot(2, {0.5, 0.8}, M_PI),  robot(3, {-3.3, 0.6}, 0.0),
                              robot(4, {-3.3, -0.6}, 0.0), robot(5, {-0.5, -2.2}, 0.0)};
        tracking::TrackedRobot keeper = robot(0, {4.4, 0.0}, M_PI);
        keeper.robot.team = Team::Yellow;
        scene.world.robots.push_back(keeper);
        scene.ref.command = Command::ForceStart;
        MatchPlaybook book;
        const auto orderOf = [](const std::vector<RobotOrder> &orders, int id) {
            return *std::find_if(orders.begin(), orders.end(), [&](const RobotOrder &o) { return o.robot.id == id; });
        };
        // 6.5 m from their goal (beyond 0.6 of the field's length), robot 1 on its way to the ball: it will pass.
        auto orders = book.step(scene.view(0.0), scene.ours());
        QCOMPARE(orderOf(orders, 1).skill, SkillKind::Pass);
        // The pass arrives: robot 2 holds the ball facing the other way, robot 1 is far off.
        scene.world.robots[1].position_m = {-3.0, -2.0};
        scene.world.robots[2].position_m = {0.5 + contact, 0.8};
        scene.world.ball->position_m = {0.5, 0.8};
        for (int k = 1; k <= 20; ++k)
            orders = book.step(scene.view(0.02 * k), scene.ours());
        QCOMPARE(orderOf(orders, 2).role, Role::Attacker);
        QCOMPARE(orderOf(orders, 2).skill, SkillKind::Shoot);
    }
};

QTEST_APPLESS_MAIN(TestPlayPositions)
#include "tst_playpositions.moc"
