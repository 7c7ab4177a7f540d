#pragma once

#include "lti/Polynomial.h"

#include <vector>

namespace ssl::lti {

// Routh–Hurwitz array of a real polynomial (thesis Tables 3.2 and 3.4).
//
// Special cases: a zero first element in an otherwise non-zero row is
// replaced by a small ε > 0 (signs are then those of ε → 0⁺); an all-zero row
// is replaced by the derivative of the auxiliary polynomial formed from the
// row above, and the polynomial has roots symmetric about the origin
// (on the imaginary axis when no sign change follows), so it is not
// asymptotically stable.
struct RouthResult
{
    std::vector<std::vector<double>> rows; // rows[0] is s^n
    int signChanges = 0;                   // = number of right-half-plane roots
    bool epsilonUsed = false;
    bool zeroRow = false;
    bool stable = false;                   // all roots strictly in the left half-plane
};

RouthResult routh(const Polynomial &p);

// The same verdict without building the table: for sweeps (no allocation,
// degree < 40). Special cases are answered conservatively (not stable).
bool isHurwitzStable(const double *ascending, int degree);

} // namespace ssl::lti
