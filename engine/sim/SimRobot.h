#pragma once

#include "sim/RobotPhysicsParams.h"
#include "sim/WorldTruth.h"

#include "firmware/ports/host/HostRobot.h"

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace ssl::sim {

class SimBall;

// One robot: its real firmware (fw::HostRobot: radio parser, failsafe,
// wheel mixing, four Hall-speed loops on the chapter-3 wheel plant) and a
// rigid body that the four wheels push through their tyres (thesis eqs.
// 5.12–5.19 with the force coupling matrix η; the ground speed under each
// wheel is κ v, eq. 5.29). The wheels' own dynamics are the firmware's plant
// (τm = 46.5 ms was measured with the wheel on, so the motor's load is in it);
// the tyres slip when the body cannot follow.
class SimRobot
{
public:
    SimRobot(RobotId id, const RobotPhysicsParams &body, const fw::WheelPlantParams &wheels);

    RobotId id() const { return m_id; }
    void place(const Eigen::Vector2d &position, double orientation, const Eigen::Vector2d &velocity = Eigen::Vector2d::Zero(),
               double angularVelocity = 0.0);

    // Lifted off the ground (for a wheel step test): the tyres touch
    // nothing, the wheels spin against their motors' own load only.
    void setLifted(bool lifted) { m_lifted = lifted; }
    bool lifted() const { return m_lifted; }
    // One firmware control period (2 ms) of the robot's electronics.
    void firmwareStep();
    // Body dynamics for dt (≤ 1 ms), with the wheel speeds of the last firmware step.
    void bodyStep(double dt);
    // Kicks and dribbles the ball when it is at the front (dt: the physics
    // step, for the dribbler's hold; rng: kick speed noise). True when it kicked the ball.
    bool interactWithBall(SimBall &ball, double dt, std::mt19937_64 &rng);
    // The ball touches the dribbler (at the flat front, within the kicker's width, on the floor or low).
    bool ballAtDribbler(const SimBall &ball) const;
    bool dribbling() const { return m_holding; }

    // Radio: bytes the robot's XBee module hands the MCU, and what the MCU sends.
    void deliverRadio(const uint8_t *data, size_t length) { m_firmware.deliver(data, length); }
    // Valid until the next call; the buffer is reused (this runs every physics step).
    const std::vector<uint8_t> &takeRadio();

    RobotTruth truth() const;
    const Eigen::Vector2d &position() const { return m_position; }
    double orientation() const { return m_orientation; }
    const Eigen::Vector2d &velocity() const { return m_velocity; }
    double angularVelocity() const { return m_angularVelocity; }
    void setPosition(const Eigen::Vector2d &p) { m_position = p; }
    void setVelocity(const Eigen::Vector2d &v) { m_velocity = v; }
    const RobotPhysicsParams &body() const { return m_body; }
    // New body and ball-handling parameters from the next step (the simulator
    // dock, the protocol's robot specs); the firmware and the pose are kept.
    void setBody(const RobotPhysicsParams &body);
    fw::HostRobot &firmware() { return m_firmware; }
    const fw::HostRobot &firmware() const { return m_firmware; }
    // Largest |a| of the body seen so far (traction test).
    double peakAcceleration() const { return m_peakAcceleration; }
    // Wheel surface speed (m/s) and the ground speed under it along the wheel.
    double wheelSurfaceSpeed(int wheel);
    double groundSpeedAtWheel(int wheel) const;

private:
    void deriveBody(); // inertia and drag from m_body

    RobotId m_id;
    RobotPhysicsParams m_body;
    fw::HostRobot m_firmware;
    double m_cos[4], m_sin[4];
    double m_wheelDistance, m_surfacePerHallHz;
    double m_inertia;
    double m_drag_Nspm; // F = −c v, see RobotPhysicsParams::topSpeed_mps
    bool m_lifted = false;
    double m_forceSum[4] = {0, 0, 0, 0}; // tyre force integrated since the last firmware step, N·s
    double m_forceTime = 0.0;

    Eigen::Vector2d m_position = Eigen::Vector2d::Zero();
    double m_orientation = 0.0;
    Eigen::Vector2d m_velocity = Eigen::Vector2d::Zero(); // world frame
    double m_angularVelocity = 0.0;
    uint32_t m_kicksSeen = 0;
    bool m_holding = false; // the dribbler held the ball last step
    std::vector<uint8_t> m_radioOut;
    double m_peakAcceleration = 0.0;
};

} // namespace ssl::sim
