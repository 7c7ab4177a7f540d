#include "lti/Jury.h"

#include <cmath>
#include <sstream>

namespace ssl::lti {

namespace {

// One Schur–Cohn step: q(z) = (aₘ P(z) − a₀ P*(z)) / z, with P*(z) = zᵐ P(1/z).
// qᵢ = aₘ a_{i+1} − a₀ a_{m−1−i}, i = 0 … m−1 (ascending). These are the
// rows of Jury's table (which writes every second row reversed).
void reduce(const double *a, int m, double *q)
{
    for (int i = 0; i < m; ++i)
        q[i] = a[m] * a[i + 1] - a[0] * a[m - 1 - i];
}

} // namespace

JuryResult jury(const Polynomial &input)
{
    JuryResult result;
    const int n = input.degree();
    if (n < 1) {
        result.stable = n == 0;
        return result;
    }
    const Polynomial p = input.leading() < 0.0 ? input * -1.0 : input;

    auto add = [&](std::string text, double lhs, double rhs) {
        result.conditions.push_back({std::move(text), lhs, rhs, lhs > rhs});
    };
    // The two necessary conditions Jury lists first; the row conditions below
    // are necessary and sufficient on their own.
    add("P(1) > 0", p(1.0), 0.0);
    add("(-1)^n P(-1) > 0", (n % 2 == 0 ? 1.0 : -1.0) * p(-1.0), 0.0);

    std::vector<double> row = p.ascending();
    result.rows.push_back(row);
    bool rowsOk = true;
    for (int m = n; m >= 1; --m) {
        std::ostringstream text;
        text << "row " << (n - m + 1) << ": |z^" << m << " coeff| > |z^0 coeff|";
        add(text.str(), std::abs(row[static_cast<size_t>(m)]), std::abs(row[0]));
        rowsOk = rowsOk && result.conditions.back().satisfied;
        if (m == 1)
            break;
        std::vector<double> next(static_cast<size_t>(m));
        reduce(row.data(), m, next.data());
        row = std::move(next);
        result.rows.push_back(row);
    }
    result.stable = rowsOk && result.conditions[0].satisfied && result.conditions[1].satisfied;
    return result;
}

bool isSchurStable(const double *c, int n)
{
    constexpr int kMax = 40;
    if (n < 1)
        return n == 0;
    if (n >= kMax)
        return jury(Polynomial(std::vector<double>(c, c + n + 1))).stable;
    double a[kMax];
    double q[kMax];
    for (int i = 0; i <= n; ++i)
        a[i] = c[i];
    for (int m = n; m >= 1; --m) {
        if (!(std::abs(a[0]) < std::abs(a[m])))
            return false;
        reduce(a, m, q);
        for (int i = 0; i < m; ++i)
            a[i] = q[i];
    }
    return true;
}

} // namespace ssl::lti
