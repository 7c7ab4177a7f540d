#pragma once

#include "FormationIntent.h"
#include "FormationPreview.h"

#include <string>
#include <vector>

namespace ssl::ai {

// One formation request, solved and planned: what the panel's live preview
// shows for every method and what the engine executes for the chosen one.
// Pure functions; nothing here knows the engine.
class FormationSetup
{
public:
    static constexpr const char *kAsDrawn = "as_drawn"; // Custom: the drawn points, optimal assignment only

    // The methods that apply to a kind (as_drawn first for Custom).
    static std::vector<std::string> methods(FormationKind kind);
    static FormationShape solverShape(FormationKind kind);
    // Why the intent cannot be solved as it stands (empty: it can).
    static std::string problem(const FormationIntent &intent);
    // The solver's request for these start positions (robot order = ids order).
    static FormationRequest request(const FormationIntent &intent, const Points2 &starts);
    // The planner limits the intent implies (the clearance while moving is at
    // most what the spacing of the targets leaves).
    static FormationTrajectoryPlanner::Limits plannerLimits(const FormationIntent &intent);
    // Solves intent.method from `starts` and plans collision-free trajectories.
    static FormationPreview preview(const FormationIntent &intent, const std::vector<int> &robotIds,
                                    const Points2 &starts);
};

} // namespace ssl::ai
