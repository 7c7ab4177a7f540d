#pragma once

#include "core/FieldGeometry.h"
#include "core/FieldSide.h"
#include "core/Team.h"
#include "sim/DetectionSimulator.h"
#include "sim/RadioLinkModel.h"
#include "sim/RobotPhysicsParams.h"
#include "sim/SimBall.h"
#include "sim/VisionRealism.h"

#include <Eigen/Core>

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace ssl::sim {

class WorldSimulator;

// A starting situation for the simulator: field, robots, ball, noise and
// latency. Loaded from resources/scenarios/*.json (ScenarioFile).
struct Scenario
{
    struct Robot
    {
        RobotId id;
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        double orientation_rad = 0.0;
    };

    QString name;
    QString description;
    FieldGeometry field = FieldGeometry::divisionB();
    std::uint64_t seed = 1;
    std::vector<Robot> robots;
    std::optional<Eigen::Vector2d> ball;
    RadioLinkParams radio;
    DetectionNoise vision;
    VisionRealism visionRealism;        // cameras, jitter, edge misses, false balls (sim --serve)
    SimBall::Params ballPhysics;        // rolling friction, bounces
    // The league simulation protocol server's own link per team, before the
    // robots' radio: every RobotControl is delayed / dropped (sim --serve).
    struct CommandLink
    {
        double delay_s = 0.0;  // mean [s]
        double jitter_s = 0.0; // uniform ± [s]
        double loss = 0.0;     // probability a RobotControl is dropped [0–1]
    };
    CommandLink blueLink, yellowLink;
    double wheelResponseDelay_s = 0.0; // the 25 ms of thesis Fig. 3.6, if wanted
    // The wheel motors' constants (thesis eq. 3.22: K_m, τ_m) for a wheel
    // unlike the thesis's, e.g. to identify it (unset: 45 Hz/V, 46.5 ms).
    std::optional<double> wheelMotorTau_s;
    std::optional<double> wheelMotorGain_HzPerV;
    RobotPhysicsParams body;           // mass, inertia, tyres of every robot
    // The team the station plays in this scenario and the half its goal is
    // on (unset: the station's own setting).
    std::optional<Team> ourTeam;
    std::optional<FieldSide> ourSide;

    // A fresh world in this starting state.
    std::unique_ptr<WorldSimulator> instantiate() const;
    // Puts an existing world back into this state (robots re-placed, firmware kept).
    void reset(WorldSimulator &world) const;
};

} // namespace ssl::sim
