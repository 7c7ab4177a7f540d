#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ssl::ai {

using Points2 = std::vector<Eigen::Vector2d>;

// What every formation method returns: one target per robot, in the input
// order of the robots, and the metrics the thesis compares (Tables 5.3/5.4)
// plus the ones that matter on a field. Lengths are in the unit of the input
// (metres inside the engine; the thesis report feeds its own "units").
struct FormationResult
{
    std::string method;
    Points2 targets;
    double totalDisplacement = 0.0; // Σ ‖target_i − start_i‖
    double maxDisplacement = 0.0;   // max ‖target_i − start_i‖
    double minSpacing = 0.0;        // smallest distance between two targets
    double time_us = 0.0;           // wall time of the solve
    std::string description;        // the fitted shape, for humans
    std::string error;              // non-empty: the method failed (the rest is meaningless)

    bool ok() const { return error.empty(); }

    // Fills the metrics from the starts and the targets.
    static FormationResult fromTargets(std::string method, const Points2 &starts, Points2 targets);
    static FormationResult failure(std::string method, std::string error);
    static double minimumSpacing(const Points2 &points);
};

} // namespace ssl::ai
