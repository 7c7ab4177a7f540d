#pragma once

#include "FormationRequest.h"
#include "FormationTrajectoryPlanner.h"

#include "core/Team.h"

#include <string>
#include <vector>

namespace ssl::ai {

// The shapes an operator can ask for: the solver's three plus points drawn
// on the field view (solved as a template, or kept where drawn).
enum class FormationKind { Line, Circle, Template, Custom };

// What the operator asked for (the formation panel, `ssl-station formation`),
// as a value the GUI hands to the engine (Engine::setIntent). The engine
// solves and plans it from the robots' tracked positions when it receives
// it — not from positions the GUI saw earlier — and executes the plan.
struct FormationIntent
{
    std::vector<RobotId> robots;               // ours, in any order
    FormationKind kind = FormationKind::Line;
    std::string method = "optimal_spaced";    // FormationSolver's names, or "as_drawn" for Custom
    double minSpacing_m = FormationRequest::kDefaultMinSpacing_m;
    Points2 templatePoints;                    // Template: the slots in the template's frame
    bool templateScaling = true;
    Points2 customPoints;                      // Custom: the drawn points, field frame [m]
    FormationTrajectoryPlanner::Limits limits; // speed, acceleration, clearance while moving
};

// Stop executing the formation (its robots stand where they are).
struct CancelFormationIntent {};

QString formationKindName(FormationKind kind);

} // namespace ssl::ai
