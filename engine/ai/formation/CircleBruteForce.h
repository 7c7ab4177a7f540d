#pragma once

#include "CircleSearchBox.h"
#include "FormationResult.h"

#include <optional>

namespace ssl::ai {

// The thesis's brute-force circle (5.3.2.2, eqs. 5.59–5.63): a grid over
// centre and radius minimising the total radial distance (5.60); robots move
// radially onto the circle. Steps per axis are configurable (default 201³).
class CircleBruteForce
{
public:
    struct Options
    {
        std::optional<CircleSearchBox> box; // default CircleSearchBox::around(robots)
        int cxSteps = 201, cySteps = 201, rSteps = 201;
    };
    static FormationResult solve(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots) { return solve(robots, Options{}); }
};

} // namespace ssl::ai
