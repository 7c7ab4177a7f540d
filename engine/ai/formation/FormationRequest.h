#pragma once

#include "core/RobotSpec.h"

#include "CircleBruteForce.h"
#include "CircleExact.h"
#include "CircleHeuristic.h"
#include "FormationResult.h"
#include "LineBruteForce.h"
#include "LineHeuristic.h"

namespace ssl::ai {

enum class FormationShape { Line, Circle, Template };

// Everything a formation solve needs. Lengths in one unit (metres in the engine).
struct FormationRequest
{
    static constexpr double kRobotRadius_m = RobotSpec::kSslRadius_m; // SSL robot, thesis ch. 4
    // Gap between two robot bodies in the formation: the planner keeps 0.02 m while
    // moving (FormationTrajectoryPlanner::Limits::margin), the targets 0.02 m more, so
    // robots can arrive side by side (and go-to-point has room for its tracking error).
    static constexpr double kDefaultMargin_m = 0.04;
    static constexpr double kDefaultMinSpacing_m = 2 * kRobotRadius_m + kDefaultMargin_m; // 0.22 m

    FormationShape shape = FormationShape::Line;
    Points2 positions;                 // robot centres, in robot order
    Points2 templatePoints;            // FormationShape::Template: slots in the template's frame (≥ robots)
    bool templateScaling = true;       // templates may be scaled (else kept at their size)
    double minSpacing = kDefaultMinSpacing_m; // ours: centre distance of neighbouring slots ≥ this

    LineHeuristic::Options lineHeuristic;
    CircleHeuristic::Options circleHeuristic;
    LineBruteForce::Options lineBruteForce;
    CircleBruteForce::Options circleBruteForce;
    CircleExact::Options circleExact;
};

} // namespace ssl::ai
