#pragma once

#include "FormationResult.h"
#include "ThesisGreedyAssignment.h"

namespace ssl::ai {

// The thesis's circle heuristic (5.3.2.1, eqs. 5.55–5.58): the segment from
// the min-x robot to the max-x robot is a diameter; n − 1 points are marked at
// angles α + j·2π/n, j = 1 … n − 1, and assigned by S4 of the line heuristic.
//
// The text is ambiguous: it says "we fix R_max", but α is the angle from R_min
// to R_max (5.41), so the start angle α (j = 0) is R_max's place, not R_min's.
// Readings, all offered:
//  - FixMaxX (default): R_max stays at angle α, the other n − 1 robots
//    (R_min included) take the points j = 1 … n − 1. This is the literal text,
//    and the only reading that reproduces Table 5.4 (881.5 ≈ 882 units).
//  - FixMinX: R_min stays, points at α + π + j·2π/n (1016 units on Table 5.2).
//  - NoneFixed: all n robots are assigned to the n points j = 0 … n − 1.
class CircleHeuristic
{
public:
    enum class Fixed { FixMaxX, FixMinX, NoneFixed };
    struct Options
    {
        Fixed fixed = Fixed::FixMaxX;
        double threshold = 0.0; // d_t of S4, input units
        ThesisGreedyAssignment::Order order = ThesisGreedyAssignment::Order::RobotOrder;
    };
    static FormationResult solve(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots) { return solve(robots, Options{}); }
};

} // namespace ssl::ai
