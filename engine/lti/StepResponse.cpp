#include "lti/StepResponse.h"

#include "lti/Discretization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ssl::lti {

TimeSeries simulateDiscreteStep(const StateSpace &ss, double amplitude, int samples)
{
    TimeSeries out;
    out.reserve(static_cast<size_t>(std::max(samples, 0)));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.order());
    for (int k = 0; k < samples; ++k) {
        out.append(k * ss.ts_s, ss.c.dot(x) + ss.d * amplitude);
        x = ss.a * x + ss.b * amplitude;
    }
    return out;
}

TimeSeries stepResponse(const TransferFunction &g, double amplitude, double duration_s, double dt_s,
                        double delay_s)
{
    if (!(duration_s > 0.0))
        throw std::invalid_argument("step response needs a positive duration");
    if (g.isDiscrete()) {
        const int samples = static_cast<int>(std::floor(duration_s / g.sampleTime() + 1e-9)) + 1;
        StateSpace ss = StateSpace::fromTransferFunction(g);
        return simulateDiscreteStep(ss, amplitude, samples);
    }
    if (!(dt_s > 0.0))
        throw std::invalid_argument("step response needs a positive time step");
    const int samples = static_cast<int>(std::floor(duration_s / dt_s + 1e-9)) + 1;
    // Whole grid steps of delay are a shift of the output (the system is LTI and
    // starts at rest); only a fractional remainder needs the augmented model.
    // This keeps a 25 ms delay on a 0.1 ms grid from becoming 250 extra states.
    const int shift = std::min(samples, static_cast<int>(std::floor(delay_s / dt_s + 1e-9)));
    const double fraction = std::max(0.0, delay_s - shift * dt_s);
    const StateSpace fine = zohDiscretize(StateSpace::fromTransferFunction(g), dt_s, fraction);
    const TimeSeries undelayed = simulateDiscreteStep(fine, amplitude, samples - shift);
    TimeSeries out;
    out.reserve(static_cast<size_t>(samples));
    for (int k = 0; k < shift; ++k)
        out.append(k * dt_s, 0.0);
    for (int k = 0; k < samples - shift; ++k)
        out.append((k + shift) * dt_s, undelayed.value[static_cast<size_t>(k)]);
    return out;
}

} // namespace ssl::lti
