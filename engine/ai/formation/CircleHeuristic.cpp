#include "CircleHeuristic.h"

#include "FittedCircle.h"
#include "FormationInput.h"

#include <cmath>

namespace ssl::ai {

namespace {
bool lessXY(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}
} // namespace

FormationResult CircleHeuristic::solve(const Points2 &robots, const Options &options)
{
    const std::string method = "heuristic";
    if (std::string e = FormationInput::validate(robots, 3, "circle"); !e.empty())
        return FormationResult::failure(method, e);
    const size_t n = robots.size();
    size_t iMin = 0, iMax = 0; // S1 (ties in x broken by y)
    for (size_t i = 1; i < n; ++i) {
        if (lessXY(robots[i], robots[iMin]))
            iMin = i;
        if (lessXY(robots[iMax], robots[i]))
            iMax = i;
    }
    const Eigen::Vector2d delta = robots[iMax] - robots[iMin];
    const double alpha = std::atan2(delta.y(), delta.x());         // eq. 5.41
    const double diameter = delta.norm();                           // eq. 5.43
    const Eigen::Vector2d center = 0.5 * (robots[iMax] + robots[iMin]); // eqs. 5.55–5.56
    double start = alpha;
    size_t fixedRobot = iMax;
    size_t firstJ = 1;
    if (options.fixed == Fixed::FixMinX) {
        start = alpha + M_PI;
        fixedRobot = iMin;
    } else if (options.fixed == Fixed::NoneFixed) {
        fixedRobot = n; // none
        firstJ = 0;
    }
    Points2 locations;
    for (size_t j = firstJ; j < n; ++j) { // eqs. 5.57–5.58
        const double a = start + static_cast<double>(j) * 2.0 * M_PI / static_cast<double>(n);
        locations.emplace_back(center.x() + diameter / 2 * std::cos(a), center.y() + diameter / 2 * std::sin(a));
    }
    std::vector<size_t> movers;
    for (size_t i = 0; i < n; ++i)
        if (i != fixedRobot)
            movers.push_back(i);
    Eigen::MatrixXd d(static_cast<Eigen::Index>(movers.size()), static_cast<Eigen::Index>(locations.size()));
    for (size_t r = 0; r < movers.size(); ++r)
        for (size_t c = 0; c < locations.size(); ++c)
            d(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = (robots[movers[r]] - locations[c]).norm();
    const std::vector<int> column = ThesisGreedyAssignment::assign(d, options.threshold, options.order); // S3
    Points2 targets = robots;
    for (size_t r = 0; r < movers.size(); ++r)
        targets[movers[r]] = locations[static_cast<size_t>(column[r])];
    FormationResult result = FormationResult::fromTargets(method, robots, targets);
    FittedCircle circle{center, diameter / 2};
    result.description = circle.describe() +
                         (fixedRobot < n ? ", robot " + std::to_string(fixedRobot + 1) + " fixed" : std::string());
    return result;
}

} // namespace ssl::ai
