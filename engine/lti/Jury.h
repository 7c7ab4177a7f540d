#pragma once

#include "lti/Polynomial.h"

#include <string>
#include <vector>

namespace ssl::lti {

// Jury's stability test for a real polynomial in z (thesis Table 3.5): all
// roots strictly inside the unit circle. For P(z) = aₙzⁿ + … + a₀ with aₙ > 0:
//   P(1) > 0,  (−1)ⁿ P(−1) > 0,  |a₀| < aₙ,
// and for each further pair of rows of the Jury table |first| > |last|.
struct JuryCondition
{
    std::string text;
    double lhs = 0.0; // the condition reads lhs > rhs
    double rhs = 0.0;
    bool satisfied = false;
};

struct JuryResult
{
    std::vector<std::vector<double>> rows; // the table, ascending powers z⁰…
    std::vector<JuryCondition> conditions;
    bool stable = false;
};

JuryResult jury(const Polynomial &p);

// The same verdict without allocation (Schur–Cohn recursion, which is what
// the rows of the Jury table compute), for sweeps; degree < 40.
bool isSchurStable(const double *ascending, int degree);

} // namespace ssl::lti
