#pragma once

#include "FormationResult.h"

namespace ssl::ai {

// The thesis's least-squares line (5.3.1.3, eqs. 5.49–5.52): both roots of
// eq. 5.51, keeping the line with the smaller total perpendicular distance
// (eq. 5.46), as the thesis does instead of the Hessian test of 5.53–5.54.
// Robots move perpendicularly onto the line.
class LineLeastSquares
{
public:
    static FormationResult solve(const Points2 &robots);
};

} // namespace ssl::ai
