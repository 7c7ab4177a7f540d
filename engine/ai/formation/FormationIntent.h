#pragma once

#include "FormationPlan.h"

#include <string>
#include <vector>

namespace ssl::ai {

// What the operator asked for, as a value the GUI hands to the engine
// (Engine::setIntent): these robots, to these targets, by these trajectories.
struct FormationIntent
{
    std::vector<int> robotIds;       // SSL ids, in the order of targets and trajectories
    Points2 targets;                 // m, field frame
    std::string method;              // e.g. "optimal_spaced"
    std::string shape;               // "line", "circle", "template", "custom"
    std::vector<RobotTrajectory> trajectories; // sample positionAt(t − t0) for go-to-point
    double timeToFormation = 0.0;    // s

    bool empty() const { return robotIds.empty(); }
};

} // namespace ssl::ai
