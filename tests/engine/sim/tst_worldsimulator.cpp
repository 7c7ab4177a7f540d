// The built-in simulator's world: robots running their real firmware, moved
// through their tyres; ball; collisions; radio. Expectations are derived in
// this file from the physics parameters (traction limit, restitution, rolling
// friction) or from an independent run of the firmware alone.
#include "sim/ScenarioFile.h"
#include "net/StationRadioFrames.h"
#include "sim/WorldSimulator.h"

#include "firmware/protocol/Message.h"
#include "firmware/protocol/Telemetry.h"
#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeReceivePacket.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <map>

using namespace ssl;
using namespace ssl::sim;

namespace {

constexpr double kDeg = M_PI / 180.0;
const double kPsi[4] = {157.0 * kDeg, 225.0 * kDeg, 315.0 * kDeg, 23.0 * kDeg}; // thesis Table 5.1

std::vector<uint8_t> commandFrame(RobotId id, double vx, double vy, double omega, uint16_t seq, uint16_t kick = 0,
                                  uint16_t dribbler = 0)
{
    return net::StationRadioFrames::transmitRequest(net::StationRadioFrames::velocityCommand(id, vx, vy, omega, seq, kick, dribbler),
                                               WorldSimulator::moduleAddress(id));
}

// Drives one robot with a constant command at 100 Hz for `duration`.
void drive(WorldSimulator &w, RobotId id, double vx, double vy, double omega, double duration, uint16_t kick = 0,
           uint16_t dribbler = 0)
{
    static uint16_t seq = 0;
    const auto steps = static_cast<int>(std::lround(duration / w.config().physicsStep_s));
    for (int k = 0; k < steps; ++k) {
        if (k % 10 == 0) {
            const auto f = commandFrame(id, vx, vy, omega, seq++, kick, dribbler);
            w.stationTransmit(f.data(), f.size());
        }
        w.step();
    }
}

// Ramps the command from 0 to (vx, vy, ω) over `ramp` seconds, then holds it until `duration`:
// what a match loop with acceleration limits sends, keeping the tyres out of slip.
void driveRamped(WorldSimulator &w, RobotId id, double vx, double vy, double omega, double ramp, double duration)
{
    static uint16_t seq = 1000;
    const auto steps = static_cast<int>(std::lround(duration / w.config().physicsStep_s));
    for (int k = 0; k < steps; ++k) {
        if (k % 10 == 0) {
            const double f = std::min(1.0, k * w.config().physicsStep_s / ramp);
            const auto frame = commandFrame(id, f * vx, f * vy, f * omega, seq++);
            w.stationTransmit(frame.data(), frame.size());
        }
        w.step();
    }
}

WorldSimulatorConfig quietRadio()
{
    WorldSimulatorConfig c;
    c.radio.latency_s = 0.002;
    c.radio.jitter_s = 0.0;
    return c;
}

// Telemetry reaching the station, decoded.
class TelemetryCollector final : public fw::XBeeFrameHandler
{
public:
    std::vector<fw::Telemetry> received;
    void onFrame(const uint8_t *data, size_t length) override
    {
        fw::XBeeReceivePacket p;
        if (!fw::decodeReceivePacket(data, length, p))
            return;
        fw::Telemetry t;
        if (fw::parseMessage(p.rfData, p.rfLength, t) == fw::ParseStatus::Ok)
            received.push_back(t);
    }
};

} // namespace

class TestWorldSimulator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void oneMetrePerSecondIsTractionLimited()
    {
        // Driving along x the four tyres push with at most μMg/4 each, along cos ψ, against
        // the body drag c v that balances full traction at the top speed:
        //   a(v) = A (1 − v / v_top),  A = (μ g / 4) Σ |cos ψi|,
        // so the time to 90 % of 1 m/s is ∫₀^0.9 dv / a(v) (the wheels themselves reach
        // their speed in ~30 ms, faster than the body can follow).
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 0};
        w.addRobot(id, {0.0, 0.0}, 0.0);
        const RobotPhysicsParams p;
        auto accel = [&](double v) {
            double sumCos = 0.0;
            for (double psi : kPsi)
                sumCos += std::abs(std::cos(psi));
            return p.frictionCoefficient * 9.81 / 4.0 * sumCos * (1.0 - v / p.topSpeed_mps);
        };
        double predicted = 0.0;
        for (double v = 0.0; v < 0.9; v += 1e-4)
            predicted += 1e-4 / accel(v + 5e-5);
        double t90 = NAN;
        for (int k = 0; k < 600 && std::isnan(t90); ++k) {
            drive(w, id, 1.0, 0.0, 0.0, 0.001);
            if (w.truth().robots[0].velocity_mps.x() >= 0.9)
                t90 = w.time();
        }
        const double radioDelay = 0.002 + 0.002; // latency + the firmware's next control period
        qInfo("t90 predicted %.1f ms (+%.0f ms radio), simulated %.1f ms", predicted * 1e3, radioDelay * 1e3, t90 * 1e3);
        QVERIFY(std::abs(t90 - (predicted + radioDelay)) < 0.010);
        QVERIFY(w.robot(id)->peakAcceleration() <= accel(0.0) + 1e-6); // never beyond the traction limit
        drive(w, id, 1.0, 0.0, 0.0, 0.5);
        QVERIFY(std::abs(w.truth().robots[0].velocity_mps.x() - 1.0) < 0.01);
    }

    void drivesWithoutRotating()
    {
        // thesis 5.2.3: the mixer's κ makes pure translation rotation-free — as long as
        // the tyres grip. Commands ramped at 2 m/s² (a match loop's acceleration limit)
        // keep every wheel below its friction limit. Along x the robot then holds its
        // heading exactly. In other directions the slip the tyres need to push against the
        // body drag couples into yaw, because this wheel layout is not symmetric front to
        // back (Σ sin ψ = −0.63 ≠ 0): a slow turn, under 3° in 1.5 s at 1 m/s, which the
        // match loop's heading control removes (and a known limit of this tyre model).
        for (const double heading : {0.0, 90.0, 45.0, -120.0}) {
            WorldSimulator w(quietRadio());
            const RobotId id{Team::Blue, 3};
            w.addRobot(id, {0.0, 0.0}, 0.3);
            const double vx = std::cos(heading * kDeg), vy = std::sin(heading * kDeg);
            driveRamped(w, id, vx, vy, 0.0, 0.5, 1.5);
            const RobotTruth t = w.truth().robots[0];
            const double turned = std::abs(std::remainder(t.orientation_rad - 0.3, 2 * M_PI));
            QVERIFY2(turned < (heading == 0.0 ? 0.05 : 3.0) * kDeg,
                     qPrintable(QString("heading %1: turned %2°").arg(heading).arg(turned / kDeg)));
            // Speed: the commanded one less the tyre slip that carries the drag (a few cm/s).
            const Eigen::Vector2d expected = Eigen::Rotation2Dd(t.orientation_rad) * Eigen::Vector2d(vx, vy);
            QVERIFY2((t.velocity_mps - expected).norm() < 0.05, qPrintable(QString::number((t.velocity_mps - expected).norm())));
        }
        // A step command diagonally makes two wheels slip at the friction limit; with
        // only two gripping, one degree of freedom is free and the robot turns while it
        // accelerates (here about 14°): why the AI must limit acceleration.
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 3};
        w.addRobot(id, {0.0, 0.0}, 0.3);
        drive(w, id, M_SQRT1_2, M_SQRT1_2, 0.0, 1.0);
        QVERIFY(std::abs(std::remainder(w.truth().robots[0].orientation_rad - 0.3, 2 * M_PI)) > 5.0 * kDeg);
    }

    void topSpeedAndRotation()
    {
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 0};
        w.addRobot(id, {-4.0, 0.0}, 0.0);
        drive(w, id, 4.0, 0.0, 0.0, 1.2); // asks more than the robot can do
        const double v = w.truth().robots[0].velocity_mps.norm();
        QVERIFY2(v <= RobotPhysicsParams{}.topSpeed_mps + 1e-9, qPrintable(QString::number(v)));
        QVERIFY(v > 2.5);
        // Spinning on the spot: ω commanded 3 rad/s is reached.
        WorldSimulator spin(quietRadio());
        spin.addRobot(id, {0.0, 0.0}, 0.0);
        drive(spin, id, 0.0, 0.0, 3.0, 1.0);
        QVERIFY(std::abs(spin.truth().robots[0].angularVelocity_radps - 3.0) < 0.05);
        QVERIFY(spin.truth().robots[0].position_m.norm() < 0.01);
    }

    void deterministicForASeed()
    {
        auto run = [](std::uint64_t seed) {
            WorldSimulatorConfig c;
            c.seed = seed;
            c.radio.jitter_s = 0.002;
            c.radio.lossProbability = 0.2;
            WorldSimulator w(c);
            w.addRobot({Team::Blue, 0}, {0.0, 0.0}, 0.0);
            w.addRobot({Team::Yellow, 1}, {1.0, 0.0}, M_PI);
            w.placeBall({0.5, 0.3, 0.0}, {0.0, -1.0, 0.0});
            for (int k = 0; k < 500; ++k) {
                if (k % 10 == 0) {
                    const auto f = commandFrame({Team::Blue, 0}, 0.8, 0.1, 0.5, static_cast<uint16_t>(k));
                    w.stationTransmit(f.data(), f.size());
                }
                w.step();
            }
            return w.truth();
        };
        const WorldTruth a = run(5), b = run(5), c = run(6);
        QCOMPARE(a.robots[0].position_m.x(), b.robots[0].position_m.x());
        QCOMPARE(a.robots[0].orientation_rad, b.robots[0].orientation_rad);
        QCOMPARE(a.ball->position_m.y(), b.ball->position_m.y());
        QVERIFY(a.robots[0].position_m.x() != c.robots[0].position_m.x()); // another seed, other losses
    }

    void collisionConservesMomentum()
    {
        // Two robots meeting head-on: the contact impulse conserves momentum, and the
        // normal relative speed after it is e times the one before (restitution e).
        WorldSimulator w(quietRadio());
        SimRobot &a = w.addRobot({Team::Blue, 0}, {-0.0905, 0.0}, 0.0);
        SimRobot &b = w.addRobot({Team::Yellow, 0}, {0.0905, 0.0}, 0.0);
        a.setVelocity({1.0, 0.0});
        b.setVelocity({-0.5, 0.0});
        const double m = RobotPhysicsParams{}.mass_kg;
        int k = 0;
        while (w.robotCollisions() == 0 && k++ < 100)
            w.step();
        QCOMPARE(w.robotCollisions(), std::uint64_t(1));
        const double p = m * (a.velocity().x() + b.velocity().x());
        // The idle tyres brake both a little during that step (≤ 4 μMg/4 · dt each): 1 %.
        QVERIFY2(std::abs(p - m * 0.5) < 0.01 * m * 1.5, qPrintable(QString::number(p)));
        const double e = (b.velocity().x() - a.velocity().x()) / 1.5;
        QVERIFY2(std::abs(e - RobotPhysicsParams{}.restitution) < 0.03, qPrintable(QString::number(e)));
    }

    void wallsContainRobots()
    {
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 0};
        w.addRobot(id, {4.0, 1.5}, 0.0); // beside the goal, not into it
        drive(w, id, 2.0, 0.0, 0.0, 1.5);
        const RobotTruth t = w.truth().robots[0];
        QVERIFY(t.position_m.x() <= w.config().field.wallX() - t.radius_m + 1e-9);
        QVERIFY(w.wallCollisions() > 0);
    }

    void ballRollsOutWithConstantDeceleration()
    {
        // Stopping distance v²/(2a) and time v/a for rolling friction a.
        WorldSimulatorConfig c = quietRadio();
        c.field = FieldGeometry::divisionA();
        WorldSimulator w(c);
        w.placeBall({-5.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
        const double a = SimBall::kRollingDeceleration_mps2;
        w.advance(2.0 / a + 0.5);
        QVERIFY(std::abs(w.ball().position().x() - (-5.0 + 2.0 * 2.0 / (2.0 * a))) < 0.002);
        QCOMPARE(w.ball().velocity().norm(), 0.0);
        // Bounce off a wall: the normal component reverses, times the wall restitution.
        WorldSimulator b(quietRadio());
        b.placeBall({b.config().field.wallX() - 0.1, 1.5, 0.0}, {2.0, 0.0, 0.0}); // beside the goal
        b.advance(0.1);
        QVERIFY(b.ball().velocity().x() < 0.0);
        QVERIFY(std::abs(-b.ball().velocity().x() - SimBall::kWallRestitution * (2.0 - a * 0.05)) < 0.05);
    }

    // Division B's goal (rules 2.1.3): 1.0 m wide inside, 0.18 m deep, walls
    // 0.02 m thick and 0.155 m high behind the goal line at x = 4.5 m.
    void goalsStopTheBallAndRobots()
    {
        const double r = SimBall::kRadius_m, a = SimBall::kRollingDeceleration_mps2;
        // A shot in: it stops at the back wall's inner face (4.68 m) and comes back
        // at the goal's (foam) restitution.
        WorldSimulator shot(quietRadio());
        shot.placeBall({4.0, 0.2, 0.0}, {2.0, 0.0, 0.0});
        double deepest = 0.0, reboundFrom = 0.0;
        bool rebounded = false;
        for (int k = 0; k < 3000; ++k) {
            const double before = shot.ball().velocity().x();
            shot.step();
            deepest = std::max(deepest, shot.ball().position().x());
            if (!rebounded && shot.ball().velocity().x() < 0.0) {
                rebounded = true;
                reboundFrom = before;
                QVERIFY(std::abs(-shot.ball().velocity().x() - SimBall::kGoalRestitution * before) < 0.01);
            }
        }
        QVERIFY(rebounded);
        QVERIFY2(deepest <= 4.68 - r + 1e-3, qPrintable(QString::number(deepest)));
        // Rolling from 4.0 m at 2 m/s it meets the wall at √(4 − 2a·0.6586) ≈ 1.83 m/s.
        QVERIFY(std::abs(reboundFrom - std::sqrt(4.0 - 2.0 * a * (4.68 - r - 4.0))) < 0.02);
        // Back out at 0.2 × 1.83 ≈ 0.37 m/s it rolls v²/(2a) ≈ 0.13 m: it rests inside the goal.
        const Eigen::Vector3d rest = shot.ball().position();
        QVERIFY(std::abs(rest.x() - (4.68 - r - std::pow(SimBall::kGoalRestitution * reboundFrom, 2) / (2.0 * a))) < 0.02);
        QVERIFY(rest.x() > 4.5);

        // A slow ball into a corner of the goal stays in it, between the side walls.
        WorldSimulator slow(quietRadio());
        slow.placeBall({4.45, -0.3, 0.0}, {0.6, -0.3, 0.0});
        slow.advance(4.0);
        const Eigen::Vector3d in = slow.ball().position();
        QVERIFY2(in.x() > 4.5 && in.x() <= 4.68 - r + 1e-6 && in.y() >= -0.5 + r - 1e-6,
                 qPrintable(QStringLiteral("(%1, %2)").arg(in.x()).arg(in.y())));
        QCOMPARE(slow.ball().velocity().norm(), 0.0);

        // Rolling behind the goal line along the wall towards the goal: it bounces off
        // the side wall's outer face (y = 0.52 m), never reaching the goal's inside.
        WorldSimulator past(quietRadio());
        past.placeBall({4.6, 2.0, 0.0}, {0.0, -2.0, 0.0});
        double nearest = 9.0;
        for (int k = 0; k < 2000; ++k) {
            past.step();
            nearest = std::min(nearest, past.ball().position().y());
        }
        QVERIFY2(nearest >= 0.52 + r - 1e-3, qPrintable(QString::number(nearest)));
        QVERIFY(past.ball().velocity().y() >= 0.0);

        // A chipped ball over the wall's height is not stopped by it.
        WorldSimulator over(quietRadio());
        over.placeBall({4.6, 0.6, 0.3}, {0.0, -2.0, 0.0});
        over.advance(0.06);
        QVERIFY(over.ball().position().y() < 0.5);

        // A robot driven into the goal's side from behind the goal line stops at the wall.
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 0};
        w.addRobot(id, {4.6, 1.2}, 0.0);
        drive(w, id, 0.0, -1.5, 0.0, 1.5);
        const RobotTruth t = w.truth().robots[0];
        QVERIFY2(t.position_m.y() >= 0.52 + t.radius_m - 1e-6, qPrintable(QString::number(t.position_m.y())));
        QVERIFY(w.wallCollisions() > 0);
    }

    void kickedBallSlidesThenRolls()
    {
        // A ball kicked at its equator leaves without spin (derived by hand):
        // friction μs g slows the centre (v̇ = −a_s) and spins it up (I = 2/5 m r²:
        // d(ωr)/dt = 5/2 a_s), so the slip closes at 7/2 a_s and it rolls after
        // t = 2 v0 / (7 a_s), at v0 − a_s t = 5/7 v0, having slid (v0² − (5/7 v0)²) / (2 a_s).
        // v0 = 3.5 m/s, a_s = 3 m/s²: t = 1/3 s, 2.5 m/s, 1.0 m. Then it rolls at
        // a_r = 1 m/s²: 2.5² / 2 = 3.125 m in 2.5 s more.
        SimBall ball;
        SimBall::Params p;
        p.rollingDeceleration_mps2 = 1.0;
        p.slidingDeceleration_mps2 = 3.0;
        ball.setParams(p);
        ball.place({-3.0, 0.0, 0.0});
        QVERIFY(!ball.sliding()); // placed: rolling (at rest)
        ball.kick({3.5, 0.0, 0.0});
        QVERIFY(ball.sliding());
        constexpr double dt = 0.001, wall = 10.0;
        double tRoll = -1.0, xRoll = 0.0, vRoll = 0.0;
        std::map<int, double> speedAt; // by ms
        for (int k = 1; k <= 4000; ++k) {
            const bool was = ball.sliding();
            ball.step(dt, wall, wall);
            if (was && !ball.sliding()) {
                tRoll = k * dt;
                xRoll = ball.position().x();
                vRoll = ball.velocity().x();
            }
            if (k == 100 || k == 300 || k == 1000 || k == 2000)
                speedAt[k] = ball.velocity().x();
        }
        QVERIFY2(std::abs(tRoll - 1.0 / 3.0) <= dt, qPrintable(QString::number(tRoll)));
        QVERIFY2(std::abs(xRoll - (-3.0 + 1.0)) < 0.004, qPrintable(QString::number(xRoll))); // one step of travel
        QVERIFY2(std::abs(vRoll - 2.5) < 0.004, qPrintable(QString::number(vRoll)));
        QVERIFY(std::abs((speedAt[100] - speedAt[300]) / 0.2 - 3.0) < 1e-6); // sliding
        QVERIFY(std::abs((speedAt[1000] - speedAt[2000]) / 1.0 - 1.0) < 1e-6); // rolling
        QVERIFY2(std::abs(ball.position().x() - (-3.0 + 1.0 + 3.125)) < 0.005, qPrintable(QString::number(ball.position().x())));
        QCOMPARE(ball.velocity().norm(), 0.0);

        // No sliding phase (0): it rolls from the kick on, 3.5² / 2 = 6.125 m.
        p.slidingDeceleration_mps2 = 0.0;
        ball.setParams(p);
        ball.place({-3.0, 0.0, 0.0});
        ball.kick({3.5, 0.0, 0.0});
        for (int k = 0; k < 4000; ++k)
            ball.step(dt, wall, wall);
        QVERIFY2(std::abs(ball.position().x() - (-3.0 + 6.125)) < 0.005, qPrintable(QString::number(ball.position().x())));

        // A chip lands without spin and slides too; a placed moving ball rolls.
        ball.setParams({});
        ball.place({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
        QVERIFY(!ball.sliding());
        ball.kick({1.0, 0.0, 1.0});
        for (int k = 0; k < 180; ++k) // in the air 2 vz / g = 0.204 s, a hop at e vz for 0.102 s, then down
            ball.step(dt, wall, wall);
        QVERIFY(!ball.onFloor());
        for (int k = 0; k < 160; ++k) // down at 0.306 s; sliding 2 · 1 / (7 · 3) = 0.095 s from there
            ball.step(dt, wall, wall);
        QVERIFY(ball.onFloor() && ball.sliding());
    }

    void kickAndDribble()
    {
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 0};
        SimRobot &r = w.addRobot(id, {0.0, 0.0}, 0.0);
        r.firmware().power().setKickerVolts(220.0f); // charged
        w.placeBall({r.body().frontDistance_m + SimBall::kRadius_m + 0.002, 0.0, 0.0});
        drive(w, id, 0.0, 0.0, 0.0, 0.03, 3000);
        QVERIFY2(w.ball().velocity().x() > 2.8, qPrintable(QString::number(w.ball().velocity().x())));
        QVERIFY(w.ball().sliding()); // a kick: it slides for 2 v0 / (7 a_s) ≈ 0.29 s
        QVERIFY(std::abs(w.ball().velocity().y()) < 0.05);
        // Dribbling: the ball stays at the front while the robot backs off.
        WorldSimulator d(quietRadio());
        SimRobot &rd = d.addRobot(id, {0.0, 0.0}, 0.0);
        d.placeBall({rd.body().frontDistance_m + SimBall::kRadius_m, 0.0, 0.0});
        drive(d, id, -0.5, 0.0, 0.0, 1.0, 0, 5000);
        const double gap = d.ball().position().x() - rd.position().x();
        QVERIFY2(std::abs(gap - (rd.body().frontDistance_m + SimBall::kRadius_m)) < 0.01, qPrintable(QString::number(gap)));
    }

    void radioLossTripsTheFailsafe()
    {
        WorldSimulator w(quietRadio());
        const RobotId id{Team::Blue, 2};
        w.addRobot(id, {0.0, 0.0}, 0.0);
        drive(w, id, 1.0, 0.0, 0.0, 0.5);
        QVERIFY(w.truth().robots[0].velocity_mps.x() > 0.95);
        w.setRadioParams({0.002, 0.0, 1.0, std::nullopt}); // every packet lost from now on
        drive(w, id, 1.0, 0.0, 0.0, 0.5);
        QVERIFY(w.robot(id)->firmware().firmware().failsafeEngaged());
        QVERIFY(w.truth().robots[0].velocity_mps.norm() < 0.02); // stopped
        // Telemetry says so (the link back works again once the loss ends).
        w.setRadioParams({0.002, 0.0, 0.0, std::nullopt});
        w.stationReceive();
        w.advance(0.05);
        TelemetryCollector collector;
        fw::XBeeParser parser;
        const auto bytes = w.stationReceive();
        parser.feed(bytes.data(), bytes.size(), collector);
        QVERIFY(!collector.received.empty());
        QVERIFY(collector.received.back().status & fw::kStatusFailsafe);
    }

    void unicastAndBroadcast()
    {
        WorldSimulator w(quietRadio());
        const RobotId a{Team::Blue, 0}, b{Team::Yellow, 0};
        w.addRobot(a, {0.0, 0.0}, 0.0);
        w.addRobot(b, {1.0, 1.0}, 0.0);
        // A command for robot a sent to b's module never arrives: a does not move.
        for (int k = 0; k < 30; ++k) {
            const auto f = net::StationRadioFrames::transmitRequest(net::StationRadioFrames::velocityCommand(a, 1.0, 0, 0, static_cast<uint16_t>(k)),
                                                               WorldSimulator::moduleAddress(b));
            w.stationTransmit(f.data(), f.size());
            w.advance(0.01);
        }
        QVERIFY(w.robot(a)->velocity().norm() < 1e-6);
        const std::uint64_t before = w.radio().sent();
        // Broadcast: both modules get it (a keeps it, b's firmware ignores it).
        for (int k = 0; k < 30; ++k) {
            const auto f = net::StationRadioFrames::transmitRequest(net::StationRadioFrames::velocityCommand(a, 1.0, 0, 0, static_cast<uint16_t>(100 + k)),
                                                               fw::kXBeeBroadcast64);
            w.stationTransmit(f.data(), f.size());
            w.advance(0.01);
        }
        QVERIFY(w.robot(a)->velocity().x() > 0.9);
        QVERIFY(w.robot(b)->velocity().norm() < 1e-6);
        QVERIFY(w.radio().sent() - before >= 60); // 2 per command, plus telemetry
    }

    void integrationStepDoesNotChangeTheTrajectory()
    {
        // The firmware plant's 10 µs default against the simulator's 250 µs. The plant is
        // closed-form, but Hall edge instants are found per substep: 2 mm over the 1 m run.
        auto run = [](uint32_t substepUs) {
            WorldSimulatorConfig c = quietRadio();
            c.wheels.substepUs = substepUs;
            WorldSimulator w(c);
            w.addRobot({Team::Blue, 0}, {0.0, 0.0}, 0.0);
            driveRamped(w, {Team::Blue, 0}, 0.7, -0.4, 1.0, 0.4, 1.0);
            return w.truth().robots[0];
        };
        const RobotTruth fine = run(10), coarse = run(250);
        QVERIFY2((fine.position_m - coarse.position_m).norm() < 0.002,
                 qPrintable(QString::number((fine.position_m - coarse.position_m).norm())));
        QVERIFY(std::abs(fine.orientation_rad - coarse.orientation_rad) < 0.2 * kDeg);
    }

    void badRobotsAreRefused()
    {
        WorldSimulator w;
        w.addRobot({Team::Blue, 0}, {0, 0}, 0);
        QVERIFY_EXCEPTION_THROWN(w.addRobot({Team::Blue, 0}, {1, 0}, 0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(w.addRobot({Team::Blue, 16}, {1, 0}, 0), std::invalid_argument);
        for (int i = 1; i < 11; ++i)
            w.addRobot({Team::Blue, i}, {-4.0 + 0.5 * i, 2.0}, 0);
        QVERIFY_EXCEPTION_THROWN(w.addRobot({Team::Blue, 11}, {1, 1}, 0), std::invalid_argument);
        QVERIFY(w.removeRobot({Team::Blue, 3}));
        QVERIFY(!w.removeRobot({Team::Blue, 3}));
    }

    void scenarioFiles()
    {
        for (const char *name : {"thesis-testbed", "thesis-table-5-2", "division-b-11v11"}) {
            const ScenarioLoad load = ScenarioFile::load(ScenarioFile::builtInPath(name));
            QVERIFY2(load.scenario.has_value(), qPrintable(load.error));
            auto world = load.scenario->instantiate();
            QCOMPARE(world->robots().size(), load.scenario->robots.size());
        }
        const auto five = ScenarioFile::load(ScenarioFile::builtInPath("thesis-table-5-2"));
        QCOMPARE(five.scenario->robots.size(), size_t(5));
        // Table 5.2: R5 − R1 = (623 − 127, 542 − 65) cm.
        const Eigen::Vector2d d = five.scenario->robots[4].position_m - five.scenario->robots[0].position_m;
        QVERIFY((d - Eigen::Vector2d(4.96, 4.77)).norm() < 1e-9);
        const auto testbed = ScenarioFile::load(ScenarioFile::builtInPath("thesis-testbed"));
        QCOMPARE(testbed.scenario->field.name, QString("thesis"));
        QCOMPARE(testbed.scenario->robots.size(), size_t(2));

        const QByteArray bad = R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "division-b",
            "seed": 1, "robots": [{"team": "red", "id": 0, "x_m": 0, "y_m": 0, "orientation_deg": 0}]})";
        QVERIFY(ScenarioFile::parse(bad, "s.json").error.contains("robots[0].team"));
        const QByteArray dup = R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "b", "seed": 1,
            "robots": [{"team": "blue", "id": 0, "x_m": 0, "y_m": 0, "orientation_deg": 0},
                       {"team": "blue", "id": 0, "x_m": 1, "y_m": 0, "orientation_deg": 0}]})";
        QVERIFY(ScenarioFile::parse(dup, "s.json").error.contains("duplicate"));
        const QByteArray outside = R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "thesis", "seed": 1,
            "robots": [{"team": "blue", "id": 0, "x_m": 5, "y_m": 0, "orientation_deg": 0}]})";
        QVERIFY(ScenarioFile::parse(outside, "s.json").error.contains("robots[0].x_m"));
        QVERIFY(ScenarioFile::parse(R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "z", "seed": 1, "robots": []})", "s.json")
                    .error.contains("unknown field"));
        // Robot physics from the file; a heavier robot accelerates the same (friction ∝ M)
        // but turns with I = λ M R².
        const auto heavy = ScenarioFile::parse(R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "b", "seed": 1,
            "robots": [], "robot": {"mass_kg": 3.0, "inertia_lambda": 0.8}})", "s.json");
        QVERIFY2(heavy.scenario.has_value(), qPrintable(heavy.error));
        QCOMPARE(heavy.scenario->body.mass_kg, 3.0);
        QCOMPARE(heavy.scenario->instantiate()->config().body.inertiaLambda, 0.8);
        QVERIFY(ScenarioFile::parse(R"({"format": "ssl-station scenario", "version": 1, "name": "x", "field": "b", "seed": 1,
            "robots": [], "robot": {"inertia_lambda": 1.5}})", "s.json").error.contains("robot.inertia_lambda"));
    }
};

QTEST_GUILESS_MAIN(TestWorldSimulator)
#include "tst_worldsimulator.moc"
