// Simulation speed with two full teams (22 robots running their firmware) as
// a real-time factor, against the firmware plant's default 10 µs integration
// step (the baseline) measured in the same run. Usage: bench_world_simulator [--smoke]
#include "BenchTimer.h"

#include "sim/ScenarioFile.h"
#include "net/StationRadioFrames.h"
#include "sim/WorldSimulator.h"


#include <cmath>
#include <cstdio>
#include <cstring>

using namespace ssl;
using namespace ssl::sim;

namespace {

void commandAll(WorldSimulator &w, uint16_t seq)
{
    // Everyone drives a slow circle, so all 88 speed loops work.
    for (const auto &r : w.robots()) {
        const auto frame = net::StationRadioFrames::transmitRequest(net::StationRadioFrames::velocityCommand(r->id(), 0.8, 0.0, 1.5, seq),
                                                               WorldSimulator::moduleAddress(r->id()));
        w.stationTransmit(frame.data(), frame.size());
    }
}

double realTimeFactor(const Scenario &s, uint32_t substepUs, double simSeconds)
{
    WorldSimulatorConfig c;
    c.field = s.field;
    c.seed = s.seed;
    c.wheels.substepUs = substepUs;
    WorldSimulator w(c);
    for (const auto &r : s.robots)
        w.addRobot(r.id, r.position_m, r.orientation_rad);
    const auto steps = static_cast<int>(std::lround(simSeconds / c.physicsStep_s));
    const double ms = medianMs(1, [&] {
        for (int k = 0; k < steps; ++k) {
            if (k % 16 == 0) // 60 Hz commands, as from a camera-rate loop
                commandAll(w, static_cast<uint16_t>(k));
            w.step();
        }
    });
    return simSeconds / (ms * 1e-3);
}

} // namespace

int main(int argc, char **argv)
{
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const ScenarioLoad load = ScenarioFile::load(ScenarioFile::builtInPath("division-b-11v11"));
    if (!load.scenario) {
        std::fprintf(stderr, "%s\n", qPrintable(load.error));
        return 1;
    }
    const double seconds = smoke ? 0.2 : 5.0;
    const double fast = realTimeFactor(*load.scenario, 250, seconds);
    const double baseline = realTimeFactor(*load.scenario, 10, smoke ? 0.1 : 1.0);
    std::printf("22 robots, firmware in the loop, 1 ms physics step, one core\n");
    std::printf("  simulator (250 us wheel integration): %7.1fx real time\n", fast);
    std::printf("  baseline  (10 us, firmware default):  %7.1fx real time\n", baseline);
    std::printf("  ratio: %.1fx\n", fast / baseline);
    return 0;
}
