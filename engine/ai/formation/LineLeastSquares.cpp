#include "LineLeastSquares.h"

#include "FittedLine.h"
#include "FormationInput.h"

#include <cmath>

namespace ssl::ai {

FormationResult LineLeastSquares::solve(const Points2 &robots)
{
    const std::string method = "least_squares";
    if (std::string e = FormationInput::validate(robots, 2, "line"); !e.empty())
        return FormationResult::failure(method, e);
    const double n = static_cast<double>(robots.size());
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (const auto &p : robots) {
        sx += p.x();
        sy += p.y();
        sxx += p.x() * p.x();
        syy += p.y() * p.y();
        sxy += p.x() * p.y();
    }
    const double numerator = (syy - sy * sy / n) - (sxx - sx * sx / n); // eq. 5.52
    const double denominator = sx * sy / n - sxy;
    std::vector<FittedLine> candidates;
    const Eigen::Vector2d mean(sx / n, sy / n);
    if (std::abs(denominator) <= 1e-12 * (std::abs(numerator) + std::abs(sxx) + std::abs(syy) + 1e-300)) {
        // B is infinite (no x–y covariance): the roots of 5.51 degenerate to b = 0 and a
        // vertical line, which y = a + b·x cannot express; both go through the mean.
        FittedLine horizontal, vertical;
        horizontal.point = vertical.point = mean;
        vertical.direction = Eigen::Vector2d::UnitY();
        candidates = {horizontal, vertical};
    } else {
        const double B = 0.5 * numerator / denominator;
        for (const double b : {-B + std::sqrt(B * B + 1.0), -B - std::sqrt(B * B + 1.0)}) { // eq. 5.51
            const double a = (sy - b * sx) / n;                                              // eq. 5.50
            candidates.push_back(FittedLine::fromInterceptSlope(a, b));
        }
    }
    const FittedLine &best = candidates[0].totalDistance(robots) <= candidates[1].totalDistance(robots) ? candidates[0]
                                                                                                         : candidates[1];
    FormationResult r = FormationResult::fromTargets(method, robots, best.projectAll(robots));
    r.description = best.describe();
    return r;
}

} // namespace ssl::ai
