#include "lti/StepIdentification.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ssl::lti {

double FopdtModel::evaluate(double t, double input) const
{
    if (t <= delay_s)
        return offset;
    return offset + gain * input * (1.0 - std::exp(-(t - delay_s) / tau_s));
}

TimeSeries FopdtModel::response(const TimeSeries &grid, double input) const
{
    TimeSeries out;
    out.reserve(grid.size());
    for (double t : grid.t)
        out.append(t, evaluate(t, input));
    return out;
}

TransferFunction FopdtModel::transferFunction() const
{
    return TransferFunction::firstOrderLag(gain, tau_s);
}

namespace {

struct Tail
{
    double mean = 0.0;
    double spread = 0.0; // standard deviation about the trend line
    double slope = 0.0;  // least-squares slope, unit per second
};

// Statistics of the last `fraction` of the samples.
Tail tailOf(const TimeSeries &d, double fraction)
{
    const size_t n = d.size();
    const size_t count = std::max<size_t>(3, static_cast<size_t>(std::ceil(static_cast<double>(n) * fraction)));
    const size_t from = n - std::min(n, count);
    Tail tail;
    const double m = static_cast<double>(n - from);
    double st = 0.0, sv = 0.0;
    for (size_t i = from; i < n; ++i) {
        st += d.t[i];
        sv += d.value[i];
    }
    const double mt = st / m;
    tail.mean = sv / m;
    double stt = 0.0, stv = 0.0, svv = 0.0;
    for (size_t i = from; i < n; ++i) {
        stt += (d.t[i] - mt) * (d.t[i] - mt);
        stv += (d.t[i] - mt) * (d.value[i] - tail.mean);
        svv += (d.value[i] - tail.mean) * (d.value[i] - tail.mean);
    }
    tail.slope = stt > 0.0 ? stv / stt : 0.0;
    // Spread about the trend line, so a steady drift is not mistaken for noise.
    tail.spread = std::sqrt(std::max(0.0, (svv - tail.slope * stv) / m));
    return tail;
}

// Noise level σ from the median absolute difference of consecutive samples:
// for Gaussian noise, median |yᵢ − yᵢ₋₁| = 0.6745·√2·σ. Robust to the step itself.
double noiseLevel(const TimeSeries &d)
{
    std::vector<double> diffs;
    diffs.reserve(d.size());
    for (size_t i = 1; i < d.size(); ++i)
        diffs.push_back(std::abs(d.value[i] - d.value[i - 1]));
    if (diffs.empty())
        return 0.0;
    std::nth_element(diffs.begin(), diffs.begin() + static_cast<long>(diffs.size() / 2), diffs.end());
    return diffs[diffs.size() / 2] / (0.6745 * std::sqrt(2.0));
}

struct Candidate
{
    double tau = 0.0, delay = 0.0, gainTimesInput = 0.0, offset = 0.0, sse = INFINITY;
};

// Best K·u and y₀ for a given (τ, θ) by linear least squares, and its residual.
Candidate solveLinear(const TimeSeries &d, double tau, double delay)
{
    double sf = 0.0, sff = 0.0, sy = 0.0, sfy = 0.0;
    const double n = static_cast<double>(d.size());
    for (size_t i = 0; i < d.size(); ++i) {
        const double f = d.t[i] > delay ? 1.0 - std::exp(-(d.t[i] - delay) / tau) : 0.0;
        sf += f;
        sff += f * f;
        sy += d.value[i];
        sfy += f * d.value[i];
    }
    Candidate c{tau, delay};
    const double det = n * sff - sf * sf;
    if (std::abs(det) < 1e-300)
        return c;
    c.gainTimesInput = (n * sfy - sf * sy) / det;
    c.offset = (sy - c.gainTimesInput * sf) / n;
    double sse = 0.0;
    for (size_t i = 0; i < d.size(); ++i) {
        const double f = d.t[i] > delay ? 1.0 - std::exp(-(d.t[i] - delay) / tau) : 0.0;
        const double r = d.value[i] - c.offset - c.gainTimesInput * f;
        sse += r * r;
    }
    c.sse = sse;
    return c;
}

} // namespace

QString StepIdentification::validate(const TimeSeries &d, double inputStep)
{
    if (!(std::abs(inputStep) > 0.0) || !std::isfinite(inputStep))
        return QStringLiteral("the input step must be a non-zero number");
    if (d.size() < kMinSamples)
        return QStringLiteral("too short: %1 samples, need at least %2").arg(d.size()).arg(kMinSamples);
    for (size_t i = 0; i < d.size(); ++i) {
        if (!std::isfinite(d.t[i]) || !std::isfinite(d.value[i]))
            return QStringLiteral("sample %1 is not finite").arg(i + 1);
        if (i > 0 && !(d.t[i] > d.t[i - 1]))
            return QStringLiteral("time does not increase at sample %1").arg(i + 1);
    }
    const auto [lo, hi] = std::minmax_element(d.value.begin(), d.value.end());
    const double span = *hi - *lo;
    const double noise = noiseLevel(d);
    // Pure noise spans about 6σ over a few hundred samples; a step must stand well clear of it.
    if (!(span > 0.0) || span < 10.0 * noise)
        return QStringLiteral("flat: the output changes by %1 with a noise level of %2; no step response to fit")
            .arg(span, 0, 'g', 3)
            .arg(noise, 0, 'g', 3);
    return {};
}

TimeSeries StepIdentification::centreHallPeriods(const TimeSeries &d)
{
    // 1/(2f) to the middle of the period, 1/(12f) from the hold to the transition.
    constexpr double kLagPeriods = 0.5 + 1.0 / 12.0;
    TimeSeries out;
    out.reserve(d.size());
    double revolutions = 0.0;
    bool moved = false;
    for (size_t i = 0; i < d.size(); ++i) {
        if (i > 0)
            revolutions += std::abs(d.value[i - 1]) * (d.t[i] - d.t[i - 1]);
        const double f = std::abs(d.value[i]);
        moved = moved || f > 0.0;
        if (!moved) {
            if (i == 0)
                out.append(d.t[i], d.value[i]); // at rest when the step is applied
            continue; // 0 Hz: too few transitions yet, not a standing wheel
        }
        if (revolutions < kFullWindowRevolutions || !(f > 0.0))
            continue;
        const double t = d.t[i] - kLagPeriods / f;
        if (!out.empty() && !(t > out.t.back()))
            continue; // keeps time increasing (noise at a constant speed)
        out.append(t, d.value[i]);
    }
    return out;
}

StepFit StepIdentification::fitLeastSquares(const TimeSeries &d, double inputStep)
{
    StepFit fit;
    fit.error = validate(d, inputStep);
    if (!fit.error.isEmpty())
        return fit;

    const double t0 = d.t.front();
    const double duration = d.t.back() - t0;
    const double dtMin = duration / static_cast<double>(d.size() - 1);

    // Coarse grid: τ log-spaced from one sample to twice the record, θ over the first half.
    Candidate best;
    constexpr int kTauSteps = 48, kDelaySteps = 48;
    const double tauLo = std::max(dtMin * 0.25, 1e-9), tauHi = 2.0 * duration;
    for (int i = 0; i < kTauSteps; ++i) {
        const double tau = tauLo * std::pow(tauHi / tauLo, i / double(kTauSteps - 1));
        for (int j = 0; j < kDelaySteps; ++j) {
            const double delay = t0 + 0.5 * duration * j / double(kDelaySteps - 1);
            const Candidate c = solveLinear(d, tau, std::max(0.0, delay));
            if (c.sse < best.sse)
                best = c;
        }
    }
    // Pattern search in (log τ, θ) with shrinking steps.
    double stepLogTau = std::log(tauHi / tauLo) / kTauSteps;
    double stepDelay = 0.5 * duration / kDelaySteps;
    for (int iter = 0; iter < 200 && (stepDelay > 1e-7 * duration || stepLogTau > 1e-7); ++iter) {
        bool improved = false;
        const double moves[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto &m : moves) {
            const double tau = best.tau * std::exp(m[0] * stepLogTau);
            const double delay = std::max(0.0, best.delay + m[1] * stepDelay);
            const Candidate c = solveLinear(d, tau, delay);
            if (c.sse < best.sse) {
                best = c;
                improved = true;
            }
        }
        if (!improved) {
            stepLogTau *= 0.5;
            stepDelay *= 0.5;
        }
    }

    FopdtModel m;
    m.gain = best.gainTimesInput / inputStep;
    m.tau_s = best.tau;
    m.delay_s = best.delay;
    m.offset = best.offset;
    m.rmse = std::sqrt(best.sse / static_cast<double>(d.size()));
    const double mean = std::accumulate(d.value.begin(), d.value.end(), 0.0) / static_cast<double>(d.size());
    double sst = 0.0;
    for (double v : d.value)
        sst += (v - mean) * (v - mean);
    m.r2 = sst > 0.0 ? 1.0 - best.sse / sst : 0.0;
    fit.model = m;

    const double span = std::abs(best.gainTimesInput);
    const Tail tail = tailOf(d, 0.1);
    const auto [lo, hi] = std::minmax_element(d.value.begin(), d.value.end());
    const double final = tail.mean;
    const double overshoot = best.gainTimesInput > 0 ? (*hi - final) : (final - *lo);
    if (overshoot > 0.05 * span + 3.0 * tail.spread)
        fit.warnings << QStringLiteral("the response overshoots by %1 %; a first-order model cannot represent it")
                            .arg(100.0 * overshoot / span, 0, 'f', 1);
    if (std::abs(tail.slope) * 0.1 * duration > 0.02 * span + 2.0 * tail.spread)
        fit.warnings << QStringLiteral("the response has not settled at the end of the record; gain and "
                                       "time constant are extrapolated");
    if (m.rmse > 0.05 * span)
        fit.warnings << QStringLiteral("poor fit: residual %1 is %2 % of the step")
                            .arg(m.rmse, 0, 'g', 3)
                            .arg(100.0 * m.rmse / span, 0, 'f', 1);
    if (m.tau_s > duration)
        fit.warnings << QStringLiteral("time constant longer than the record; record a longer step");
    return fit;
}

StepFit StepIdentification::fitSixtyThreePercent(const TimeSeries &d, double inputStep)
{
    StepFit fit;
    fit.error = validate(d, inputStep);
    if (!fit.error.isEmpty())
        return fit;
    const double initial = d.value.front();
    const Tail tail = tailOf(d, 0.1);
    const double final = tail.mean;
    const double level = initial + (1.0 - std::exp(-1.0)) * (final - initial);
    const double direction = final >= initial ? 1.0 : -1.0;
    double t63 = NAN;
    for (size_t i = 1; i < d.size(); ++i) {
        if (direction * (d.value[i] - level) >= 0.0) {
            const double f = (level - d.value[i - 1]) / (d.value[i] - d.value[i - 1]);
            t63 = d.t[i - 1] + f * (d.t[i] - d.t[i - 1]);
            break;
        }
    }
    if (std::isnan(t63) || !(t63 > d.t.front())) {
        fit.error = QStringLiteral("the response never crosses 63 % of its final value");
        return fit;
    }
    FopdtModel m;
    m.gain = (final - initial) / inputStep;
    m.tau_s = t63 - d.t.front();
    m.delay_s = 0.0;
    m.offset = initial;
    double sse = 0.0;
    for (size_t i = 0; i < d.size(); ++i) {
        const double r = d.value[i] - m.evaluate(d.t[i] - d.t.front(), inputStep);
        sse += r * r;
    }
    m.rmse = std::sqrt(sse / static_cast<double>(d.size()));
    fit.model = m;
    if (std::abs(tail.slope) * 0.1 * (d.t.back() - d.t.front()) > 0.02 * std::abs(final - initial) + 2.0 * tail.spread)
        fit.warnings << QStringLiteral("the response has not settled at the end of the record");
    return fit;
}

} // namespace ssl::lti
