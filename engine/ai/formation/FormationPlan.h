#pragma once

#include "RobotTrajectory.h"

#include <string>
#include <vector>

namespace ssl::ai {

// The output of FormationTrajectoryPlanner: one trajectory per robot (input order).
struct FormationPlan
{
    std::vector<RobotTrajectory> trajectories;
    double timeToFormation = 0.0; // s, when the last robot arrives
    double minClearance = 0.0;    // smallest centre distance over the plan (sampled), m
    bool collisionFree = false;   // every pair ≥ 2R + margin at all times
    std::string error;            // why not (bad input, or no plan found)

    Points2 positionsAt(double t) const
    {
        Points2 out;
        out.reserve(trajectories.size());
        for (const auto &tr : trajectories)
            out.push_back(tr.positionAt(t));
        return out;
    }
};

} // namespace ssl::ai
