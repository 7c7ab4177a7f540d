#include "lti/StateSpace.h"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace ssl::lti {

StateSpace StateSpace::fromTransferFunction(const TransferFunction &tf)
{
    if (!tf.isProper())
        throw std::invalid_argument("state-space realisation needs a proper transfer function");
    const Polynomial den = tf.denominator().monic();
    const Polynomial num = tf.numerator() * (1.0 / tf.denominator().leading());
    const int n = den.degree();

    StateSpace ss;
    ss.ts_s = tf.sampleTime();
    ss.d = num.coefficient(n);
    ss.a = Eigen::MatrixXd::Zero(n, n);
    ss.b = Eigen::VectorXd::Zero(n);
    ss.c = Eigen::RowVectorXd::Zero(n);
    if (n == 0)
        return ss;
    // x = [ξ, ξ', …, ξ^(n−1)]: ξ^(n) = −Σ aᵢ ξ^(i) + u, y = Σ (bᵢ − d aᵢ) ξ^(i) + d u.
    for (int i = 0; i + 1 < n; ++i)
        ss.a(i, i + 1) = 1.0;
    for (int i = 0; i < n; ++i) {
        ss.a(n - 1, i) = -den.coefficient(i);
        ss.c(i) = num.coefficient(i) - ss.d * den.coefficient(i);
    }
    ss.b(n - 1) = 1.0;
    return ss;
}

TransferFunction StateSpace::toTransferFunction() const
{
    const Polynomial den = characteristicPolynomial(a);
    Polynomial num = characteristicPolynomial(a - b * c) - den + den * d;
    // The leading terms of the two monic polynomials cancel exactly; remove
    // the rounding residue so the degree is right.
    num = num.trimmed(1e-12);
    if (isDiscrete())
        return TransferFunction::discrete(num, den, ts_s);
    return TransferFunction::continuous(num, den);
}

Polynomial characteristicPolynomial(const Eigen::MatrixXd &m)
{
    if (m.rows() == 0)
        return Polynomial::constant(1.0);
    Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
    std::vector<std::complex<double>> ev(static_cast<size_t>(m.rows()));
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        ev[static_cast<size_t>(i)] = solver.eigenvalues()(i);
    return Polynomial::fromRoots(ev);
}

} // namespace ssl::lti
