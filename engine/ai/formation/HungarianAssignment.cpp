#include "HungarianAssignment.h"

#include <limits>

namespace ssl::ai {

std::vector<int> HungarianAssignment::solve(const Eigen::MatrixXd &costIn)
{
    // Rows are scanned along their columns: a row-major copy keeps that contiguous.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cost = costIn;
    const Eigen::Index n = cost.rows();
    const Eigen::Index m = cost.cols();
    if (n == 0)
        return {};
    if (m < n)
        return {}; // not assignable: the caller checks sizes
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // 1-based potentials u (rows), v (columns); p[j] = row matched to column j (0 = none).
    std::vector<double> u(static_cast<size_t>(n + 1), 0.0), v(static_cast<size_t>(m + 1), 0.0);
    std::vector<Eigen::Index> p(static_cast<size_t>(m + 1), 0), way(static_cast<size_t>(m + 1), 0);
    std::vector<double> minv(static_cast<size_t>(m + 1));
    std::vector<char> used(static_cast<size_t>(m + 1));
    for (Eigen::Index i = 1; i <= n; ++i) {
        p[0] = i;
        Eigen::Index j0 = 0;
        std::fill(minv.begin(), minv.end(), kInf);
        std::fill(used.begin(), used.end(), 0);
        do {
            used[static_cast<size_t>(j0)] = 1;
            const Eigen::Index i0 = p[static_cast<size_t>(j0)];
            double delta = kInf;
            Eigen::Index j1 = 0;
            for (Eigen::Index j = 1; j <= m; ++j) {
                const size_t sj = static_cast<size_t>(j);
                if (used[sj])
                    continue;
                const double cur = cost(i0 - 1, j - 1) - u[static_cast<size_t>(i0)] - v[sj];
                if (cur < minv[sj]) {
                    minv[sj] = cur;
                    way[sj] = j0;
                }
                if (minv[sj] < delta) {
                    delta = minv[sj];
                    j1 = j;
                }
            }
            for (Eigen::Index j = 0; j <= m; ++j) {
                const size_t sj = static_cast<size_t>(j);
                if (used[sj]) {
                    u[static_cast<size_t>(p[sj])] += delta;
                    v[sj] -= delta;
                } else {
                    minv[sj] -= delta;
                }
            }
            if (j1 == 0)
                return {}; // only non-finite costs left: no assignment (callers check)
            j0 = j1;
        } while (p[static_cast<size_t>(j0)] != 0);
        do {
            const Eigen::Index j1 = way[static_cast<size_t>(j0)];
            p[static_cast<size_t>(j0)] = p[static_cast<size_t>(j1)];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> column(static_cast<size_t>(n), -1);
    for (Eigen::Index j = 1; j <= m; ++j)
        if (p[static_cast<size_t>(j)] != 0)
            column[static_cast<size_t>(p[static_cast<size_t>(j)] - 1)] = static_cast<int>(j - 1);
    return column;
}

double HungarianAssignment::cost(const Eigen::MatrixXd &c, const std::vector<int> &columnOfRow)
{
    double total = 0.0;
    for (size_t i = 0; i < columnOfRow.size(); ++i)
        total += c(static_cast<Eigen::Index>(i), columnOfRow[i]);
    return total;
}

} // namespace ssl::ai
