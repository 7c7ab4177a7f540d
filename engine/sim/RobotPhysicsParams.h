#pragma once

#include "core/RobotSpec.h"

#include <limits>

namespace ssl::sim {

// Body and tyre parameters of a simulated robot (thesis 5.2, 1.2.1). The
// drive geometry (wheel angles, wheel distance, wheel radius, gear) is the
// firmware's own RobotGeometry, so the simulator moves the body with the
// very numbers the robot mixes with.
struct RobotPhysicsParams
{
    double mass_kg = 2.2;
    double radius_m = RobotSpec::kSslRadius_m;
    double height_m = 0.15;
    double inertiaLambda = 0.5;   // I = λ M R² (thesis eq. 5.18), R = wheel distance
    // Tyre: force per wheel f = k (wheel surface speed − ground speed at the
    // wheel), limited by friction μ M g / 4. Driving along x the four tyres can
    // give (μ g / 4) Σ|cos ψ| = 10 m/s² (thesis 1.2.1).
    double tractionStiffness_Nspm = 400.0;
    double frictionCoefficient = 1.25;
    // Rolling resistance of the omni rollers and motor back-EMF lumped into a
    // body drag F = −c v, with c chosen so that the full traction along x just
    // balances it at this speed (thesis 1.2.1: ~3 m/s). Along y the tyres
    // push less (Σ|sin ψ| < Σ|cos ψ|), so the top speed there is ~2 m/s.
    double topSpeed_mps = 3.0;
    // The tyre force loads its motor: the Hall frequency the motor would settle
    // at drops by this much per newton pushed (WheelPlant's load input). Off by
    // default: with it (e.g. 16 Hz/N, a fifth of the top speed at the friction
    // limit) a wheel near zero speed is back-driven below the Hall estimate's
    // 5.6 Hz floor, where its loop is blind, and diagonal drives turn by ~14°
    // over 1.5 s. Real, but it needs a better low-speed estimate to be useful.
    double motorLoad_HzPerN = 0.0;
    double restitution = 0.3;          // robot–robot and robot–wall bounces
    // The robot's front (where the dribbler and kicker are): a flat cut at
    // this distance from the centre, the ball is "at the kicker" within it.
    double frontDistance_m = 0.075;
    double kickerWidth_m = 0.06;
    double kickSpeedPerPulseUs_mps = 0.001; // ball speed per µs of solenoid pulse: the firmware pulses 1 µs per mm/s
    // Realism knobs (scenario "robot"; `sim --serve`). σ of Gaussian noise on
    // every kick's ball speed [m/s]; 0: exact.
    double kickSpeedNoise_mps = 0.0;
    // The kicker's largest ball speed, straight and chipped [m/s] (the
    // protocol's RobotSpecs); a stronger pulse gives this. Infinite: none.
    double maxKickSpeed_mps = std::numeric_limits<double>::infinity();
    double maxChipSpeed_mps = std::numeric_limits<double>::infinity();
    // Dribbler strength: the largest acceleration the spinning dribbler
    // gives the ball towards the velocity of its hold point [m/s²]; a robot
    // that accelerates harder leaves the ball behind. Infinite: glued.
    double dribblerMaxAcceleration_mps2 = std::numeric_limits<double>::infinity();
};

} // namespace ssl::sim
