#include "ThesisGreedyAssignment.h"

#include <limits>

namespace ssl::ai {

namespace {
// The smallest entry among free rows and columns, optionally below a limit; false if none.
bool smallestFree(const Eigen::MatrixXd &d, const std::vector<int> &rowColumn, const std::vector<char> &columnUsed,
                  double below, Eigen::Index &row, Eigen::Index &col)
{
    double best = std::numeric_limits<double>::infinity();
    bool found = false;
    for (Eigen::Index i = 0; i < d.rows(); ++i) {
        if (rowColumn[static_cast<size_t>(i)] >= 0)
            continue;
        for (Eigen::Index j = 0; j < d.cols(); ++j) {
            if (columnUsed[static_cast<size_t>(j)])
                continue;
            if (d(i, j) < below && d(i, j) < best) {
                best = d(i, j);
                row = i;
                col = j;
                found = true;
            }
        }
    }
    return found;
}
} // namespace

std::vector<int> ThesisGreedyAssignment::assign(const Eigen::MatrixXd &distance, double threshold, Order order)
{
    std::vector<int> column(static_cast<size_t>(distance.rows()), -1);
    std::vector<char> used(static_cast<size_t>(distance.cols()), 0);
    Eigen::Index i = 0, j = 0;
    // Pairs below the threshold, closest first.
    while (smallestFree(distance, column, used, threshold, i, j)) {
        column[static_cast<size_t>(i)] = static_cast<int>(j);
        used[static_cast<size_t>(j)] = 1;
    }
    constexpr double kAny = std::numeric_limits<double>::infinity();
    if (order == Order::GlobalGreedy) {
        while (smallestFree(distance, column, used, kAny, i, j)) {
            column[static_cast<size_t>(i)] = static_cast<int>(j);
            used[static_cast<size_t>(j)] = 1;
        }
        return column;
    }
    for (Eigen::Index r = 0; r < distance.rows(); ++r) {
        if (column[static_cast<size_t>(r)] >= 0)
            continue;
        Eigen::Index bestCol = -1;
        for (Eigen::Index c = 0; c < distance.cols(); ++c)
            if (!used[static_cast<size_t>(c)] && (bestCol < 0 || distance(r, c) < distance(r, bestCol)))
                bestCol = c;
        column[static_cast<size_t>(r)] = static_cast<int>(bestCol);
        used[static_cast<size_t>(bestCol)] = 1;
    }
    return column;
}

} // namespace ssl::ai
