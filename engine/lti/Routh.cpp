#include "lti/Routh.h"

#include <algorithm>
#include <cmath>

namespace ssl::lti {

namespace {

double relativeEpsilon(const std::vector<double> &coefficients)
{
    double largest = 0.0;
    for (double c : coefficients)
        largest = std::max(largest, std::abs(c));
    return 1e-9 * (largest > 0.0 ? largest : 1.0);
}

bool allZero(const std::vector<double> &row, double tol)
{
    return std::all_of(row.begin(), row.end(), [tol](double v) { return std::abs(v) <= tol; });
}

} // namespace

RouthResult routh(const Polynomial &p)
{
    RouthResult result;
    const int n = p.degree();
    if (n < 1) {
        result.stable = n == 0; // a non-zero constant has no roots
        return result;
    }
    const std::vector<double> desc = p.descending();
    const double tol = 1e-12 * [&] {
        double m = 0.0;
        for (double c : desc)
            m = std::max(m, std::abs(c));
        return m;
    }();
    const double eps = relativeEpsilon(desc);
    const size_t width = static_cast<size_t>(n / 2 + 1);

    std::vector<double> r0(width, 0.0), r1(width, 0.0);
    for (int i = 0; i <= n; ++i)
        (i % 2 == 0 ? r0 : r1)[static_cast<size_t>(i / 2)] = desc[static_cast<size_t>(i)];
    result.rows.push_back(r0);
    result.rows.push_back(r1);

    for (int k = 2; k <= n; ++k) {
        std::vector<double> &above = result.rows[static_cast<size_t>(k - 1)];
        const std::vector<double> &above2 = result.rows[static_cast<size_t>(k - 2)];
        if (allZero(above, tol)) {
            // Auxiliary polynomial A(s) from row k−2 (power n−k+2, stepping by 2);
            // replace the zero row by the coefficients of A'(s).
            result.zeroRow = true;
            const int power = n - k + 2;
            for (size_t j = 0; j < width; ++j) {
                const int pw = power - 2 * static_cast<int>(j);
                above[j] = pw > 0 ? above2[j] * pw : 0.0;
            }
        }
        if (std::abs(above[0]) <= tol) {
            result.epsilonUsed = true;
            above[0] = eps;
        }
        std::vector<double> row(width, 0.0);
        for (size_t j = 0; j + 1 < width; ++j)
            row[j] = (above[0] * above2[j + 1] - above2[0] * above[j + 1]) / above[0];
        result.rows.push_back(std::move(row));
    }
    if (std::abs(result.rows.back()[0]) <= tol) {
        result.epsilonUsed = true;
        result.rows.back()[0] = eps;
    }

    for (size_t k = 1; k < result.rows.size(); ++k)
        if ((result.rows[k][0] > 0.0) != (result.rows[k - 1][0] > 0.0))
            ++result.signChanges;
    result.stable = result.signChanges == 0 && !result.zeroRow && !result.epsilonUsed;
    return result;
}

bool isHurwitzStable(const double *c, int n)
{
    // Routh's first column, computed in place on two rolling rows.
    constexpr int kMax = 40;
    if (n < 1)
        return n == 0;
    if (n >= kMax)
        return routh(Polynomial(std::vector<double>(c, c + n + 1))).stable;
    double a[kMax / 2 + 1] = {};
    double b[kMax / 2 + 1] = {};
    const int width = n / 2 + 1;
    const double sign = c[n] > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i <= n; ++i) {
        const double v = sign * c[n - i];
        if (!(v > 0.0))
            return false; // a necessary condition: all coefficients of one sign
        (i % 2 == 0 ? a : b)[i / 2] = v;
    }
    double *above2 = a;
    double *above = b;
    for (int k = 2; k <= n; ++k) {
        if (!(above[0] > 0.0))
            return false;
        for (int j = 0; j + 1 < width; ++j)
            above2[j] = (above[0] * above2[j + 1] - above2[0] * above[j + 1]) / above[0];
        above2[width - 1] = 0.0;
        std::swap(above, above2);
    }
    return above[0] > 0.0;
}

} // namespace ssl::lti
