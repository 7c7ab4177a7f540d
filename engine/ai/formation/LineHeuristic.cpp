#include "LineHeuristic.h"

#include "FittedLine.h"
#include "FormationInput.h"

#include <cmath>

namespace ssl::ai {

namespace {
bool lessXY(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}
} // namespace

FormationResult LineHeuristic::solve(const Points2 &robots, const Options &options)
{
    const std::string method = "heuristic";
    if (std::string e = FormationInput::validate(robots, 2, "line"); !e.empty())
        return FormationResult::failure(method, e);
    const size_t n = robots.size();
    // S1: min-x and max-x robots. Ties in x (the thesis does not consider them) are
    // broken by y so that the two robots always differ.
    size_t iMin = 0, iMax = 0;
    for (size_t i = 1; i < n; ++i) {
        if (lessXY(robots[i], robots[iMin]))
            iMin = i;
        if (lessXY(robots[iMax], robots[i]))
            iMax = i;
    }
    const double dx = robots[iMax].x() - robots[iMin].x(); // eq. 5.39
    const double dy = robots[iMax].y() - robots[iMin].y(); // eq. 5.40
    const double alpha = std::atan2(dy, dx);                // eq. 5.41 (atan2: also when Δx = 0)
    const double length = std::hypot(dx, dy);               // eq. 5.43
    // S3: n − 2 equidistant locations, eqs. 5.44–5.45.
    Points2 locations;
    for (size_t j = 1; j + 1 < n; ++j) {
        const double s = static_cast<double>(j) * length / static_cast<double>(n - 1);
        locations.emplace_back(robots[iMin].x() + s * std::cos(alpha), robots[iMin].y() + s * std::sin(alpha));
    }
    std::vector<size_t> movers;
    for (size_t i = 0; i < n; ++i)
        if (i != iMin && i != iMax)
            movers.push_back(i);
    Eigen::MatrixXd d(static_cast<Eigen::Index>(movers.size()), static_cast<Eigen::Index>(locations.size()));
    for (size_t r = 0; r < movers.size(); ++r)
        for (size_t c = 0; c < locations.size(); ++c)
            d(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = (robots[movers[r]] - locations[c]).norm();
    const std::vector<int> column = ThesisGreedyAssignment::assign(d, options.threshold, options.order); // S4
    Points2 targets = robots;
    for (size_t r = 0; r < movers.size(); ++r)
        targets[movers[r]] = locations[static_cast<size_t>(column[r])];
    FormationResult result = FormationResult::fromTargets(method, robots, targets);
    FittedLine line;
    line.point = robots[iMin];
    line.direction = Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
    result.description = line.describe() + ", robots " + std::to_string(iMin + 1) + " and " +
                         std::to_string(iMax + 1) + " fixed";
    return result;
}

} // namespace ssl::ai
