#pragma once

#include <Eigen/Core>

#include <vector>

namespace ssl::ai {

// Step S4 of the thesis's heuristics (5.3.1.1, reused by 5.3.2.1 S3): a
// robots × locations distance matrix; pairs closer than the threshold d_t are
// assigned first, the closest first; then the remaining robots take their
// nearest remaining location. An assigned location's column is removed.
//
// The text leaves open in which order "the remaining" robots choose: RobotOrder
// (each robot in input order takes its nearest free location — the literal
// reading of "each robot is assigned to its desired location with the minimum
// distance") or GlobalGreedy (the smallest remaining entry of the matrix next).
// Both give the thesis's 427 (Table 5.3) and 882 (Table 5.4) on Table 5.2.
class ThesisGreedyAssignment
{
public:
    enum class Order { RobotOrder, GlobalGreedy };
    // distance(i, j): robot i to location j; rows ≤ columns. Returns the column of each row.
    static std::vector<int> assign(const Eigen::MatrixXd &distance, double threshold, Order order);
};

} // namespace ssl::ai
