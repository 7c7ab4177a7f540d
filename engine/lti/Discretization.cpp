#include "lti/Discretization.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace ssl::lti {

namespace {

// e^{A h} and ∫₀^h e^{A σ} dσ B.
void holdIntegrals(const StateSpace &ss, double h, Eigen::MatrixXd &phi, Eigen::VectorXd &gamma)
{
    const int n = ss.order();
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n + 1, n + 1);
    block.topLeftCorner(n, n) = ss.a * h;
    block.topRightCorner(n, 1) = ss.b * h;
    const Eigen::MatrixXd e = block.exp();
    phi = e.topLeftCorner(n, n);
    gamma = e.topRightCorner(n, 1);
}

} // namespace

StateSpace zohDiscretize(const StateSpace &ss, double ts_s, double delay_s)
{
    if (ss.isDiscrete())
        throw std::invalid_argument("zohDiscretize needs a continuous model");
    if (!(ts_s > 0.0) || !std::isfinite(ts_s))
        throw std::invalid_argument("zohDiscretize needs a positive sample time");
    if (!(delay_s >= 0.0) || !std::isfinite(delay_s))
        throw std::invalid_argument("zohDiscretize needs a non-negative delay");

    const int n = ss.order();
    // Delays within a nanosecond of a sample boundary count as whole samples.
    double whole = std::floor(delay_s / ts_s + 1e-9);
    double fraction = delay_s - whole * ts_s;
    if (fraction < 1e-9 * ts_s)
        fraction = 0.0;
    const int d = static_cast<int>(whole);

    Eigen::MatrixXd phi;
    Eigen::VectorXd gamma0; // weight of u[k−d]
    Eigen::VectorXd gamma1 = Eigen::VectorXd::Zero(n); // weight of u[k−d−1]
    if (fraction == 0.0) {
        holdIntegrals(ss, ts_s, phi, gamma0);
    } else {
        Eigen::MatrixXd phiLate, phiEarly;
        Eigen::VectorXd gammaLate, gammaEarly;
        holdIntegrals(ss, ts_s - fraction, phiLate, gammaLate);
        holdIntegrals(ss, fraction, phiEarly, gammaEarly);
        phi = phiLate * phiEarly;
        gamma0 = gammaLate;
        gamma1 = phiLate * gammaEarly;
    }

    // Extra states hold past inputs: w₁ = u[k−1], …, w_m = u[k−m].
    const int m = d + (fraction > 0.0 ? 1 : 0);
    StateSpace out;
    out.ts_s = ts_s;
    out.a = Eigen::MatrixXd::Zero(n + m, n + m);
    out.b = Eigen::VectorXd::Zero(n + m);
    out.c = Eigen::RowVectorXd::Zero(n + m);
    out.a.topLeftCorner(n, n) = phi;
    out.c.head(n) = ss.c;
    if (m == 0) {
        out.b.head(n) = gamma0;
        out.d = ss.d;
        return out;
    }
    // Input of the plant this step: u[k−d] is the input itself when d = 0.
    if (d == 0)
        out.b.head(n) += gamma0;
    else
        out.a.block(0, n + d - 1, n, 1) += gamma0;
    if (fraction > 0.0)
        out.a.block(0, n + m - 1, n, 1) += gamma1;
    out.b(n) = 1.0;
    for (int i = 1; i < m; ++i)
        out.a(n + i, n + i - 1) = 1.0;
    // The direct term sees the delayed input too (zero for strictly proper plants).
    if (ss.d != 0.0) {
        const int lag = d + (fraction > 0.0 ? 1 : 0);
        out.c(n + lag - 1) += ss.d;
    }
    return out;
}

TransferFunction zohDiscretize(const TransferFunction &tf, double ts_s, double delay_s)
{
    if (tf.isDiscrete())
        throw std::invalid_argument("zohDiscretize needs a continuous transfer function");
    return zohDiscretize(StateSpace::fromTransferFunction(tf), ts_s, delay_s).toTransferFunction();
}

} // namespace ssl::lti
