#pragma once

#include "lti/StateSpace.h"
#include "lti/TimeSeries.h"
#include "lti/TransferFunction.h"

namespace ssl::lti {

// Response to a step of `amplitude` applied at t = 0.
//
// Continuous G(s): exactly discretised (ZOH is exact for a step input) on a
// fine grid of `dt_s`, so the samples are the true continuous response, with
// an optional pure delay. Discrete G(z): one sample per Ts; dt_s is ignored.
TimeSeries stepResponse(const TransferFunction &g, double amplitude, double duration_s,
                        double dt_s = 1e-4, double delay_s = 0.0);

// Simulates x[k+1] = A x + B u, y = C x + D u for a constant input.
TimeSeries simulateDiscreteStep(const StateSpace &discrete, double amplitude, int samples);

} // namespace ssl::lti
