#pragma once

#include <Eigen/Core>

#include <vector>

namespace ssl::ai {

// Minimum-cost assignment of rows to distinct columns (rows ≤ columns), the
// Hungarian algorithm in its O(n²·m) shortest-augmenting-path form with dual
// potentials. Costs must be finite; use a large finite value to forbid a pair.
class HungarianAssignment
{
public:
    // column[i] for every row i; empty when rows > columns or the costs are not finite.
    static std::vector<int> solve(const Eigen::MatrixXd &cost);
    static double cost(const Eigen::MatrixXd &cost, const std::vector<int> &columnOfRow);
};

} // namespace ssl::ai
