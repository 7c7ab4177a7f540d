#pragma once

#include "lti/StateSpace.h"
#include "lti/TransferFunction.h"

namespace ssl::lti {

// Exact zero-order-hold discretisation (thesis eqs. 3.31–3.35, for any proper
// plant, not only first order). A pure input delay τ = d·Ts + τf (0 ≤ τf < Ts)
// is included exactly: the integer part as d extra sample delays, the
// fractional part by splitting the hold interval (modified z-transform).
//
// Φ = e^{A Ts}, Γ = ∫₀^{Ts} e^{A σ} dσ B, both from one matrix exponential of
// [[A, B], [0, 0]]·Ts.
StateSpace zohDiscretize(const StateSpace &continuous, double ts_s, double delay_s = 0.0);
TransferFunction zohDiscretize(const TransferFunction &continuous, double ts_s, double delay_s = 0.0);

} // namespace ssl::lti
