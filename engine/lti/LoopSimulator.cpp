#include "lti/LoopSimulator.h"

#include "lti/Discretization.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace ssl::lti {

LoopSimulation simulateLoop(const LoopSimulationSpec &spec)
{
    if (spec.plant.isDiscrete())
        throw std::invalid_argument("simulateLoop needs a continuous plant");
    if (!(spec.duration_s > 0.0) || !(spec.dt_s > 0.0) || !(spec.dutyMax > spec.dutyMin))
        throw std::invalid_argument("simulateLoop: duration, step and saturation range must be positive");

    double dt = spec.dt_s;
    int stepsPerSample = 1;
    if (spec.controller == LoopSimulationSpec::Controller::IncrementalPd) {
        if (!(spec.ts_s > 0.0))
            throw std::invalid_argument("simulateLoop: the incremental PD needs a positive Ts");
        stepsPerSample = std::max(1, static_cast<int>(std::lround(spec.ts_s / spec.dt_s)));
        dt = spec.ts_s / stepsPerSample;
    }
    const StateSpace fine = zohDiscretize(spec.plant, dt);
    // For the continuous PI the integral ∫(r − y) over each grid step is taken
    // exactly too: z = [x; ∫e], z' = [[A, 0], [−C, 0]] z + [[B, 0], [0, 1]] [u; r],
    // discretised with the input held. Only the PI output is held for dt.
    const int n = spec.plant.order();
    StateSpace withIntegral;
    withIntegral.a = Eigen::MatrixXd::Zero(n + 1, n + 1);
    withIntegral.a.topLeftCorner(n, n) = spec.plant.a;
    withIntegral.a.block(n, 0, 1, n) = -spec.plant.c;
    Eigen::MatrixXd phiI, gammaI;
    {
        // Two inputs (u, r): one exponential of [[M, G], [0, 0]]·dt.
        Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n + 3, n + 3);
        block.topLeftCorner(n + 1, n + 1) = withIntegral.a * dt;
        block.block(0, n + 1, n, 1) = spec.plant.b * dt;
        block(n, n + 2) = dt;
        const Eigen::MatrixXd e = block.exp();
        phiI = e.topLeftCorner(n + 1, n + 1);
        gammaI = e.block(0, n + 1, n + 1, 2);
    }
    const int delaySteps = static_cast<int>(std::lround(spec.delay_s / dt));
    const int steps = static_cast<int>(std::floor(spec.duration_s / dt + 1e-9)) + 1;

    LoopSimulation out;
    out.output.reserve(static_cast<size_t>(steps));
    out.duty.reserve(static_cast<size_t>(steps));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(fine.order());
    std::deque<double> pipe(static_cast<size_t>(delaySteps), 0.0);

    Eigen::VectorXd z = Eigen::VectorXd::Zero(n + 1); // PI: plant state and ∫e
    double gamma = 0.0;    // incremental PD duty
    double previousError = 0.0;
    auto clamp = [&](double u) {
        const double c = std::clamp(u, spec.dutyMin, spec.dutyMax);
        if (c != u)
            out.saturated = true;
        return c;
    };

    const bool pi = spec.controller == LoopSimulationSpec::Controller::ContinuousPi;
    for (int k = 0; k < steps; ++k) {
        const double t = k * dt;
        const double y = fine.c.dot(x);
        const double e = spec.reference - y;
        double u;
        bool freezeIntegral = false;
        if (pi) {
            const double unclamped = spec.gain1 * e + spec.gain2 * z(n);
            u = clamp(unclamped);
            // Conditional integration: stop integrating while that drives further into the clamp.
            freezeIntegral = (unclamped > spec.dutyMax && e > 0.0) || (unclamped < spec.dutyMin && e < 0.0);
        } else {
            if (k % stepsPerSample == 0) {
                // thesis eqs. 3.40–3.41 from rest (e_prev = 0), which is what H(z) assumes:
                // summed up, γ(k) = Kp_dis·Σe + Kd_dis·e(k)/Ts, a PI.
                const double derivative = (e - previousError) / spec.ts_s;
                gamma = clamp(gamma + spec.gain1 * e + spec.gain2 * derivative);
                previousError = e;
            }
            u = gamma;
        }
        out.output.append(t, y);
        out.duty.append(t, u);

        double applied = u;
        if (delaySteps > 0) {
            pipe.push_back(u);
            applied = pipe.front();
            pipe.pop_front();
        }
        if (pi) {
            const double integral = z(n);
            z = phiI * z + gammaI.col(0) * applied + gammaI.col(1) * spec.reference;
            if (freezeIntegral)
                z(n) = integral;
            x = z.head(n);
        } else {
            x = fine.a * x + fine.b * applied;
        }
    }
    return out;
}

} // namespace ssl::lti
