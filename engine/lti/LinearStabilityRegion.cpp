#include "lti/LinearStabilityRegion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::lti {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Affine
{
    double c0, c1, c2;
};

Affine coefficient(const AffineCharacteristic &l, int power)
{
    return {l.base.coefficient(power), l.perGain[0].coefficient(power), l.perGain[1].coefficient(power)};
}

bool constantTerm(const Affine &a)
{
    return a.c1 == 0.0 && a.c2 == 0.0;
}

HalfPlane positive(const Affine &a, double scale, std::string source)
{
    return {scale * a.c0, scale * a.c1, scale * a.c2, std::move(source)};
}

} // namespace

std::optional<std::vector<HalfPlane>> linearStabilityConditions(const AffineCharacteristic &loop)
{
    const int n = loop.degree();
    std::vector<HalfPlane> out;
    const Affine lead = coefficient(loop, n);
    if (n < 1 || !constantTerm(lead) || lead.c0 == 0.0)
        return std::nullopt;
    const double s = lead.c0 > 0.0 ? 1.0 : -1.0; // make the leading coefficient positive

    if (loop.domain == Domain::Continuous) {
        // Routh first column for a3 s³ + a2 s² + a1 s + a0: a3, a2, (a2 a1 − a3 a0)/a2, a0.
        if (n > 3)
            return std::nullopt;
        const Affine a0 = coefficient(loop, 0);
        const Affine a1 = coefficient(loop, 1);
        out.push_back(positive(a0, s, "a0 > 0"));
        if (n >= 2)
            out.push_back(positive(a1, s, "a1 > 0"));
        if (n == 3) {
            const Affine a2 = coefficient(loop, 2);
            if (!constantTerm(a2))
                return std::nullopt;
            const double a3 = s * lead.c0;
            const double a2v = s * a2.c0;
            out.push_back({a2v, 0.0, 0.0, "a2 > 0"});
            // a2·a1 − a3·a0 > 0 is affine because a2 and a3 are constants.
            out.push_back({a2v * s * a1.c0 - a3 * s * a0.c0, a2v * s * a1.c1 - a3 * s * a0.c1,
                           a2v * s * a1.c2 - a3 * s * a0.c2, "a2*a1 - a3*a0 > 0"});
        }
        return out;
    }

    // Discrete, Jury: a2 z² + a1 z + a0 with a2 > 0: |a0| < a2, P(1) > 0, P(−1) > 0.
    if (n > 2)
        return std::nullopt;
    const Affine a0 = coefficient(loop, 0);
    const Affine a1 = coefficient(loop, 1);
    const double an = s * lead.c0;
    if (n == 1) {
        // |a0| < a1: both signs of a0.
        out.push_back({an - s * a0.c0, -s * a0.c1, -s * a0.c2, "a1 - a0 > 0"});
        out.push_back({an + s * a0.c0, s * a0.c1, s * a0.c2, "a1 + a0 > 0"});
        return out;
    }
    out.push_back({an - s * a0.c0, -s * a0.c1, -s * a0.c2, "a2 - a0 > 0"});
    out.push_back({an + s * a0.c0, s * a0.c1, s * a0.c2, "a2 + a0 > 0"});
    out.push_back({an + s * (a1.c0 + a0.c0), s * (a1.c1 + a0.c1), s * (a1.c2 + a0.c2), "P(1) > 0"});
    out.push_back({an + s * (a0.c0 - a1.c0), s * (a0.c1 - a1.c1), s * (a0.c2 - a1.c2), "P(-1) > 0"});
    return out;
}

RegionEdges regionEdges(const std::vector<HalfPlane> &conditions)
{
    // Lines g2 = a + b·g1 bounding g2 from below or above; pure g1 bounds.
    struct Line
    {
        double a, b;
    };
    std::vector<Line> lower, upper;
    double g1Lower = -kInf, g1Upper = kInf;
    for (const auto &h : conditions) {
        if (h.c2 == 0.0) {
            if (h.c1 > 0.0)
                g1Lower = std::max(g1Lower, -h.c0 / h.c1);
            else if (h.c1 < 0.0)
                g1Upper = std::min(g1Upper, -h.c0 / h.c1);
            continue;
        }
        const Line line{-h.c0 / h.c2, -h.c1 / h.c2};
        (h.c2 > 0.0 ? lower : upper).push_back(line);
    }
    auto highAt = [&](double g1) {
        double v = kInf;
        for (const auto &l : upper)
            v = std::min(v, l.a + l.b * g1);
        return v;
    };

    RegionEdges e;
    e.g2Min = kNaN;
    for (const auto &l : lower)
        if (l.b == 0.0)
            e.g2Min = std::isnan(e.g2Min) ? l.a : std::max(e.g2Min, l.a);

    const double high0 = highAt(0.0);
    e.g2MaxAtG1Zero = std::isfinite(high0) ? high0 : kNaN;
    e.g2MaxSlope = kNaN;
    if (!upper.empty()) {
        // The binding upper line just right of g1 = 0.
        const double probe = 1e-9;
        const Line *binding = &upper.front();
        for (const auto &l : upper)
            if (l.a + l.b * probe < binding->a + binding->b * probe)
                binding = &l;
        e.g2MaxSlope = binding->b;
    }

    // Extent in g1: where the lowest upper edge meets the highest lower edge.
    double left = g1Lower, right = g1Upper;
    for (const auto &lo : lower) {
        for (const auto &hi : upper) {
            const double db = hi.b - lo.b;
            if (db == 0.0)
                continue;
            const double g1 = (lo.a - hi.a) / db; // hi(g1) = lo(g1)
            if (db > 0.0)
                left = std::max(left, g1); // the gap opens to the right
            else
                right = std::min(right, g1);
        }
    }
    e.g1Min = std::isfinite(left) ? left : kNaN;
    e.g1Max = std::isfinite(right) ? right : kNaN;
    return e;
}

} // namespace ssl::lti
