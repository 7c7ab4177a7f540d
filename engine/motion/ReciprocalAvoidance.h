#pragma once

#include "core/RobotSpec.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace ssl::motion {

// The last check of our commanded velocities against contacts, all of ours
// at once (the safety stage sees every command of the frame): each robot is
// predicted over a short window from its current state towards its command
// through the speed loop (first-order response, acceleration-limited), the
// others likewise or, when not ours, at constant velocity (they may be
// blind). A pair whose predicted gap drops below the margin is resolved by
// the smallest change that keeps it:
//  - two of ours reciprocally (ORCA-like): the change of their relative
//    command is searched and each takes half, in opposite directions, so a
//    head-on pair sidesteps in opposite directions; optionally both must
//    then also be able to brake to rest without touching (brakingTail);
//  - ours against anyone else with full responsibility: the admissible
//    command nearest the requested one (kept clear of everyone over the
//    window and of ours as above); when none is admissible, the one keeping
//    most clearance, or braking to rest (fallbackBrake).
// Deterministic: bodies in input order, candidates in a fixed order.
class ReciprocalAvoidance
{
public:
    struct Params
    {
        double robotRadius_m = RobotSpec::kSslRadius_m;
        double margin_m = 0.02;        // gap kept between two bodies over the window
        double window_s = 0.3;         // commands held this long …
        bool brakingTail = false;      // … then, two of ours, both braking to rest (checked too)
        double tail_s = 0.8;           // the braking tail's length (3 m/s at 5 m/s² stops in 0.6 s)
        double response_s = 0.05;      // the speed loop's time constant
        double acceleration_mps2 = 5.0; // the speed loop's largest change of velocity
        double maxSpeed_mps = 3.0;     // no command above this
        double step_s = 0.01;          // prediction step (the gap is exact between steps for the linearised motion)
        bool teammates = true;         // pairs of ours, reciprocally
        bool others = false;           // ours against everyone else, full responsibility
        bool fallbackBrake = false;    // nothing admissible against the others: brake (else most clearance)
        // With `others`: a pair of ours chooses its change also by the
        // clearance each keeps from the others over the window.
        bool pairsSeeOthers = false;
        // Against the others: the margin and window when ≥ 0 (else margin_m, window_s).
        double othersMargin_m = -1.0;
        double othersWindow_s = -1.0;
        // Against the others: the gap kept grows with the prediction by this
        // share of the other's travel (their constant velocity is wrong by
        // more the further and faster they go: turns, bumps into each other;
        // an eighth is 0.1 m/s at 0.8 m/s, 0.03 m after 0.3 s), never above
        // the gap the pair has now (a robot by a standing one keeps its
        // place). The crowd crossing's contact episodes 6 → 0 (seeds 1–100),
        // 3 → 0 (101–200); bench_motion --others-growth.
        double othersGrowth = 0.125;
        // … capped at the gap the pair has now (false: a pair closer than the
        // grown gap must open it over the window).
        bool othersGrowthCapped = true;
        // Nothing admissible against everyone: the command coming least below
        // the gap, summed over the steps of fallbackWindow_s (≤ 0: the others'
        // window), instead of the one whose smallest gap is largest.
        bool fallbackByDepth = false;
        // When the requested command must change: the nearest candidate that
        // keeps the gap over this longer window too (everyone at their
        // commands, no tail), when one does; else as before.
        double changeWindow_s = 0.0;
        // … and keeping at least this much more than the gap (else the
        // nearest keeping the gap).
        double changeBuffer_m = 0.0;
        double fallbackWindow_s = -1.0;
        int passes = 3;                // rounds over our pairs (one resolution may break another)
        int directions = 16;           // candidate changes per ring, evenly round
        double ringStep_mps = 0.1;     // rings of candidate changes …
        int rings = 40;                // … this many
    };
    struct Body
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero(); // now (estimated)
        Eigen::Vector2d command_mps = Eigen::Vector2d::Zero();  // driven: the requested velocity, changed in place
        bool driven = false; // ours with a command; the others keep velocity_mps
    };

    explicit ReciprocalAvoidance(const Params &params) : m_params(params) {}
    ReciprocalAvoidance() : ReciprocalAvoidance(Params{}) {}
    const Params &params() const { return m_params; }

    // Changes the driven bodies' commands in place; returns how many changed.
    int apply(std::vector<Body> &bodies) const;

    // Positions every step_s from now over the window (driven: towards
    // `command`, then to rest over the tail when `tail`); the others at
    // constant velocity.
    std::vector<Eigen::Vector2d> predict(const Body &body, const Eigen::Vector2d &command_mps, bool tail,
                                         double window_s = 0.0) const; // 0: Params::window_s
    // The smallest centre distance − 2R of two sampled motions (same steps;
    // the shorter held at its last point), exact between steps for straight segments.
    // With growth_m > 0: the gap at step k counts growth_m·k less (a gap
    // required to grow by growth_m per step).
    static double minimumGap(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b,
                             double robotRadius_m, double growth_m = 0.0);

private:
    Eigen::Vector2d clampSpeed(const Eigen::Vector2d &v) const;
    double othersMargin() const { return m_params.othersMargin_m >= 0.0 ? m_params.othersMargin_m : m_params.margin_m; }
    double othersWindow() const { return m_params.othersWindow_s > 0.0 ? m_params.othersWindow_s : m_params.window_s; }
    double fallbackWindow() const { return m_params.fallbackWindow_s > 0.0 ? m_params.fallbackWindow_s : othersWindow(); }
    // Pair i, j of ours: search half changes; true if changed.
    bool resolvePair(std::vector<Body> &bodies, size_t i, size_t j) const;
    // Ours i against everyone: the nearest admissible command; true if changed.
    bool resolveAgainstAll(std::vector<Body> &bodies, size_t i) const;
    // Everyone body i could come near over the check, predicted once.
    struct Neighbour
    {
        std::vector<Eigen::Vector2d> path;
        double required_m = 0.0; // the gap to keep (less when already closer)
        bool driven = false;     // ours: checked with the braking tail when set
        double growth_m = 0.0;   // the required gap's growth per step
        bool capped = true;      // … never above the gap now
        double bound_m = 0.0;    // a lower bound of the gap − required under any command (the closest first)
    };
    // window_s > 0: everyone (ours too, at their commands) over that window, no tail.
    std::vector<Neighbour> neighbours(const std::vector<Body> &bodies, size_t i, double window_s = 0.0) const;
    // The smallest gap − required over window_s (as slackTo; one prediction for all).
    double slackOver(const std::vector<Neighbour> &neighbours, const Body &body, const Eigen::Vector2d &c,
                     double window_s, double floor) const;
    // The summed depth below the required gap over window_s (see Params::fallbackByDepth).
    double depthTo(const std::vector<Neighbour> &neighbours, const Body &body, const Eigen::Vector2d &c,
                   double window_s) const;
    // The smallest gap − required to all of them when `body` is commanded c
    // (≥ 0: admissible); once it is ≤ floor, some value ≤ floor (the search
    // only wants candidates better than floor).
    double slackTo(const std::vector<Neighbour> &neighbours, const Body &body, const Eigen::Vector2d &c,
                   double floor = -std::numeric_limits<double>::infinity()) const;

    Params m_params;
};

} // namespace ssl::motion
