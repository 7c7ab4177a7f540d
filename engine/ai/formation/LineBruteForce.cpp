#include "LineBruteForce.h"

#include "FittedLine.h"
#include "FormationInput.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::ai {

FormationResult LineBruteForce::solve(const Points2 &robots, const Options &o)
{
    const std::string method = "brute_force";
    if (std::string e = FormationInput::validate(robots, 2, "line"); !e.empty())
        return FormationResult::failure(method, e);
    if (o.aSteps < 1 || o.bSteps < 1 || !(o.bMin <= o.bMax) || !std::isfinite(o.bMin) || !std::isfinite(o.bMax))
        return FormationResult::failure(method, "invalid brute-force grid");
    double aMin = o.aMin, aMax = o.aMax;
    if (o.autoInterceptRange) {
        aMin = std::numeric_limits<double>::infinity();
        aMax = -aMin;
        for (const auto &p : robots)
            for (const double b : {o.bMin, o.bMax}) {
                aMin = std::min(aMin, p.y() - b * p.x());
                aMax = std::max(aMax, p.y() - b * p.x());
            }
    }
    if (!(aMin <= aMax) || !std::isfinite(aMin) || !std::isfinite(aMax))
        return FormationResult::failure(method, "invalid brute-force intercept interval");
    const auto step = [](double lo, double hi, int n) { return n > 1 ? (hi - lo) / (n - 1) : 0.0; };
    const double da = step(aMin, aMax, o.aSteps), db = step(o.bMin, o.bMax, o.bSteps);
    std::vector<double> residual(robots.size());
    double best = std::numeric_limits<double>::infinity(), bestA = aMin, bestB = o.bMin;
    for (int ib = 0; ib < o.bSteps; ++ib) {
        const double b = o.bMin + ib * db;
        const double norm = 1.0 / std::sqrt(1.0 + b * b);
        for (size_t i = 0; i < robots.size(); ++i)
            residual[i] = robots[i].y() - b * robots[i].x();
        for (int ia = 0; ia < o.aSteps; ++ia) {
            const double a = aMin + ia * da;
            double sum = 0.0;
            for (const double r : residual)
                sum += std::abs(r - a);
            sum *= norm; // eq. 5.46
            if (sum < best) {
                best = sum;
                bestA = a;
                bestB = b;
            }
        }
    }
    const FittedLine line = FittedLine::fromInterceptSlope(bestA, bestB);
    FormationResult r = FormationResult::fromTargets(method, robots, line.projectAll(robots));
    r.description = line.describe();
    return r;
}

} // namespace ssl::ai
