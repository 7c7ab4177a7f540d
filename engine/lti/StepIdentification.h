#pragma once

#include "lti/TimeSeries.h"
#include "lti/TransferFunction.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace ssl::lti {

// First order plus dead time: y(t) = y₀ + K·u·(1 − e^{−(t−θ)/τ}) for t > θ, y₀ before.
struct FopdtModel
{
    double gain = 0.0;    // output unit per input unit (Hz per duty step)
    double tau_s = 0.0;
    double delay_s = 0.0;
    double offset = 0.0;  // y₀
    double rmse = 0.0;    // of the fit against the data, output unit
    double r2 = 0.0;      // coefficient of determination

    double evaluate(double t_s, double input) const;
    TimeSeries response(const TimeSeries &grid, double input) const;
    TransferFunction transferFunction() const; // K/(τs+1); the delay is separate
};

struct StepFit
{
    std::optional<FopdtModel> model;
    QString error;        // why no model could be fitted
    QStringList warnings; // a model was fitted but may not mean what it seems
};

// Identification of a plant from its measured step response (thesis 3.2),
// the input stepping from 0 to `inputStep` at t = 0.
class StepIdentification
{
public:
    static constexpr size_t kMinSamples = 10;

    // Least squares over (K, τ, θ, y₀): K and y₀ in closed form for each (τ, θ)
    // (variable projection), (τ, θ) by a coarse grid then pattern search.
    static StepFit fitLeastSquares(const TimeSeries &data, double inputStep);

    // The thesis's rule: K = final/input, τ = time to 63 % of the final value,
    // no dead time — as 3.2 does it, measuring from the step.
    static StepFit fitSixtyThreePercent(const TimeSeries &data, double inputStep);

    // A Hall speed estimate is a period measurement (thesis eqs. 3.1–3.4:
    // one electrical period, six transitions): the value held at time t is
    // the mean frequency f over the period that ended at the last transition
    // before t, so it describes the instant t − 1/(2f) − 1/(12f) on average
    // (half the period, plus half the time between transitions). Returns the
    // samples at those instants — the samples before the first movement
    // (0 Hz) as they are, the ones during the first electrical periods
    // (fewer transitions than a period, cumulative revolutions < kFullWindowRevolutions)
    // left out — so a fit sees the wheel and not the estimator's lag.
    static constexpr double kFullWindowRevolutions = 1.5;
    static TimeSeries centreHallPeriods(const TimeSeries &hallHz);

private:
    static QString validate(const TimeSeries &data, double inputStep);
};

} // namespace ssl::lti
