#pragma once

#include "lti/GainParametrizedController.h"

#include <optional>
#include <string>
#include <vector>

namespace ssl::lti {

// c0 + c1·g1 + c2·g2 > 0
struct HalfPlane
{
    double c0 = 0.0;
    double c1 = 0.0;
    double c2 = 0.0;
    std::string source; // which Routh/Jury condition it is
    bool contains(double g1, double g2) const { return c0 + c1 * g1 + c2 * g2 > 0.0; }
};

// The edges of a convex region cut out by half-planes, described the way the
// thesis states its regions (eq. 3.24: 0 < Ki < 4471 + 4020 Kp; eq. 3.47:
// Kp_dis > 0, −0.04 < Kd_dis < 0.1089 − 0.001 Kp_dis). NaN where unbounded.
struct RegionEdges
{
    double g1Min = 0.0;          // leftmost point of the region
    double g1Max = 0.0;          // rightmost point of the region
    double g2Min = 0.0;          // strongest constant lower bound on g2
    double g2MaxAtG1Zero = 0.0;  // upper edge of g2 at g1 = 0
    double g2MaxSlope = 0.0;     // its slope d g2 / d g1 there (to the right)
};

// The stability region as half-planes in closed form, where the Routh/Jury
// conditions are affine in the gains: continuous loops of degree ≤ 3 whose two
// highest coefficients do not depend on the gains, discrete loops of degree ≤ 2
// whose leading coefficient does not. Otherwise std::nullopt (use a sweep).
std::optional<std::vector<HalfPlane>> linearStabilityConditions(const AffineCharacteristic &loop);

RegionEdges regionEdges(const std::vector<HalfPlane> &conditions);

} // namespace ssl::lti
