#include "lti/StabilityMap.h"

#include "lti/Jury.h"
#include "lti/Routh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace ssl::lti {

double StabilityMap::stableFraction() const
{
    if (stable.empty())
        return 0.0;
    return static_cast<double>(std::accumulate(stable.begin(), stable.end(), size_t{0})) /
           static_cast<double>(stable.size());
}

namespace {

bool stableByPoles(const Polynomial &p, Domain domain)
{
    if (p.degree() < 1)
        return p.degree() == 0;
    for (const auto &r : p.roots()) {
        if (domain == Domain::Continuous ? !(r.real() < 0.0) : !(std::abs(r) < 1.0))
            return false;
    }
    return true;
}

} // namespace

bool isStable(const Polynomial &p, Domain domain, StabilityMethod method)
{
    if (method == StabilityMethod::PoleMagnitude)
        return stableByPoles(p, domain);
    const auto &c = p.ascending();
    return domain == Domain::Continuous ? isHurwitzStable(c.data(), p.degree())
                                        : isSchurStable(c.data(), p.degree());
}

StabilityMap sweepStability(const AffineCharacteristic &loop, const GainAxis &x, const GainAxis &y,
                            StabilityMethod method)
{
    if (x.steps < 1 || y.steps < 1)
        throw std::invalid_argument("stability sweep needs at least one point per axis");
    StabilityMap map;
    map.x = x;
    map.y = y;
    map.stable.assign(static_cast<size_t>(x.steps) * static_cast<size_t>(y.steps), 0);

    const int n = loop.degree();
    if (n < 0)
        return map;
    // Dense coefficient arrays so the inner loop is three fused multiply-adds
    // per coefficient and one stability test, with no allocation.
    std::vector<double> base(static_cast<size_t>(n) + 1, 0.0), d1(base), d2(base);
    for (int i = 0; i <= n; ++i) {
        base[static_cast<size_t>(i)] = loop.base.coefficient(i);
        d1[static_cast<size_t>(i)] = loop.perGain[0].coefficient(i);
        d2[static_cast<size_t>(i)] = loop.perGain[1].coefficient(i);
    }
    double scale = 0.0;
    for (int i = 0; i <= n; ++i)
        scale = std::max({scale, std::abs(base[static_cast<size_t>(i)])});

    // Rows are independent: split them over the cores (fork-join; a 400 × 400
    // sweep is a few milliseconds, far below where a thread pool would pay).
    const auto sweepRows = [&](int rowBegin, int rowEnd) {
        std::vector<double> c(static_cast<size_t>(n) + 1);
        for (int iy = rowBegin; iy < rowEnd; ++iy) {
            const double g2 = y.value(iy);
            for (int ix = 0; ix < x.steps; ++ix) {
                const double g1 = x.value(ix);
                for (int i = 0; i <= n; ++i)
                    c[static_cast<size_t>(i)] = base[static_cast<size_t>(i)] + g1 * d1[static_cast<size_t>(i)] +
                                                g2 * d2[static_cast<size_t>(i)];
                // A leading coefficient that vanishes at these gains lowers the order: the
                // loop is then not the nominal one (an algebraic loop); call it unstable.
                if (std::abs(c[static_cast<size_t>(n)]) <= 1e-14 * scale)
                    continue;
                bool ok;
                if (method == StabilityMethod::Analytic) {
                    ok = loop.domain == Domain::Continuous ? isHurwitzStable(c.data(), n)
                                                           : isSchurStable(c.data(), n);
                } else {
                    ok = stableByPoles(Polynomial(c), loop.domain);
                }
                map.stable[static_cast<size_t>(iy * x.steps + ix)] = ok ? 1 : 0;
            }
        }
    };
    constexpr int kPointsPerThread = 20000;
    const int points = x.steps * y.steps;
    const int threads = std::clamp(std::min(static_cast<int>(std::thread::hardware_concurrency()), points / kPointsPerThread),
                                   1, y.steps);
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(sweepRows, y.steps * t / threads, y.steps * (t + 1) / threads);
    sweepRows(0, y.steps / threads);
    for (auto &w : workers)
        w.join();
    return map;
}

} // namespace ssl::lti
