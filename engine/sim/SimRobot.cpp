#include "sim/SimRobot.h"

#include "core/Angle.h"
#include "sim/SimBall.h"

#include <algorithm>
#include <cmath>

namespace ssl::sim {

namespace {
constexpr double kGravity_mps2 = 9.81;
constexpr double kDegToRad = M_PI / 180.0;

fw::FirmwareConfig firmwareConfigFor(RobotId id)
{
    fw::FirmwareConfig c;
    c.address.team = id.team == Team::Blue ? fw::TeamColor::Blue : fw::TeamColor::Yellow;
    c.address.robotId = static_cast<uint8_t>(std::clamp(id.id, 0, static_cast<int>(fw::kMaxRobotId)));
    return c;
}

} // namespace

SimRobot::SimRobot(RobotId id, const RobotPhysicsParams &body, const fw::WheelPlantParams &wheels)
    : m_id(id)
    , m_body(body)
    , m_firmware(firmwareConfigFor(id), wheels)
{
    const fw::RobotGeometry &g = m_firmware.config().geometry;
    for (int i = 0; i < 4; ++i) {
        m_cos[i] = std::cos(g.wheelAngleDeg[i] * kDegToRad);
        m_sin[i] = std::sin(g.wheelAngleDeg[i] * kDegToRad);
    }
    m_wheelDistance = g.wheelDistanceM;
    // Hall Hz → motor rev/s (÷ pole pairs, eq. 3.3) → wheel rev/s (÷ gear) → m/s.
    m_surfacePerHallHz = 2.0 * M_PI * g.wheelRadiusM / (g.polePairs * g.gearRatio);
    deriveBody();
}

void SimRobot::deriveBody()
{
    m_inertia = m_body.inertiaLambda * m_body.mass_kg * m_wheelDistance * m_wheelDistance; // eq. 5.18
    double sumCos = 0.0;
    for (double c : m_cos)
        sumCos += std::abs(c);
    m_drag_Nspm = m_body.frictionCoefficient * m_body.mass_kg * kGravity_mps2 / 4.0 * sumCos / m_body.topSpeed_mps;
}

void SimRobot::setBody(const RobotPhysicsParams &body)
{
    m_body = body;
    deriveBody();
}

void SimRobot::place(const Eigen::Vector2d &position, double orientation, const Eigen::Vector2d &velocity,
                     double angularVelocity)
{
    m_position = position;
    m_orientation = wrapAngle(orientation);
    m_velocity = velocity;
    m_angularVelocity = angularVelocity;
}

void SimRobot::firmwareStep()
{
    // The body pushes back on each wheel with the mean tyre force of the last period.
    if (m_forceTime > 0.0) {
        for (size_t i = 0; i < 4; ++i) {
            const double meanForce = m_forceSum[i] / m_forceTime;
            m_firmware.drive().wheel(i).setLoadHz(static_cast<float>(-m_body.motorLoad_HzPerN * meanForce));
            m_forceSum[i] = 0.0;
        }
        m_forceTime = 0.0;
    }
    m_firmware.step();
}

double SimRobot::wheelSurfaceSpeed(int wheel)
{
    return m_firmware.drive().wheel(static_cast<size_t>(wheel)).hallHz() * m_surfacePerHallHz;
}

double SimRobot::groundSpeedAtWheel(int i) const
{
    const Eigen::Vector2d v = toRobotFrame(m_velocity, m_orientation);
    return m_cos[i] * v.x() + m_sin[i] * v.y() + m_wheelDistance * m_angularVelocity; // eq. 5.29
}

void SimRobot::bodyStep(double dt)
{
    // Contact dynamics are stiff next to the body's: four substeps per call.
    constexpr int kSubsteps = 4;
    const double h = dt / kSubsteps;
    const double frictionLimit = m_body.frictionCoefficient * m_body.mass_kg * kGravity_mps2 / 4.0;
    double w[4];
    for (int i = 0; i < 4; ++i)
        w[i] = wheelSurfaceSpeed(i);
    for (int s = 0; s < kSubsteps; ++s) {
        const Eigen::Vector2d vr = toRobotFrame(m_velocity, m_orientation);
        double fx = 0.0, fy = 0.0, torque = 0.0;
        for (int i = 0; i < 4; ++i) {
            const double ground = m_cos[i] * vr.x() + m_sin[i] * vr.y() + m_wheelDistance * m_angularVelocity;
            const double f = m_lifted ? 0.0
                                      : std::clamp(m_body.tractionStiffness_Nspm * (w[i] - ground), -frictionLimit,
                                                   frictionLimit);
            m_forceSum[i] += f * h;
            fx += f * m_cos[i]; // eq. 5.14
            fy += f * m_sin[i]; // eq. 5.15
            torque += f * m_wheelDistance; // eq. 5.16
        }
        const Eigen::Vector2d accel =
            toFieldFrame(Eigen::Vector2d(fx, fy) / m_body.mass_kg, m_orientation) - m_drag_Nspm / m_body.mass_kg * m_velocity;
        m_peakAcceleration = std::max(m_peakAcceleration, accel.norm());
        m_velocity += accel * h;
        m_angularVelocity += torque / m_inertia * h;
        m_position += m_velocity * h;
        m_forceTime += h;
        m_orientation = wrapAngle(m_orientation + m_angularVelocity * h);
    }
}

bool SimRobot::ballAtDribbler(const SimBall &ball) const
{
    const Eigen::Vector2d heading(std::cos(m_orientation), std::sin(m_orientation));
    const Eigen::Vector2d side(-heading.y(), heading.x());
    const Eigen::Vector2d rel = ball.position().head<2>() - m_position;
    const double along = rel.dot(heading), across = rel.dot(side);
    return ball.position().z() < m_body.height_m && std::abs(across) < 0.5 * m_body.kickerWidth_m && along > 0.0 &&
           along < m_body.frontDistance_m + SimBall::kRadius_m + 0.01;
}

bool SimRobot::interactWithBall(SimBall &ball, double dt, std::mt19937_64 &rng)
{
    const Eigen::Vector2d heading(std::cos(m_orientation), std::sin(m_orientation));
    const Eigen::Vector2d side(-heading.y(), heading.x());
    const double across = (ball.position().head<2>() - m_position).dot(side);
    const bool atKicker = ballAtDribbler(ball);
    m_holding = false;

    const fw::SimulatedPower &power = m_firmware.power();
    if (power.kicks() != m_kicksSeen) {
        m_kicksSeen = power.kicks();
        if (atKicker) {
            double speed = power.lastPulseUs() * m_body.kickSpeedPerPulseUs_mps;
            if (m_body.kickSpeedNoise_mps > 0.0)
                speed = std::max(0.0, speed + std::normal_distribution<double>(0.0, m_body.kickSpeedNoise_mps)(rng));
            speed = std::min(speed, power.lastChip() ? m_body.maxChipSpeed_mps : m_body.maxKickSpeed_mps);
            Eigen::Vector3d v(heading.x() * speed, heading.y() * speed, 0.0);
            if (power.lastChip()) // 45° chip
                v = Eigen::Vector3d(heading.x() * speed * M_SQRT1_2, heading.y() * speed * M_SQRT1_2, speed * M_SQRT1_2);
            v.head<2>() += m_velocity;
            ball.kick(v); // leaves without spin: it slides first
            return true;
        }
    }
    // A ball leaving the front faster than this was kicked: the dribbler cannot catch it back.
    constexpr double kKickedAway_mps = 0.5;
    const bool leaving = (ball.velocity().head<2>() - m_velocity).dot(heading) > kKickedAway_mps;
    if (atKicker && m_firmware.drive().dribblerDuty() != 0 && ball.onFloor() && !leaving) {
        // The spinning dribbler holds the ball against the front: it pulls
        // the ball to the hold point's velocity with at most the dribbler's
        // strength; within it the ball is held there.
        const Eigen::Vector2d held = m_position + heading * (m_body.frontDistance_m + SimBall::kRadius_m) + side * across * 0.5;
        const Eigen::Vector2d v = m_velocity + m_angularVelocity * Eigen::Vector2d(-(held - m_position).y(), (held - m_position).x());
        const Eigen::Vector2d ballVelocity = ball.velocity().head<2>();
        const Eigen::Vector2d dv = v - ballVelocity;
        const double pull = dt > 0.0 ? m_body.dribblerMaxAcceleration_mps2 * dt : 0.0; // ∞ for the default
        if (dv.norm() <= pull) {
            ball.setPosition(Eigen::Vector3d(held.x(), held.y(), SimBall::kRadius_m));
            ball.setVelocity(Eigen::Vector3d(v.x(), v.y(), 0.0));
            m_holding = true;
        } else {
            const Eigen::Vector2d pulled = ballVelocity + dv.normalized() * pull;
            ball.setVelocity(Eigen::Vector3d(pulled.x(), pulled.y(), 0.0));
        }
    }
    return false;
}

const std::vector<uint8_t> &SimRobot::takeRadio()
{
    constexpr size_t kChunk = 256;
    m_radioOut.clear();
    size_t n = 0;
    do {
        const size_t before = m_radioOut.size();
        m_radioOut.resize(before + kChunk);
        n = m_firmware.take(m_radioOut.data() + before, kChunk);
        m_radioOut.resize(before + n);
    } while (n == kChunk);
    return m_radioOut;
}

RobotTruth SimRobot::truth() const
{
    RobotTruth t;
    t.robot = m_id;
    t.position_m = m_position;
    t.orientation_rad = m_orientation;
    t.velocity_mps = m_velocity;
    t.angularVelocity_radps = m_angularVelocity;
    t.radius_m = m_body.radius_m;
    t.height_m = m_body.height_m;
    return t;
}

} // namespace ssl::sim
