#include "CircleBruteForce.h"

#include "FittedCircle.h"
#include "FormationInput.h"

#include <cmath>
#include <limits>

namespace ssl::ai {

FormationResult CircleBruteForce::solve(const Points2 &robots, const Options &o)
{
    const std::string method = "brute_force";
    if (std::string e = FormationInput::validate(robots, 3, "circle"); !e.empty())
        return FormationResult::failure(method, e);
    const CircleSearchBox box = o.box ? *o.box : CircleSearchBox::around(robots);
    if (!box.valid() || o.cxSteps < 1 || o.cySteps < 1 || o.rSteps < 1)
        return FormationResult::failure(method, "invalid brute-force grid");
    const auto step = [](double lo, double hi, int n) { return n > 1 ? (hi - lo) / (n - 1) : 0.0; };
    const double dcx = step(box.cxMin, box.cxMax, o.cxSteps), dcy = step(box.cyMin, box.cyMax, o.cySteps),
                 dr = step(box.rMin, box.rMax, o.rSteps);
    std::vector<double> dist(robots.size());
    double best = std::numeric_limits<double>::infinity();
    FittedCircle bestCircle;
    for (int ix = 0; ix < o.cxSteps; ++ix) {
        const double cx = box.cxMin + ix * dcx;
        for (int iy = 0; iy < o.cySteps; ++iy) {
            const double cy = box.cyMin + iy * dcy;
            for (size_t i = 0; i < robots.size(); ++i)
                dist[i] = std::hypot(robots[i].x() - cx, robots[i].y() - cy);
            for (int ir = 0; ir < o.rSteps; ++ir) {
                const double r = box.rMin + ir * dr;
                double sum = 0.0; // eq. 5.60
                for (const double d : dist)
                    sum += std::abs(d - r);
                if (sum < best) {
                    best = sum;
                    bestCircle = FittedCircle{Eigen::Vector2d(cx, cy), r};
                }
            }
        }
    }
    FormationResult result = FormationResult::fromTargets(method, robots, bestCircle.projectAll(robots));
    result.description = bestCircle.describe();
    return result;
}

} // namespace ssl::ai
