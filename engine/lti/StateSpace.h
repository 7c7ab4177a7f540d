#pragma once

#include "lti/TransferFunction.h"

#include <Eigen/Dense>

namespace ssl::lti {

// SISO state-space model x' = A x + B u, y = C x + D u (continuous) or
// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] (discrete, ts > 0).
struct StateSpace
{
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
    double d = 0.0;
    double ts_s = 0.0; // 0: continuous

    int order() const { return static_cast<int>(a.rows()); }
    bool isDiscrete() const { return ts_s > 0.0; }

    // Controllable canonical realisation of a proper transfer function.
    // Throws std::invalid_argument for an improper one.
    static StateSpace fromTransferFunction(const TransferFunction &tf);
    // Back to N/D: D(x) = det(xI − A), N(x) = det(xI − A + B C) − det(xI − A) + d·det(xI − A)
    // (matrix determinant lemma).
    TransferFunction toTransferFunction() const;
};

// det(xI − M) from the eigenvalues of M.
Polynomial characteristicPolynomial(const Eigen::MatrixXd &m);

} // namespace ssl::lti
