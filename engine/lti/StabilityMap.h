#pragma once

#include "lti/GainParametrizedController.h"

#include <cstdint>
#include <vector>

namespace ssl::lti {

// One axis of a gain grid: `steps` values from min to max inclusive.
struct GainAxis
{
    double min = 0.0;
    double max = 1.0;
    int steps = 100;
    double value(int i) const { return steps > 1 ? min + (max - min) * i / (steps - 1) : min; }
};

enum class StabilityMethod {
    Analytic,     // Routh (s) or Jury (z) on the characteristic polynomial
    PoleMagnitude // eigenvalues of the companion matrix: Re < 0 (s) or |z| < 1 (z)
};

// Which points of a 2-D gain grid give a stable closed loop (thesis Figs. 3.17 and the
// Routh regions of eqs. 3.13, 3.24).
struct StabilityMap
{
    GainAxis x; // gain 1
    GainAxis y; // gain 2
    std::vector<std::uint8_t> stable; // row-major: index = iy·x.steps + ix; 1 = stable

    bool at(int ix, int iy) const { return stable[static_cast<size_t>(iy * x.steps + ix)] != 0; }
    double stableFraction() const;
};

bool isStable(const Polynomial &characteristic, Domain domain, StabilityMethod method = StabilityMethod::Analytic);

StabilityMap sweepStability(const AffineCharacteristic &loop, const GainAxis &x, const GainAxis &y,
                            StabilityMethod method = StabilityMethod::Analytic);

} // namespace ssl::lti
