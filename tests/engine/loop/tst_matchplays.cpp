// The match AI in the engine (EngineConfig::playbook station / baseline),
// the simulator with the robots' firmware, virtual time: every referee
// command is answered by the right play in the first frame after it; the
// robots end where the rule wants them (checked on the simulator's truth by
// geometry); STOP is kept at ≤ 1.5 m/s and 0.5 m; our ball placement puts
// the ball within 0.15 m and the placer leaves; penalties both ways; roles
// do not flicker; the operator's intents win for the robots they name.
#include "../../common/MatchRig.h"

#include <QtTest>

#include <cmath>
#include <map>

using namespace ssl;
using namespace ssl::ai;
using ssl::testing::MatchRig;
using Command = net::RefereeState::Command;

Q_DECLARE_METATYPE(Command)
Q_DECLARE_METATYPE(Eigen::Vector2d)

namespace {
constexpr double R = RobotSpec::kSslRadius_m;

// Six of ours spread over our half (goal at −x), six opponents in theirs.
std::vector<MatchRig::Robot> sixAside(double scale = 1.0)
{
    std::vector<MatchRig::Robot> r;
    const Eigen::Vector2d ours[] = {{-4.0, 0.0}, {-2.5, -1.5}, {-2.5, 1.5}, {-1.0, -0.5}, {-0.8, 1.0}, {-1.5, -2.2}};
    const Eigen::Vector2d theirs[] = {{4.0, 0.0}, {2.5, 1.5}, {2.5, -1.5}, {1.0, 0.5}, {0.8, -1.0}, {1.5, 2.2}};
    for (int i = 0; i < 6; ++i) {
        r.push_back({{Team::Blue, i}, ours[i] * scale, 0.0});
        r.push_back({{Team::Yellow, i}, theirs[i] * scale, kPi});
    }
    return r;
}

double bodyToBall(const Eigen::Vector2d &p, const Eigen::Vector2d &ball)
{
    return (p - ball).norm() - R;
}
} // namespace

class TestMatchPlays : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // The referee's command → the play in the snapshot of the first frame after it.
    void commandAnsweredWithinOneFrame()
    {
        MatchRig rig(sixAside(), {0.5, 0.3}, loop::Playbook::Station);
        rig.engine->runFor(0.3);
        QCOMPARE(rig.engine->snapshot()->play, PlayKind::Running); // no referee: the game runs
        const struct
        {
            Command command;
            PlayKind play;
        } sequence[] = {
            {Command::Halt, PlayKind::Halt},
            {Command::Stop, PlayKind::Stop},
            {Command::PrepareKickoffBlue, PlayKind::KickoffOursPrepare},
            {Command::NormalStart, PlayKind::KickoffOurs},
            {Command::Stop, PlayKind::Stop},
            {Command::PrepareKickoffYellow, PlayKind::KickoffTheirsPrepare},
            {Command::NormalStart, PlayKind::KickoffTheirs},
            {Command::Stop, PlayKind::Stop},
            {Command::DirectFreeYellow, PlayKind::FreeKickTheirs},
            {Command::Stop, PlayKind::Stop},
            {Command::BallPlacementYellow, PlayKind::PlacementTheirs},
            {Command::BallPlacementBlue, PlayKind::PlacementOurs},
            {Command::PreparePenaltyYellow, PlayKind::PenaltyTheirsPrepare},
            {Command::NormalStart, PlayKind::PenaltyTheirs},
            {Command::TimeoutBlue, PlayKind::Timeout},
            {Command::ForceStart, PlayKind::Running},
            {Command::Halt, PlayKind::Halt},
        };
        for (const auto &s : sequence) {
            const std::uint64_t cycle = rig.engine->snapshot()->cycle;
            rig.referee(s.command, Eigen::Vector2d(1.0, 1.0));
            // Frame by frame (60 Hz), one physics step at a time: the first new snapshot.
            rig.runUntil(0.1, [&] { return rig.engine->snapshot()->cycle > cycle; });
            QCOMPARE(rig.engine->snapshot()->cycle, cycle + 1);
            QVERIFY2(rig.engine->snapshot()->play == s.play,
                     qPrintable(QStringLiteral("%1: %2").arg(net::RefereeState::commandName(s.command),
                                                             playName(rig.engine->snapshot()->play))));
            rig.engine->runFor(0.2);
        }
    }

    // After each set piece's command the robots get where the rule wants them
    // (the truth after 4 s), and under STOP none goes faster than 1.5 m/s.
    void robotsEndWhereTheRuleSays_data()
    {
        QTest::addColumn<Command>("command");
        QTest::addColumn<bool>("baseline");
        for (const bool baseline : {false, true}) {
            const char *b = baseline ? "baseline" : "station";
            QTest::addRow("STOP, %s", b) << Command::Stop << baseline;
            QTest::addRow("PREPARE_KICKOFF_BLUE, %s", b) << Command::PrepareKickoffBlue << baseline;
            QTest::addRow("PREPARE_KICKOFF_YELLOW, %s", b) << Command::PrepareKickoffYellow << baseline;
            QTest::addRow("DIRECT_FREE_YELLOW, %s", b) << Command::DirectFreeYellow << baseline;
            QTest::addRow("BALL_PLACEMENT_YELLOW, %s", b) << Command::BallPlacementYellow << baseline;
            QTest::addRow("PREPARE_PENALTY_YELLOW, %s", b) << Command::PreparePenaltyYellow << baseline;
            QTest::addRow("PREPARE_PENALTY_BLUE, %s", b) << Command::PreparePenaltyBlue << baseline;
        }
    }
    void robotsEndWhereTheRuleSays()
    {
        QFETCH(Command, command);
        QFETCH(bool, baseline);
        const bool kickoff = command == Command::PrepareKickoffBlue || command == Command::PrepareKickoffYellow;
        const bool penaltyTheirs = command == Command::PreparePenaltyYellow;
        const bool penaltyOurs = command == Command::PreparePenaltyBlue;
        // The ball where the game controller would have put it.
        const Eigen::Vector2d ball = kickoff ? Eigen::Vector2d(0.0, 0.0)
                                     : penaltyTheirs ? Eigen::Vector2d(-2.0, 0.0)
                                     : penaltyOurs   ? Eigen::Vector2d(2.0, 0.0)
                                                     : Eigen::Vector2d(-1.2, 0.6);
        MatchRig rig(sixAside(), ball, baseline ? loop::Playbook::Baseline : loop::Playbook::Station);
        rig.engine->runFor(0.2);
        const Eigen::Vector2d designated(0.5, -1.0);
        rig.referee(command, designated);
        double fastestInStop = 0.0;
        rig.runUntil(4.0, [&] {
            if (command == Command::Stop)
                for (const auto &r : rig.session->truth().robots)
                    if (r.robot.team == Team::Blue)
                        fastestInStop = std::max(fastestInStop, r.velocity_mps.norm());
            return false;
        });
        const auto snap = rig.engine->snapshot();
        const FieldGeometry f = FieldGeometry::divisionB();
        const Eigen::Vector2d b = rig.ball().head<2>();
        QVERIFY2((b - ball).norm() < 0.05, "our robots moved the ball");
        for (const auto &r : rig.session->truth().robots) {
            if (r.robot.team != Team::Blue)
                continue;
            const Eigen::Vector2d p = r.position_m;
            const loop::RobotStatus *st = snap->robot(r.robot);
            QVERIFY(st && st->task == loop::TaskKind::Play);
            const bool goalie = st->role == Role::Goalie;
            const bool kicker = st->role == Role::Kicker;
            const QString who = QStringLiteral("blue%1 (%2, %3) at (%4, %5)")
                                    .arg(r.robot.id)
                                    .arg(roleName(st->role), skillName(st->skill))
                                    .arg(p.x(), 0, 'f', 3)
                                    .arg(p.y(), 0, 'f', 3);
            switch (command) {
            case Command::Stop:
            case Command::DirectFreeYellow:
                QVERIFY2(bodyToBall(p, b) >= 0.5, qPrintable(who));
                break;
            case Command::BallPlacementYellow: {
                const Eigen::Vector2d ab = designated - b;
                const double t = std::clamp((p - b).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
                QVERIFY2((p - (b + t * ab)).norm() - R >= 0.5, qPrintable(who));
                break;
            }
            case Command::PrepareKickoffBlue:
            case Command::PrepareKickoffYellow:
                QVERIFY2(p.x() <= -R, qPrintable(who)); // our half (−x), the whole body
                if (!kicker)
                    QVERIFY2(p.norm() >= f.centerCircleRadius_m + R, qPrintable(who));
                if (command == Command::PrepareKickoffYellow)
                    QVERIFY2(bodyToBall(p, b) >= 0.5, qPrintable(who));
                break;
            case Command::PreparePenaltyYellow:
                if (goalie) // touching our goal line (x = −4.5), between the posts
                    QVERIFY2(std::abs(p.x() + f.halfLength()) <= R && std::abs(p.y()) < 0.5 * f.goalWidth_m, qPrintable(who));
                else // ≥ 1 m behind the ball, away from our goal
                    QVERIFY2(p.x() >= b.x() + 1.0 + R, qPrintable(who));
                break;
            case Command::PreparePenaltyBlue:
                if (!kicker && !goalie)
                    QVERIFY2(p.x() <= b.x() - 1.0 - R, qPrintable(who));
                if (kicker) // behind the ball facing the goal, not touching it
                    QVERIFY2(p.x() < b.x() && (p - b).norm() < 0.4 && (p - b).norm() > 0.073 + 0.0215 + 0.01, qPrintable(who));
                break;
            default:
                break;
            }
        }
        if (command == Command::Stop) {
            qInfo("fastest of ours in STOP: %.3f m/s (truth)", fastestInStop);
            QVERIFY2(fastestInStop <= 1.5, qPrintable(QString::number(fastestInStop)));
        }
    }

    // STOP and free kicks (ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA): two of ours caught
    // in their defense area (Division A: x ≥ 4.2 m, |y| ≤ 1.8 m; running play
    // took them there, a3 of the matches: at their goal line) are out of its
    // 0.2 m band (body, to the area's rectangle) within the rules' 2 s and stay
    // out while the ball has not moved.
    void outOfTheirDefenseAreaWithinTheGrace_data()
    {
        QTest::addColumn<Command>("command");
        QTest::newRow("STOP") << Command::Stop;
        QTest::newRow("DIRECT_FREE_BLUE") << Command::DirectFreeBlue;
        QTest::newRow("DIRECT_FREE_YELLOW") << Command::DirectFreeYellow;
    }
    void outOfTheirDefenseAreaWithinTheGrace()
    {
        QFETCH(Command, command);
        const FieldGeometry field = FieldGeometry::divisionA();
        std::vector<MatchRig::Robot> robots = sixAside(4.0 / 3.0);
        robots[2].position_m = {5.95, 0.55}; // blue 1: at their goal line, in front of the goal
        robots[4].position_m = {4.4, 1.6};   // blue 2: just inside the area's corner
        const Eigen::Vector2d ball(3.0, 3.0);
        MatchRig rig(robots, ball, loop::Playbook::Station, field);
        rig.engine->runFor(0.2);
        rig.referee(command);
        const double start = rig.time();
        const auto areaGap = [](const Eigen::Vector2d &p) {
            const double dx = p.x() < 4.2 ? 4.2 - p.x() : p.x() > 6.0 ? p.x() - 6.0 : 0.0;
            const double dy = std::max(0.0, std::abs(p.y()) - 1.8);
            return std::hypot(dx, dy) - R;
        };
        double closest = 1e9;
        QString who;
        rig.runUntil(4.0, [&] {
            if (rig.time() - start < 2.0 || (rig.ball().head<2>() - ball).norm() > 0.05)
                return false;
            for (const auto &r : rig.session->truth().robots)
                if (r.robot.team == Team::Blue && areaGap(r.position_m) < closest) {
                    closest = areaGap(r.position_m);
                    who = QStringLiteral("blue%1 at (%2, %3), %4 s")
                              .arg(r.robot.id)
                              .arg(r.position_m.x(), 0, 'f', 3)
                              .arg(r.position_m.y(), 0, 'f', 3)
                              .arg(rig.time() - start, 0, 'f', 2);
                }
            return false;
        });
        qInfo("closest to their defense area after 2 s: %.3f m (%s)", closest, qPrintable(who));
        QVERIFY2(closest >= 0.2, qPrintable(who));
    }

    // Our ball placement: the ball ends within 0.15 m of the designated
    // position, at rest, and every robot of ours leaves it 0.5 m (the rule's
    // distance before the game goes on).
    void ourBallPlacement_data()
    {
        QTest::addColumn<Eigen::Vector2d>("from");
        QTest::addColumn<Eigen::Vector2d>("to");
        QTest::newRow("across midfield") << Eigen::Vector2d(-1.0, 1.5) << Eigen::Vector2d(1.0, -0.5);
        QTest::newRow("out of a corner") << Eigen::Vector2d(4.3, 2.8) << Eigen::Vector2d(3.6, 2.1);
        QTest::newRow("short") << Eigen::Vector2d(0.5, 0.0) << Eigen::Vector2d(0.3, 0.3);
        // Out over a line and resting against the wall (3.3 m, 4.8 m): nobody gets behind it,
        // the free kick's spot is 0.2 m inside the lines.
        QTest::newRow("off the touch-line wall") << Eigen::Vector2d(1.0, 3.3 - 0.0215) << Eigen::Vector2d(0.8, 2.8);
        QTest::newRow("off the goal-line wall, in the corner")
            << Eigen::Vector2d(4.8 - 0.0215, -2.7) << Eigen::Vector2d(4.3, -2.8);
        // Inside a defense area (x beyond 3.5 m, |y| < 1 m): the rules let the placer in, to
        // the free kick's spot 1 m outside it. Theirs has their keeper in it; ours is our goalie's.
        // b5 of the matches: the placer never got it onto its dribbler while the safety stage kept
        // the body 0.05 m off the wall (the ball is gripped only with the centre ≤ 0.105 m from it).
        QTest::newRow("at the goal-line wall, near the touch line")
            << Eigen::Vector2d(4.8 - 0.0215, 2.757) << Eigen::Vector2d(4.3, 2.8);
        QTest::newRow("at the goal-line wall, the other touch line") << Eigen::Vector2d(4.8 - 0.0215, -2.757)
                                                                      << Eigen::Vector2d(4.3, -2.8);
        QTest::newRow("out of their defense area") << Eigen::Vector2d(3.8, -0.7) << Eigen::Vector2d(2.4, -0.8);
        QTest::newRow("out of our defense area") << Eigen::Vector2d(-3.9, 0.6) << Eigen::Vector2d(-2.4, 0.8);
        // b5 of the matches: on our goal line between the posts (not over it: no goal).
        QTest::newRow("on our goal line") << Eigen::Vector2d(-4.49, -0.38) << Eigen::Vector2d(0.38, -2.8);
        // After a goal the ball rests inside the goal (its foam stops it: the back
        // wall's inner face is 0.18 m behind the line, the sides 0.5 m off the axis),
        // and the kickoff's spot is the centre.
        QTest::newRow("inside their goal, at the back wall") << Eigen::Vector2d(4.68 - 0.0215, 0.1) << Eigen::Vector2d(0.0, 0.0);
        QTest::newRow("inside our goal, near a side wall") << Eigen::Vector2d(-4.6, -0.45) << Eigen::Vector2d(0.0, 0.0);
        // a2, a4 of the matches (Division A, scaled): bounced back out of the goal, in front of its line.
        QTest::newRow("in front of our goal, beside the post") << Eigen::Vector2d(-4.19, -0.6) << Eigen::Vector2d(0.0, 0.0);
        QTest::newRow("in front of our goal, at the keeper") << Eigen::Vector2d(-4.26, -0.3) << Eigen::Vector2d(0.0, 0.0);
        // Station against itself, seeds 5 and 8: over the touch line, near and at the wall.
        QTest::newRow("over the touch line, 3 cm off the wall") << Eigen::Vector2d(-1.85, 3.2484) << Eigen::Vector2d(-1.97, 2.8);
        QTest::newRow("over the touch line, 0.2 m off the wall") << Eigen::Vector2d(2.49, 3.10) << Eigen::Vector2d(2.48, 2.8);
        // b2: behind the goal line in the corner.
        QTest::newRow("behind our goal line, in the corner") << Eigen::Vector2d(-4.58, -3.17) << Eigen::Vector2d(-4.3, -2.8);
        // b2 (session 12): in their defense area, 1.5 cm in front of their goal's post: the
        // capture target (3 cm into the ball) lay within the planner's clearance of the post.
        QTest::newRow("at their post, in their area") << Eigen::Vector2d(4.463, 0.501) << Eigen::Vector2d(4.3, 2.8);
    }
    void ourBallPlacement()
    {
        QFETCH(Eigen::Vector2d, from);
        QFETCH(Eigen::Vector2d, to);
        MatchRig rig(sixAside(), from, loop::Playbook::Station);
        rig.engine->runFor(0.2);
        rig.referee(Command::BallPlacementBlue, to);
        const double start = rig.time();
        double placedAt = -1.0;
        const bool done = rig.runUntil(30.0, [&] {
            const Eigen::Vector2d b = rig.ball().head<2>();
            const bool ok = (b - to).norm() <= 0.15 && rig.ballVelocity().norm() < 0.05;
            double nearest = 1e9;
            for (const auto &r : rig.session->truth().robots)
                if (r.robot.team == Team::Blue)
                    nearest = std::min(nearest, bodyToBall(r.position_m, b));
            if (ok && placedAt < 0.0)
                placedAt = rig.time() - start;
            return ok && nearest >= 0.5;
        });
        QVERIFY2(done, qPrintable(QStringLiteral("ball at (%1, %2)").arg(rig.ball().x()).arg(rig.ball().y())));
        qInfo("placed %.2f m in %.2f s, robots clear after %.2f s, %.3f m off", (to - from).norm(), placedAt,
              rig.time() - start, (rig.ball().head<2>() - to).norm());
        QVERIFY((rig.ball().head<2>() - to).norm() <= 0.15);
    }

    // Their penalty, our goalie: on the goal line until the kick, then it
    // blocks the shot (a scripted kicker of theirs kicks at 5 m/s from 4 m).
    void penaltyShotAgainstOurGoalie_data()
    {
        QTest::addColumn<double>("aimY");
        QTest::newRow("centre") << 0.0;
        QTest::newRow("left half") << 0.25;
        QTest::newRow("right half") << -0.25;
    }
    void penaltyShotAgainstOurGoalie()
    {
        QFETCH(double, aimY);
        const Eigen::Vector2d mark(-0.5, 0.0); // 4 m from our goal line
        std::vector<MatchRig::Robot> robots{{{Team::Blue, 0}, {-4.0, 0.8}, 0.0},
                                            {{Team::Blue, 1}, {-2.0, 1.0}, 0.0},
                                            {{Team::Yellow, 0}, {mark.x() + 0.2, 0.0}, kPi}};
        MatchRig rig(robots, mark, loop::Playbook::Station);
        rig.engine->runFor(0.2);
        rig.referee(Command::PreparePenaltyYellow);
        rig.engine->runFor(3.0);
        const auto goalie = [&] { return rig.robot({Team::Blue, 0}).position(); };
        QVERIFY2(std::abs(goalie().x() + 4.5) <= R, qPrintable(QString::number(goalie().x())));
        rig.referee(Command::NormalStart);
        rig.engine->runFor(0.3);
        // Until the kick the goalie stays on the line (the play knows the ball has not moved).
        QVERIFY(std::abs(goalie().x() + 4.5) <= R);
        // Their kicker: straight at (−4.5, aimY), 5 m/s, from the mark.
        const Eigen::Vector2d dir = (Eigen::Vector2d(-4.5, aimY) - mark).normalized();
        rig.session->placeBall(mark, dir * 5.0);
        bool goal = false;
        rig.runUntil(2.0, [&] {
            const Eigen::Vector3d b = rig.ball();
            goal = goal || (b.x() < -4.5 - 0.0215 && std::abs(b.y()) < 0.5);
            return goal || (rig.ballVelocity().head<2>().dot(dir) < 0.0); // bounced back off the goalie
        });
        QVERIFY2(!goal, qPrintable(QStringLiteral("aim %1: goal").arg(aimY)));
    }

    // Our penalty: the kicker waits behind the ball, then shoots at the
    // open part of the goal past a keeper standing at the centre: a goal.
    void ourPenaltyScoresPastAStillKeeper()
    {
        const Eigen::Vector2d mark(0.5, 0.0); // 4 m from their goal line (x = +4.5)
        std::vector<MatchRig::Robot> robots{{{Team::Blue, 0}, {-4.0, 0.0}, 0.0},
                                            {{Team::Blue, 1}, {-1.0, 1.0}, 0.0},
                                            {{Team::Yellow, 0}, {4.45, 0.0}, kPi}};
        MatchRig rig(robots, mark, loop::Playbook::Station);
        rig.engine->runFor(0.2);
        rig.referee(Command::PreparePenaltyBlue);
        rig.engine->runFor(3.0);
        QCOMPARE(rig.engine->snapshot()->robot({Team::Blue, 1})->role, Role::Kicker);
        QCOMPARE(rig.kicks({Team::Blue, 1}), 0u); // not before NORMAL_START
        rig.referee(Command::NormalStart);
        bool goal = false;
        rig.runUntil(6.0, [&] {
            const Eigen::Vector3d b = rig.ball();
            goal = b.x() > 4.5 + 0.0215 && std::abs(b.y()) < 0.5;
            return goal;
        });
        QVERIFY2(goal, qPrintable(QStringLiteral("ball at (%1, %2)").arg(rig.ball().x()).arg(rig.ball().y())));
    }

    // In the running game the roles stay put while nothing changes much:
    // a ball rolling slowly past six robots for 3 s, each robot's role may
    // change a few times at most (never frame by frame).
    void rolesDoNotFlicker()
    {
        MatchRig rig(sixAside(), {-0.5, -2.0}, loop::Playbook::Station);
        // Opponents far away (the play is ours alone).
        for (int i = 0; i < 6; ++i)
            rig.session->placeRobot({Team::Yellow, i}, {3.5, -2.5 + i}, kPi);
        rig.engine->runFor(0.2);
        rig.session->placeBall({-0.5, -2.0}, {0.0, 0.6});
        std::map<int, Role> last;
        std::map<int, int> changes;
        std::uint64_t cycle = 0;
        rig.runUntil(3.0, [&] {
            const auto s = rig.engine->snapshot();
            if (s->cycle == cycle)
                return false;
            cycle = s->cycle;
            for (const auto &r : s->robots) {
                auto it = last.find(r.robot.id);
                if (it != last.end() && it->second != r.role)
                    ++changes[r.robot.id];
                last[r.robot.id] = r.role;
            }
            return false;
        });
        int total = 0;
        for (const auto &[id, n] : changes) {
            qInfo("blue%d: %d role changes", id, n);
            QVERIFY(n <= 3);
            total += n;
        }
        QVERIFY(total <= 8);
        QCOMPARE(last[0], Role::Goalie);
    }

    // The operator's intents win: a robot sent somewhere goes there whatever
    // the play; given back (idle), the play drives it again.
    void operatorOverridesThePlay()
    {
        MatchRig rig(sixAside(), {0.5, 0.3}, loop::Playbook::Station);
        rig.engine->runFor(0.2);
        const RobotId r3{Team::Blue, 3};
        rig.engine->setIntent(loop::GoToIntent{r3, {{-3.0, 2.5}, std::nullopt}});
        rig.engine->runFor(3.0);
        auto s = rig.engine->snapshot();
        QCOMPARE(s->robot(r3)->task, loop::TaskKind::GoTo);
        QCOMPARE(s->robot(r3)->role, Role::None);
        QVERIFY((rig.robot(r3).position() - Eigen::Vector2d(-3.0, 2.5)).norm() < 0.05);
        QCOMPARE(s->robot({Team::Blue, 2})->task, loop::TaskKind::Play);
        rig.engine->setIntent(loop::IdleIntent{r3});
        rig.engine->runFor(0.1);
        s = rig.engine->snapshot();
        QCOMPARE(s->robot(r3)->task, loop::TaskKind::Play);
        QVERIFY(s->robot(r3)->role != Role::None);
        // The operator's HALT stops everyone, whatever the playbook.
        rig.engine->setIntent(loop::HaltIntent{});
        rig.engine->runFor(0.1);
        QCOMPARE(rig.engine->snapshot()->play, PlayKind::Halt);
        for (const auto &r : rig.engine->snapshot()->robots)
            QVERIFY(r.command && r.command->halt);
    }
};

QTEST_MAIN(TestMatchPlays)
#include "tst_matchplays.moc"
