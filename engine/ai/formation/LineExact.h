#pragma once

#include "FittedLine.h"
#include "FormationResult.h"

namespace ssl::ai {

// The true minimum of the thesis's brute-force objective (eq. 5.46, the sum of
// perpendicular distances), with no grid and over all lines (vertical ones
// included). An optimal L1 orthogonal line passes through two robots: for a
// fixed direction the offset is a median, and pivoting about that robot the
// objective Σ rⱼ|sin(θ − φⱼ)| is concave between the angles φⱼ of the others.
// So for every pivot robot the angles of the others are swept in order with
// running sums: O(n² log n).
class LineExact
{
public:
    static FittedLine fit(const Points2 &robots);
    static FormationResult solve(const Points2 &robots);
};

} // namespace ssl::ai
