#include "LineExact.h"

#include "FormationInput.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::ai {

FittedLine LineExact::fit(const Points2 &robots)
{
    const size_t n = robots.size();
    FittedLine best;
    double bestCost = std::numeric_limits<double>::infinity();
    struct Other
    {
        double angle; // direction of the other robot from the pivot, in [0, π)
        double dx, dy;
    };
    std::vector<Other> others;
    others.reserve(n);
    for (size_t pivot = 0; pivot < n; ++pivot) {
        others.clear();
        double sumDx = 0.0, sumDy = 0.0;
        for (size_t j = 0; j < n; ++j) {
            if (j == pivot)
                continue;
            double dx = robots[j].x() - robots[pivot].x(), dy = robots[j].y() - robots[pivot].y();
            // Only the line through the pivot matters, not the side: flip the vector into
            // the upper half plane so that its angle is in [0, π) and the sign rule below holds.
            if (dy < 0.0 || (dy == 0.0 && dx < 0.0)) {
                dx = -dx;
                dy = -dy;
            }
            double a = std::atan2(dy, dx);
            if (a >= M_PI)
                a = 0.0;
            others.push_back({a, dx, dy});
            sumDx += dx;
            sumDy += dy;
        }
        std::sort(others.begin(), others.end(), [](const Other &l, const Other &r) { return l.angle < r.angle; });
        // At θ = φ_k the signed distance dy·cosθ − dx·sinθ of robot j is > 0 when φ_j > θ,
        // < 0 when φ_j < θ, 0 when equal: f(θ) = cosθ·(Y⁺ − Y⁻) − sinθ·(X⁺ − X⁻).
        double beforeDx = 0.0, beforeDy = 0.0; // sums over robots with φ_j < θ (ties contribute 0 either way)
        for (size_t k = 0; k < others.size(); ++k) {
            const double theta = others[k].angle;
            const double afterDx = sumDx - beforeDx, afterDy = sumDy - beforeDy;
            const double c = std::cos(theta), s = std::sin(theta);
            const double cost = std::abs(c * (afterDy - beforeDy) - s * (afterDx - beforeDx));
            if (cost < bestCost) {
                bestCost = cost;
                best.point = robots[pivot];
                best.direction = Eigen::Vector2d(c, s);
            }
            beforeDx += others[k].dx;
            beforeDy += others[k].dy;
        }
    }
    return best;
}

FormationResult LineExact::solve(const Points2 &robots)
{
    const std::string method = "exact";
    if (std::string e = FormationInput::validate(robots, 2, "line"); !e.empty())
        return FormationResult::failure(method, e);
    const FittedLine line = fit(robots);
    FormationResult r = FormationResult::fromTargets(method, robots, line.projectAll(robots));
    r.description = line.describe();
    return r;
}

} // namespace ssl::ai
