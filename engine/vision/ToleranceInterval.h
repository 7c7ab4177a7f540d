#pragma once

namespace ssl::vision {

// Two-sided normal tolerance interval (issue 17: a colour class seen on few
// robots must reach the paint of the ones it has not seen). From n samples
// of a normal variable with sample mean m and sample standard deviation s,
// [m − k·s, m + k·s] holds at least `coverage` of the population with
// probability `confidence`. k by Howe's approximation,
//   k = z((1 + coverage) / 2) · sqrt((n − 1)(1 + 1/n) / χ²(1 − confidence; n − 1)),
// the χ² quantile by Wilson–Hilferty; within 1 % of the exact tables for
// n ≥ 4 at the usual coverages and confidences.
class ToleranceInterval
{
public:
    // k for n ≥ 2 samples (n < 2: +infinity); coverage, confidence in (0, 1).
    static double factor(int n, double coverage, double confidence);
    // The standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9 relative).
    static double normalQuantile(double p);
    // The χ² distribution's p-quantile with `dof` degrees of freedom (Wilson–Hilferty).
    static double chiSquareQuantile(double p, int dof);
};

} // namespace ssl::vision
