#pragma once

#include <complex>
#include <initializer_list>
#include <vector>

namespace ssl::lti {

// A real polynomial c0 + c1·x + … + cn·xⁿ, stored in ascending powers.
// Used for numerators and denominators in s and in z.
class Polynomial
{
public:
    Polynomial() = default; // the zero polynomial
    explicit Polynomial(std::vector<double> ascending);

    // Coefficients in descending powers, as control texts (and MATLAB) write them.
    static Polynomial fromDescending(const std::vector<double> &descending);
    static Polynomial constant(double c);
    static Polynomial monomial(int power, double coefficient = 1.0);
    // ∏ (x − rᵢ) · leading. Complex roots must come in conjugate pairs; the
    // (rounding-level) imaginary residue of the product is dropped.
    static Polynomial fromRoots(const std::vector<std::complex<double>> &roots, double leading = 1.0);

    int degree() const { return static_cast<int>(m_c.size()) - 1; } // −1 for the zero polynomial
    bool isZero() const { return m_c.empty(); }
    double coefficient(int power) const;
    double leading() const { return m_c.empty() ? 0.0 : m_c.back(); }
    const std::vector<double> &ascending() const { return m_c; }
    std::vector<double> descending() const;

    double operator()(double x) const;
    std::complex<double> operator()(std::complex<double> x) const;

    Polynomial operator+(const Polynomial &o) const;
    Polynomial operator-(const Polynomial &o) const;
    Polynomial operator*(const Polynomial &o) const;
    Polynomial operator*(double k) const;
    bool operator==(const Polynomial &o) const { return m_c == o.m_c; }

    Polynomial derivative() const;
    Polynomial monic() const;
    // Drops leading coefficients whose magnitude is below relTol × the largest one.
    Polynomial trimmed(double relTol) const;

    // Roots as eigenvalues of the companion matrix (Eigen). Exact zero roots
    // (vanishing low coefficients) are returned as exact zeros.
    std::vector<std::complex<double>> roots() const;

private:
    void normalize(); // drop exactly-zero leading coefficients
    std::vector<double> m_c;
};

} // namespace ssl::lti
