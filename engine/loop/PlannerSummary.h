#pragma once

#include <cstdint>

namespace ssl::loop {

// The planner's cost and what it decided, over the recent frames (snapshot)
// or the whole run (Engine::plannerSummary): per robot and replan.
struct PlannerSummary
{
    double p50_us = 0.0;  // one robot's replan, obstacles included
    double p99_us = 0.0;
    double frameP99_us = 0.0; // all robots of one frame
    std::uint64_t direct = 0; // robot-frames in each state
    std::uint64_t detour = 0;
    std::uint64_t braking = 0;
    std::uint64_t blocked = 0; // robot-frames whose goal was inside an obstacle
};

} // namespace ssl::loop
