#include "lti/Polynomial.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace ssl::lti {

Polynomial::Polynomial(std::vector<double> ascending)
    : m_c(std::move(ascending))
{
    normalize();
}

Polynomial Polynomial::fromDescending(const std::vector<double> &descending)
{
    return Polynomial(std::vector<double>(descending.rbegin(), descending.rend()));
}

Polynomial Polynomial::constant(double c)
{
    return Polynomial(std::vector<double>{c});
}

Polynomial Polynomial::monomial(int power, double coefficient)
{
    std::vector<double> c(static_cast<size_t>(std::max(power, 0)) + 1, 0.0);
    c.back() = coefficient;
    return Polynomial(std::move(c));
}

Polynomial Polynomial::fromRoots(const std::vector<std::complex<double>> &roots, double leading)
{
    std::vector<std::complex<double>> c{std::complex<double>(leading, 0.0)};
    for (const auto &r : roots) {
        std::vector<std::complex<double>> next(c.size() + 1, 0.0);
        for (size_t i = 0; i < c.size(); ++i) {
            next[i + 1] += c[i];
            next[i] -= r * c[i];
        }
        c = std::move(next);
    }
    std::vector<double> real(c.size());
    std::transform(c.begin(), c.end(), real.begin(), [](const std::complex<double> &v) { return v.real(); });
    return Polynomial(std::move(real));
}

double Polynomial::coefficient(int power) const
{
    return (power < 0 || power > degree()) ? 0.0 : m_c[static_cast<size_t>(power)];
}

std::vector<double> Polynomial::descending() const
{
    return std::vector<double>(m_c.rbegin(), m_c.rend());
}

double Polynomial::operator()(double x) const
{
    double acc = 0.0;
    for (auto it = m_c.rbegin(); it != m_c.rend(); ++it)
        acc = acc * x + *it;
    return acc;
}

std::complex<double> Polynomial::operator()(std::complex<double> x) const
{
    std::complex<double> acc = 0.0;
    for (auto it = m_c.rbegin(); it != m_c.rend(); ++it)
        acc = acc * x + *it;
    return acc;
}

Polynomial Polynomial::operator+(const Polynomial &o) const
{
    std::vector<double> c(std::max(m_c.size(), o.m_c.size()), 0.0);
    for (size_t i = 0; i < m_c.size(); ++i)
        c[i] += m_c[i];
    for (size_t i = 0; i < o.m_c.size(); ++i)
        c[i] += o.m_c[i];
    return Polynomial(std::move(c));
}

Polynomial Polynomial::operator-(const Polynomial &o) const
{
    return *this + o * -1.0;
}

Polynomial Polynomial::operator*(const Polynomial &o) const
{
    if (isZero() || o.isZero())
        return {};
    std::vector<double> c(m_c.size() + o.m_c.size() - 1, 0.0);
    for (size_t i = 0; i < m_c.size(); ++i)
        for (size_t j = 0; j < o.m_c.size(); ++j)
            c[i + j] += m_c[i] * o.m_c[j];
    return Polynomial(std::move(c));
}

Polynomial Polynomial::operator*(double k) const
{
    std::vector<double> c(m_c);
    for (double &v : c)
        v *= k;
    return Polynomial(std::move(c));
}

Polynomial Polynomial::derivative() const
{
    if (degree() < 1)
        return {};
    std::vector<double> c(m_c.size() - 1);
    for (size_t i = 1; i < m_c.size(); ++i)
        c[i - 1] = static_cast<double>(i) * m_c[i];
    return Polynomial(std::move(c));
}

Polynomial Polynomial::monic() const
{
    return isZero() ? Polynomial{} : *this * (1.0 / leading());
}

Polynomial Polynomial::trimmed(double relTol) const
{
    double largest = 0.0;
    for (double v : m_c)
        largest = std::max(largest, std::abs(v));
    std::vector<double> c(m_c);
    while (!c.empty() && std::abs(c.back()) <= relTol * largest)
        c.pop_back();
    return Polynomial(std::move(c));
}

std::vector<std::complex<double>> Polynomial::roots() const
{
    std::vector<std::complex<double>> result;
    if (degree() < 1)
        return result;
    // Factor out exact roots at zero so they are reported exactly.
    size_t low = 0;
    while (low < m_c.size() && m_c[low] == 0.0)
        ++low;
    result.assign(low, std::complex<double>(0.0, 0.0));
    const int n = degree() - static_cast<int>(low);
    if (n == 0)
        return result;
    if (n == 1) {
        result.emplace_back(-m_c[low] / m_c[low + 1], 0.0);
        return result;
    }
    // Companion matrix of the monic polynomial: its eigenvalues are the roots.
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    const double lead = m_c.back();
    for (int i = 0; i < n; ++i)
        companion(0, i) = -m_c[low + static_cast<size_t>(n - 1 - i)] / lead;
    for (int i = 1; i < n; ++i)
        companion(i, i - 1) = 1.0;
    Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
    const auto &ev = solver.eigenvalues();
    for (int i = 0; i < n; ++i)
        result.push_back(ev(i));
    std::sort(result.begin(), result.end(), [](const auto &a, const auto &b) {
        return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    });
    return result;
}

void Polynomial::normalize()
{
    while (!m_c.empty() && m_c.back() == 0.0)
        m_c.pop_back();
}

} // namespace ssl::lti
