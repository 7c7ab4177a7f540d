#include "vision/ToleranceInterval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::vision {

double ToleranceInterval::normalQuantile(double p)
{
    // Acklam's coefficients.
    static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                   1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                   6.680131188771972e+01,  -1.328068155288572e+01};
    static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                   3.754408661907416e+00};
    constexpr double kLow = 0.02425;
    if (!(p > 0.0))
        return -std::numeric_limits<double>::infinity();
    if (!(p < 1.0))
        return std::numeric_limits<double>::infinity();
    if (p < kLow) {
        const double q = std::sqrt(-2.0 * std::log(p));
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5])
               / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    }
    if (p > 1.0 - kLow)
        return -normalQuantile(1.0 - p);
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q
           / (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

double ToleranceInterval::chiSquareQuantile(double p, int dof)
{
    const double v = double(dof), h = 2.0 / (9.0 * v);
    const double t = 1.0 - h + normalQuantile(p) * std::sqrt(h);
    return v * std::max(0.0, t * t * t);
}

double ToleranceInterval::factor(int n, double coverage, double confidence)
{
    if (n < 2)
        return std::numeric_limits<double>::infinity();
    const double chi = chiSquareQuantile(1.0 - confidence, n - 1);
    if (!(chi > 0.0))
        return std::numeric_limits<double>::infinity();
    const double nu = double(n - 1);
    return normalQuantile(0.5 * (1.0 + coverage)) * std::sqrt(nu * (1.0 + 1.0 / double(n)) / chi);
}

} // namespace ssl::vision
