// The engine's motion in the simulator with the robots' firmware in the loop,
// both modes in the same run: the planner (MotionMode::Planned) against the
// thesis's go-to-point with the collision guard (MotionMode::Thesis).
//  1. Crowd crossing: n of ours swap sides through the centre among n
//     wandering opponents (tests/common/CrowdCrossing.h), many seeds:
//     contacts of ours, time until all arrived, longest stuck, closest gap.
//  2. Plan tracking: |planned − true position| 50 ms ahead (p99), with the
//     simulated vision and radio latency off and on.
// Usage: bench_motion [--smoke] [--robots N] [--seeds N] [--first-seed N] [--planned-only] [--before] [--verbose] [--trace] [--tracking-only]
//   --trace: --verbose plus each contact's frames before it (testing::traceContact).
//   --tracking-only: only part 2 (seeds/10 seeds per latency).
//   --before: also the planner without its escapes (stops round the robot
//   when braking would be hit), on the same seeds.
//   Settings under test: --reach-acceleration A --reach-time T --around-samples N
//   --stuck-frames N --command-check 0|1 --evade-gain S --margin M --escape-directions N
//   --escape-distances D1 D2 --escape-safe S --escape-clearance S --escape-reach A --teammate-uncertainty U
//   --horizon S --uncertainty U --teammates-by-plan 0|1 --planned-teammate-uncertainty U --speed-margin S
//   --tracking-margin G --max-tracking-margin M --priority 0|1 --fallback-window S --fallback-gain M
//   --contact-guard 0|1.
//   The safety stage's (loop::SafetyStage::Config): --reciprocal 0|1 --avoid-others 0|1 --avoid-window S
//   --avoid-margin M --braking-tail 0|1 --fallback-brake 0|1 --guard-margin M --guard-spares-braking 0|1
//   --pairs-see-others 0|1 --others-margin M --others-window S --others-growth G --guard-spares-teammates 0|1
//   --growth-capped 0|1 --change-window S --change-buffer M --fallback-depth 0|1 --avoid-fallback-window S.
//   --opponent-speed V: the opponents' speed (default 0.8 m/s; faster, a harder crowd with more contacts).
#include "../common/CrowdCrossing.h"
#include "BenchTimer.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

using namespace ssl;

namespace {

struct Totals
{
    int contacts = 0, episodes = 0, seedsWithContact = 0, notArrived = 0, stuckOver2s = 0;
    // Episodes by who moved into whom (classify()).
    int teammate = 0, rammedStanding = 0, hitWhilePassing = 0, ranInto = 0;
    // Opponent contacts certain since the opponent's last turn (less one
    // frame to see it): no planner that does not foresee turns avoids them.
    int unavoidable = 0;
    // Opponent episodes one held command would have escaped from 0.1 / 0.2 /
    // 0.3 / 0.5 s before (testing::escapeExisted): avoidable by a witness.
    int escapable[4] = {0, 0, 0, 0};
    double maxContactSpeed = 0.0;
    std::vector<double> allArrived, closest, tracking, safety_us, avoidanceCpu_us;
    void add(const testing::CrowdResult &r)
    {
        contacts += r.ourContacts;
        episodes += r.contactEpisodes;
        maxContactSpeed = std::max(maxContactSpeed, r.maxContactSpeed_mps);
        seedsWithContact += r.ourContacts > 0 ? 1 : 0;
        if (r.allArrived_s < 0.0)
            ++notArrived;
        else
            allArrived.push_back(r.allArrived_s);
        stuckOver2s += r.longestStuck_s > 2.0 ? 1 : 0;
        closest.push_back(r.minClearance_m);
        tracking.push_back(r.planTrackingP99_m);
        safety_us.insert(safety_us.end(), r.safety_us.begin(), r.safety_us.end());
        avoidanceCpu_us.insert(avoidanceCpu_us.end(), r.avoidanceCpu_us.begin(), r.avoidanceCpu_us.end());
        for (const auto &c : r.contacts) {
            const char *k = classify(c);
            teammate += k[0] == 't';
            rammedStanding += k[0] == 's';
            hitWhilePassing += k[0] == 'h';
            ranInto += k[0] == 'r';
            unavoidable += unavoidableAfterTurn(c) ? 1 : 0;
            for (int e = 0; e < 4; ++e)
                escapable[e] += c.other.team != c.ours.team && c.escape[e] ? 1 : 0;
        }
    }
    // An episode's start: with a teammate; ours standing (< 0.15 m/s) and run
    // into; ours moving but not towards the other (≤ 0.1 m/s closing), the
    // other closing in; ours closing in.
    static const char *classify(const testing::CrowdContact &c)
    {
        if (c.other.team == c.ours.team)
            return "teammate";
        if (c.oursVelocity_mps.norm() < kStanding_mps)
            return "standing, rammed";
        if (c.oursClosing_mps <= kNotClosing_mps)
            return "hit while passing";
        return "ran into it";
    }
    static bool unavoidableAfterTurn(const testing::CrowdContact &c)
    {
        return c.other.team != c.ours.team && c.sinceOtherTurned_s >= 0.0 &&
               c.certainFor_s >= c.sinceOtherTurned_s - kSeeTurn_s;
    }
    static constexpr double kSeeTurn_s = 1.0 / 60.0;
    static constexpr double kStanding_mps = 0.15;
    static constexpr double kNotClosing_mps = 0.1;
};

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    bool smoke = false, plannedOnly = false, verbose = false, withBefore = false, trackingOnly = false, trace = false;
    loop::PlannedDrive::Config tuned;
    loop::SafetyStage::Config safety;
    int robots = 11, seeds = 100, firstSeed = 1;
    double opponentSpeed = 0.8; // --opponent-speed: a harder crowd (more contacts to tell variants apart)
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0)
            smoke = true;
        else if (std::strcmp(argv[i], "--robots") == 0 && i + 1 < argc)
            robots = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc)
            seeds = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--first-seed") == 0 && i + 1 < argc)
            firstSeed = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--planned-only") == 0)
            plannedOnly = true;
        else if (std::strcmp(argv[i], "--verbose") == 0)
            verbose = true;
        else if (std::strcmp(argv[i], "--before") == 0)
            withBefore = true;
        else if (std::strcmp(argv[i], "--tracking-only") == 0)
            trackingOnly = true;
        else if (std::strcmp(argv[i], "--trace") == 0)
            trace = verbose = true;
        // The planner's settings under test (defaults: loop::PlannedDrive::Config).
        else if (std::strcmp(argv[i], "--reach-acceleration") == 0 && i + 1 < argc)
            tuned.opponentReachAcceleration_mps2 = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--reach-time") == 0 && i + 1 < argc)
            tuned.opponentReach_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--around-samples") == 0 && i + 1 < argc)
            tuned.planner.aroundSamples = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--stuck-frames") == 0 && i + 1 < argc)
            tuned.stuckPriorityFrames = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--command-check") == 0 && i + 1 < argc)
            tuned.commandCheck = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--evade-gain") == 0 && i + 1 < argc)
            tuned.planner.evadeGain_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--escape-directions") == 0 && i + 1 < argc)
            tuned.planner.escapeDirections = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--escape-safe") == 0 && i + 1 < argc)
            tuned.planner.escapeSafe_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--escape-clearance") == 0 && i + 1 < argc)
            tuned.planner.escapeClearance_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--escape-reach") == 0 && i + 1 < argc)
            tuned.planner.escapeReach_mps2 = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--escape-distances") == 0 && i + 2 < argc) {
            tuned.planner.escapeDistances_m = {std::atof(argv[i + 1]), std::atof(argv[i + 2])};
            i += 2;
        } else if (std::strcmp(argv[i], "--teammate-uncertainty") == 0 && i + 1 < argc)
            tuned.teammateUncertainty_mps = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--horizon") == 0 && i + 1 < argc)
            tuned.planner.horizon_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--uncertainty") == 0 && i + 1 < argc)
            tuned.opponentUncertainty_mps = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--margin") == 0 && i + 1 < argc)
            tuned.planner.safetyMargin_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--teammates-by-plan") == 0 && i + 1 < argc)
            tuned.teammatesByLastPlan = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--planned-teammate-uncertainty") == 0 && i + 1 < argc)
            tuned.plannedTeammateUncertainty_mps = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--speed-margin") == 0 && i + 1 < argc)
            tuned.relativeSpeedMargin_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--tracking-margin") == 0 && i + 1 < argc)
            tuned.trackingMarginGain = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--max-tracking-margin") == 0 && i + 1 < argc)
            tuned.maxTrackingMargin_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--priority") == 0 && i + 1 < argc)
            tuned.priorityOrder = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--contact-guard") == 0 && i + 1 < argc)
            tuned.contactMarginGuard = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--fallback-window") == 0 && i + 1 < argc)
            tuned.planner.fallbackWindow_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--fallback-gain") == 0 && i + 1 < argc)
            tuned.planner.fallbackGain_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--reciprocal") == 0 && i + 1 < argc)
            safety.avoidTeammates = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--avoid-others") == 0 && i + 1 < argc)
            safety.avoidOthers = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--avoid-window") == 0 && i + 1 < argc)
            safety.avoidance.window_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--avoid-margin") == 0 && i + 1 < argc)
            safety.avoidance.margin_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--braking-tail") == 0 && i + 1 < argc)
            safety.avoidance.brakingTail = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--fallback-brake") == 0 && i + 1 < argc)
            safety.avoidance.fallbackBrake = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--guard-margin") == 0 && i + 1 < argc)
            safety.guardMargin_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--pairs-see-others") == 0 && i + 1 < argc)
            safety.avoidance.pairsSeeOthers = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--others-margin") == 0 && i + 1 < argc)
            safety.avoidance.othersMargin_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--others-growth") == 0 && i + 1 < argc)
            safety.avoidance.othersGrowth = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--others-window") == 0 && i + 1 < argc)
            safety.avoidance.othersWindow_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--opponent-speed") == 0 && i + 1 < argc)
            opponentSpeed = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--fallback-depth") == 0 && i + 1 < argc)
            safety.avoidance.fallbackByDepth = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--growth-capped") == 0 && i + 1 < argc)
            safety.avoidance.othersGrowthCapped = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--change-window") == 0 && i + 1 < argc)
            safety.avoidance.changeWindow_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--change-buffer") == 0 && i + 1 < argc)
            safety.avoidance.changeBuffer_m = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--avoid-fallback-window") == 0 && i + 1 < argc)
            safety.avoidance.fallbackWindow_s = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--guard-spares-teammates") == 0 && i + 1 < argc)
            safety.guardSparesTeammates = std::atoi(argv[++i]) != 0;
        else if (std::strcmp(argv[i], "--guard-spares-braking") == 0 && i + 1 < argc)
            safety.guardSparesBraking = std::atoi(argv[++i]) != 0;
    }
    if (smoke) {
        robots = 4;
        seeds = 1;
    }
    std::printf("CPU: %s\n", cpuModel().c_str());
    std::printf("\n1 crowd crossing: %d of ours through %d wandering opponents (%.1f m/s), %d seeds, 12 s each\n", robots,
                robots, opponentSpeed, seeds);
    // The planner as it was before the stops round the robot when braking
    // would be hit (--before): the same settings otherwise.
    loop::PlannedDrive::Config before = tuned;
    before.planner.escapeDirections = 0;
    const auto printContacts = [trace](const testing::CrowdResult &r) {
        for (const auto &c : r.contacts)
            std::printf("    contact t %.2f s: ours %d (%s, |v| %.2f, closing %.2f m/s) with %s %d (|v| %.2f, closing %.2f m/s,"
                        " turned %.2f s before): %s; certain %s s before%s; an escape from 0.1/0.2/0.3/0.5 s before: %s\n",
                        c.time_s, c.ours.id, c.oursState, c.oursVelocity_mps.norm(), c.oursClosing_mps,
                        c.other.team == Team::Blue ? "ours" : "opponent", c.other.id, c.otherVelocity_mps.norm(),
                        c.otherClosing_mps, c.sinceOtherTurned_s, Totals::classify(c),
                        c.other.team == c.ours.team ? "(not checked)" : std::to_string(c.certainFor_s).substr(0, 5).c_str(),
                        Totals::unavoidableAfterTurn(c) ? " (unavoidable since its turn)" : "",
                        c.other.team == c.ours.team ? "(not checked)"
                                                    : (std::string(c.escape[0] ? "y" : "n") + (c.escape[1] ? "y" : "n") +
                                                       (c.escape[2] ? "y" : "n") + (c.escape[3] ? "y" : "n"))
                                                          .c_str());
        if (trace)
            for (const auto &c : r.contacts)
                std::printf("    trace t %.2f s ours %d other %s %d:\n%s", c.time_s, c.ours.id,
                            c.other.team == Team::Blue ? "ours" : "opponent", c.other.id, c.trace.c_str());
    };
    Totals planned, plannedBefore, thesis;
    for (int seed = firstSeed; seed < firstSeed + seeds && !trackingOnly; ++seed) {
        const auto p = testing::runCrowdCrossing(robots, static_cast<std::uint32_t>(seed), loop::MotionMode::Planned, 12.0,
                                                 opponentSpeed, 0.0, &tuned, 5.0, &safety);
        planned.add(p);
        if (withBefore) {
            const auto b = testing::runCrowdCrossing(robots, static_cast<std::uint32_t>(seed), loop::MotionMode::Planned,
                                                     12.0, opponentSpeed, 0.0, &before, 5.0, &safety);
            plannedBefore.add(b);
            if (verbose)
                std::printf("  seed %3d before:  contacts %d (%d episodes), all at %.2f s, stuck %.2f s, closest %.3f m\n", seed,
                            b.ourContacts, b.contactEpisodes, b.allArrived_s, b.longestStuck_s, b.minClearance_m);
            if (verbose)
                printContacts(b);
        }
        if (verbose)
            std::printf("  seed %3d planned: contacts %d (%d with a teammate, %d episodes, at up to %.2f m/s), arrived %d, all at %.2f s, stuck %.2f s, closest %.3f m, opponents' peak acceleration %.1f m/s^2\n", seed,
                        p.ourContacts, p.teammateContacts, p.contactEpisodes, p.maxContactSpeed_mps, p.arrived, p.allArrived_s, p.longestStuck_s, p.minClearance_m, p.opponentPeakAcceleration_mps2);
        if (verbose)
            printContacts(p);
        if (!plannedOnly)
            thesis.add(testing::runCrowdCrossing(robots, static_cast<std::uint32_t>(seed), loop::MotionMode::Thesis, 12.0));
    }
    if (!trackingOnly) {
    for (const auto &[name, t] : {std::pair<const char *, const Totals &>{"planned", planned},
                                  std::pair<const char *, const Totals &>{"planned, before", plannedBefore},
                                  std::pair<const char *, const Totals &>{"go-to-point + guard", thesis}})
        if (!(plannedOnly && &t == &thesis) && !(!withBefore && &t == &plannedBefore))
            std::printf("  %-20s contacts %d (%d episodes, in %d seeds, at up to %.2f m/s relative); all arrived: median %.2f s,"
                    " p90 %.2f s, not all in 12 s: %d; stuck > 2 s: %d seeds; closest gap median %.3f m, min %.3f m\n",
                    name, t.contacts, t.episodes, t.seedsWithContact, t.maxContactSpeed, percentile(t.allArrived, 0.5), percentile(t.allArrived, 0.9),
                    t.notArrived, t.stuckOver2s, percentile(t.closest, 0.5), percentile(t.closest, 0.0));
    for (const auto &[name, t] : {std::pair<const char *, const Totals &>{"planned", planned},
                                  std::pair<const char *, const Totals &>{"planned, before", plannedBefore},
                                  std::pair<const char *, const Totals &>{"go-to-point + guard", thesis}})
        if (!(plannedOnly && &t == &thesis) && !(!withBefore && &t == &plannedBefore))
            std::printf("  %-20s episodes: %d with a teammate, %d ours standing and rammed, %d hit while passing (ours not"
                        " closing in), %d ours closing in; %d certain since the opponent turned (at 5 m/s^2, one frame to see it);"
                        " opponent episodes with an escape (one held command, 4 m/s^2) from 0.1 / 0.2 / 0.3 / 0.5 s before: %d / %d / %d / %d\n",
                        name, t.teammate, t.rammedStanding, t.hitWhilePassing, t.ranInto, t.unavoidable, t.escapable[0],
                        t.escapable[1], t.escapable[2], t.escapable[3]);
    std::printf("  planned: the safety stage (collision guard + avoidance, %d of ours) per frame, wall clock: median %.1f us,"
                " p99 %.1f us, max %.0f us (%zu frames)\n",
                robots, percentile(planned.safety_us, 0.5), percentile(planned.safety_us, 0.99),
                percentile(planned.safety_us, 1.0), planned.safety_us.size());
    std::printf("  planned: the avoidance alone on the same frames (testing::CrowdResult::avoidanceCpu_us), this thread's CPU:"
                " median %.1f us, p99 %.1f us, max %.0f us\n",
                percentile(planned.avoidanceCpu_us, 0.5), percentile(planned.avoidanceCpu_us, 0.99),
                percentile(planned.avoidanceCpu_us, 1.0));
    if (!planned.allArrived.empty() && !thesis.allArrived.empty())
        std::printf("  planned / go-to-point, median time until all arrived: %.2f\n",
                    percentile(planned.allArrived, 0.5) / percentile(thesis.allArrived, 0.5));

    }
    if (plannedOnly)
        return 0;
    std::printf("\n2 plan tracking (planned mode): |planned - true position| 50 ms ahead, p99 over the crossing\n");
    for (const double latency : {0.0, 0.03}) {
        std::vector<double> p99;
        for (int seed = 1; seed <= std::max(1, seeds / 10); ++seed)
            p99.push_back(testing::runCrowdCrossing(robots, static_cast<std::uint32_t>(seed), loop::MotionMode::Planned,
                                                    12.0, 0.8, latency, &tuned, 5.0, &safety)
                              .planTrackingP99_m);
        std::printf("  vision latency %2.0f ms (radio 4 ms when on): p99 median over seeds %.1f mm, worst %.1f mm\n",
                    latency * 1e3, percentile(p99, 0.5) * 1e3, percentile(p99, 1.0) * 1e3);
    }
    return 0;
}
