#pragma once

#include "FormationResult.h"
#include "ThesisGreedyAssignment.h"

namespace ssl::ai {

// The thesis's line heuristic (5.3.1.1, S1–S4, eqs. 5.39–5.45): the robots
// with the smallest and largest x stay, n − 2 equidistant points are marked
// between them and assigned by S4.
class LineHeuristic
{
public:
    struct Options
    {
        double threshold = 0.0; // d_t of S4, in input units; the thesis gives no value
        ThesisGreedyAssignment::Order order = ThesisGreedyAssignment::Order::RobotOrder;
    };
    static FormationResult solve(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots) { return solve(robots, Options{}); }
};

} // namespace ssl::ai
