#pragma once

#include "CircleSearchBox.h"
#include "FittedCircle.h"
#include "FormationResult.h"

#include <optional>

namespace ssl::ai {

// The global minimum of the thesis's brute-force circle objective (eq. 5.60,
// Σ |‖pᵢ − c‖ − R|) over the same search box, without a grid, certified by
// branch and bound on the centre: for a fixed centre the best radius is the
// median distance (clipped to [rMin, rMax]); over a square cell every distance
// lies in an interval [loᵢ, hiᵢ], and min_R Σ dist(R, [loᵢ, hiᵢ]) (a convex
// piecewise-linear function, minimised at the median of the 2n endpoints) is
// a lower bound. Cells are split until the bound meets the best value within
// the tolerance.
class CircleExact
{
public:
    struct Options
    {
        std::optional<CircleSearchBox> box; // default CircleSearchBox::around(robots)
        double relativeTolerance = 1e-7;    // of the certified gap, relative to the optimum (+ tiny absolute)
        int maxCells = 2'000'000;           // give up refining after this many cells (gap reported)
    };
    struct Fit
    {
        FittedCircle circle;
        double cost = 0.0;
        double gap = 0.0; // certified: cost − lower bound of the true optimum in the box
        int cells = 0;
    };
    static Fit fit(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots) { return solve(robots, Options{}); }
};

} // namespace ssl::ai
