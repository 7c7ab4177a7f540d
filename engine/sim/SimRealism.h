#pragma once

#include "sim/Scenario.h"

#include <QString>

namespace ssl::sim {

// The realism knobs of the built-in simulator as one value (README "Realism
// knobs"): what the simulator dock edits live and SimulationSession::
// setRealism() applies between two physics steps. The scenario holds the
// starting values (of()); validate() is the one check every path uses
// (scenario file ranges, the dock, the simulation protocol's realism Any).
struct SimRealism
{
    DetectionNoise vision;           // position/orientation σ, miss rate, vision delay
    VisionRealism visionRealism;     // cameras, jitter, edge misses, false balls, per-camera σ
    Scenario::CommandLink blueLink;  // per team: delay ± jitter, loss of each batch of commands
    Scenario::CommandLink yellowLink;
    SimBall::Params ball;            // rolling and sliding friction, bounces
    double kickSpeedNoise_mps = 0.0;
    double dribblerMaxAcceleration_mps2 = RobotPhysicsParams{}.dribblerMaxAcceleration_mps2;

    // Largest values accepted (the scenario file's ranges).
    static constexpr double kMaxDelay_s = 10.0;
    static constexpr double kMaxNoise_m = 1.0;
    static constexpr double kMaxFalseBalls_hz = 1000.0;
    static constexpr double kMaxWidth_m = 5.0;
    static constexpr double kMaxRollingDeceleration_mps2 = 20.0;
    static constexpr double kMaxSlidingDeceleration_mps2 = 50.0;
    static constexpr double kMaxKickNoise_mps = 10.0;
    static constexpr double kMaxDribbler_mps2 = 1000.0;

    static SimRealism of(const Scenario &scenario);
    void applyTo(Scenario &scenario) const;
    // False with a message naming the knob, its value and its range.
    static bool validate(const SimRealism &realism, QString *error);
};

} // namespace ssl::sim
