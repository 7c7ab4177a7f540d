#pragma once

#include "FormationResult.h"

namespace ssl::ai {

// The thesis's brute-force line (5.3.1.2, eqs. 5.46–5.48): a grid over
// intercept a and slope b of y = a + b·x minimising the total perpendicular
// distance; robots move perpendicularly onto the line. The thesis gives no
// intervals or steps; the defaults are slopes in [−5, 5] and every intercept
// such a line through a robot can have, 1001 × 1001 grid points.
class LineBruteForce
{
public:
    struct Options
    {
        bool autoInterceptRange = true; // a range from the robots and the slope range
        double aMin = 0.0, aMax = 0.0;  // eq. 5.47 (input units)
        double bMin = -5.0, bMax = 5.0; // eq. 5.48
        int aSteps = 1001, bSteps = 1001;
    };
    static FormationResult solve(const Points2 &robots, const Options &options);
    static FormationResult solve(const Points2 &robots) { return solve(robots, Options{}); }
};

} // namespace ssl::ai
