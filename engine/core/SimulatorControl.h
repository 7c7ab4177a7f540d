#pragma once

#include "core/Team.h"

#include <Eigen/Core>
#include <QString>

namespace ssl {

// What the operator may do to a simulator, whichever it is: the built-in
// one, or an external one reached over the network (grSim's replacement
// packets, the league's simulation protocol). Each says what it supports;
// the engine routes the window's simulator controls to the one in use.
class SimulatorControl
{
public:
    enum Capability : unsigned {
        Pause = 1u << 0,
        Step = 1u << 1,
        Speed = 1u << 2,
        PlaceRobot = 1u << 3,
        PlaceBall = 1u << 4,
        Reset = 1u << 5
    };

    virtual ~SimulatorControl() = default;
    virtual unsigned simulatorCapabilities() const = 0;
    virtual void setSimulatorPaused(bool paused) { (void)paused; }
    virtual bool simulatorPaused() const { return false; }
    // One camera frame's worth of simulated time (paused afterwards).
    virtual void stepSimulator() {}
    // Throws std::invalid_argument for a factor the simulator cannot run at.
    virtual void setSimulatorSpeed(double factor) { (void)factor; }
    virtual double simulatorSpeed() const { return 1.0; }
    virtual bool placeSimulatedRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad) = 0;
    virtual bool placeSimulatedBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps) = 0;
    virtual void resetSimulator() {}
};

} // namespace ssl
