#include "FormationResult.h"

#include <algorithm>
#include <limits>

namespace ssl::ai {

FormationResult FormationResult::fromTargets(std::string method, const Points2 &starts, Points2 targets)
{
    FormationResult r;
    r.method = std::move(method);
    r.targets = std::move(targets);
    for (size_t i = 0; i < starts.size() && i < r.targets.size(); ++i) {
        const double d = (r.targets[i] - starts[i]).norm();
        r.totalDisplacement += d;
        r.maxDisplacement = std::max(r.maxDisplacement, d);
    }
    r.minSpacing = minimumSpacing(r.targets);
    return r;
}

FormationResult FormationResult::failure(std::string method, std::string error)
{
    FormationResult r;
    r.method = std::move(method);
    r.error = std::move(error);
    return r;
}

double FormationResult::minimumSpacing(const Points2 &points)
{
    if (points.size() < 2)
        return 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < points.size(); ++i)
        for (size_t j = i + 1; j < points.size(); ++j)
            best = std::min(best, (points[i] - points[j]).norm());
    return best;
}

} // namespace ssl::ai
