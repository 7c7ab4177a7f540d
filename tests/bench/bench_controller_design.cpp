// What one drag of the gain marker costs in the controller design panel, and
// what a full stability-region sweep costs, against a naive sweep (roots of
// the characteristic polynomial by companion-matrix eigenvalues) measured in
// the same run. Usage: bench_controller_design [--smoke]
#include "BenchTimer.h"

#include "lti/ControllerDesign.h"
#include "lti/StabilityMap.h"

#include <cstdio>
#include <cstring>

using namespace ssl::lti;

namespace {

volatile double g_sink = 0.0; // keeps results alive

struct Case
{
    const char *name;
    AffineCharacteristic loop;
    GainAxis x, y;
};

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const int grid = smoke ? 60 : 400;
    const int reps = smoke ? 1 : 7;
    const int naiveReps = smoke ? 1 : 3;

    const WheelMotorConfig c;
    const Case cases[] = {
        {"continuous PI + actuator (deg 3, Routh)", ControllerDesign::continuousLoop(c),
         ControllerDesign::defaultKpAxis(grid), ControllerDesign::defaultKiAxis(c, grid)},
        {"incremental PD, exact ZOH (deg 3, Jury)",
         ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, false),
         ControllerDesign::defaultKpDisAxis(c, grid), ControllerDesign::defaultKdDisAxis(c, grid)},
        {"incremental PD + 25 ms delay (deg 16, Jury)",
         ControllerDesign::discreteLoop(c, ControllerDesign::DiscretePlant::Exact, true), GainAxis{0.0, 0.5, grid},
         GainAxis{-0.003, 0.012, grid}},
    };

    std::printf("stability sweep, %d x %d grid, median of %d (naive: %d)\n", grid, grid, reps, naiveReps);
    std::printf("%-46s %12s %12s %8s %8s\n", "loop", "analytic ms", "naive ms", "ratio", "agree");
    double worstFull = 0.0;
    for (const Case &k : cases) {
        StabilityMap fast, naive;
        const double tFast = medianMs(reps, [&] { fast = sweepStability(k.loop, k.x, k.y, StabilityMethod::Analytic); });
        const double tNaive =
            medianMs(naiveReps, [&] { naive = sweepStability(k.loop, k.x, k.y, StabilityMethod::PoleMagnitude); });
        size_t same = 0;
        for (size_t i = 0; i < fast.stable.size(); ++i)
            same += fast.stable[i] == naive.stable[i] ? 1 : 0;
        std::printf("%-46s %12.3f %12.3f %7.1fx %7.3f%%\n", k.name, tFast, tNaive, tNaive / tFast,
                    100.0 * double(same) / double(fast.stable.size()));
        worstFull = std::max(worstFull, tFast);
    }

    // One drag: the panel re-analyses the design (closed loops, poles, Routh/Jury,
    // five step responses on a 0.1 ms grid, the sampled-data simulation); the region
    // itself depends only on the plant and is not recomputed.
    WheelMotorConfig moving = c;
    ControllerDesignResult result;
    int i = 0;
    const double tAnalyse = medianMs(smoke ? 3 : 101, [&] {
        moving.kp = 1.5 + 0.01 * (i % 50);
        moving.kpDis = 0.15 + 0.001 * (i++ % 50);
        result = ControllerDesign::analyse(moving);
        g_sink = g_sink + result.continuous.closedLoopStep.lastValue();
    });
    ControllerDesignOptions delayed;
    delayed.includeDelay = true;
    const double tAnalyseDelay = medianMs(smoke ? 3 : 101, [&] {
        result = ControllerDesign::analyse(moving, delayed);
        g_sink = g_sink + result.discrete.simulatedStep.lastValue();
    });
    std::printf("\nredraw after one drag (ControllerDesign::analyse): %.3f ms (with 25 ms delay: %.3f ms)\n", tAnalyse,
                tAnalyseDelay);
    std::printf("full sweep + analyse, worst loop above:             %.3f ms (budget of one 60 Hz frame: 16.7 ms)\n",
                worstFull + tAnalyseDelay);
    return 0;
}
