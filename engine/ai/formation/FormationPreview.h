#pragma once

#include "FormationPlan.h"
#include "FormationResult.h"

#include <vector>

namespace ssl::ai {

// One method's proposal, for the field view to draw: robot robotIds[i] goes
// from starts[i] to result.targets[i] (the assignment line).
struct FormationPreview
{
    std::vector<int> robotIds;
    Points2 starts;
    FormationResult result;       // method name, targets, metrics
    double timeToFormation = -1;  // s, from the trajectory planner; < 0: no collision-free plan
    std::string planError;
    FormationPlan plan;           // the trajectories (collisionFree: safe to execute)
};

} // namespace ssl::ai
