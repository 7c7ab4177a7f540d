#pragma once

#include "motion/AngleTrajectory.h"
#include "motion/ObstacleSet.h"
#include "motion/PlannedTrajectory.h"
#include "motion/TrajectoryLimits.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace ssl::motion {

// One robot's motion planner, called once per frame (keep one object per
// robot: it remembers last frame's best detour and owns its seeded random
// sequence, so a given seed and input sequence give the same plans).
//
// Each frame: the direct time-optimal trajectory to the goal is checked
// against the obstacles every timeStep over the horizon. Free: Direct. Else
// sub-destinations are sampled around the direct path (plus last frame's
// best), each giving "towards the sub-destination, then from the state at a
// sampled switch time on to the goal"; the candidates are sorted by arrival
// time and the first collision-free one is taken: Detour. If none is free:
// Braking — full braking along the current velocity, the shortest stop there
// is, so no collision later than the stopping time can happen while moving —
// unless something moving would hit the robot where it stops sooner than
// the candidate with the latest first collision would collide: then that
// candidate (Detour, evading).
// The command is the plan's velocity at t = latency (field frame).
class TrajectoryPlanner
{
public:
    enum class State { Direct, Detour, Braking };
    struct Config
    {
        double horizon_s = 1.5;     // obstacles are checked this far ahead (2 s crossed slower, more stuck) …
        double timeStep_s = 0.025;  // … at this spacing
        double robotRadius_m = 0.09;
        double safetyMargin_m = 0.02; // added to the robot's radius
        int samples = 16;            // random sub-destinations per frame (plus last frame's best)
        double maxLateral_m = 1.5;   // sub-destinations up to this far beside the direct path …
        double minLateral_m = 0.15;  // … and at least this far
        // Sub-destinations around the robot itself, behind and beside it too
        // (backing off from something coming at it), this far from it.
        int aroundSamples = 4;
        double minAround_m = 0.2;
        double maxAround_m = 0.7;
        // An evasive candidate must put the first collision at least this much
        // later than braking and waiting does (else braking, the predictable choice).
        double evadeGain_s = 0.1;
        // When nothing is free and braking would be hit within escapeSafe_s:
        // stops at points round the robot (escapeDirections evenly spaced
        // from its velocity's direction, at each of escapeDistances_m),
        // checked like braking (standing there to the horizon); the best
        // competes with the candidate hit latest. 0: off, the default — on
        // the crowd crossing it gave more contacts and slower crossings
        // (bench_motion --escape-directions 8).
        int escapeDirections = 0;
        std::vector<double> escapeDistances_m{0.3, 0.7};
        double escapeSafe_s = 1.0;      // hit no sooner than this: all alike (but worse than free)
        double escapeClearance_s = 0.5; // ties: the most clearance over this …
        double escapeReach_mps2 = 0.0;  // … from moving obstacles grown by ½·this·t² (where they can be, turning now)
        // When nothing is free: rank braking and every candidate by the
        // worst clearance over the first fallbackWindow_s (an obstacle it
        // starts in counted from how deep it is then) and take the best —
        // braking unless a candidate keeps fallbackGain_m more (0: off, the
        // first collision's time decides as above). A graze inside the
        // margin is then told from driving into someone.
        double fallbackWindow_s = 0.0;
        double fallbackGain_m = 0.01;
    };
    struct Request
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero(); // field frame
        double orientation_rad = 0.0;
        double angularVelocity_radps = 0.0;
        Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
        std::optional<double> goalOrientation_rad; // unset: keep the current heading
        TrajectoryLimits limits;
        double latency_s = 0.0; // when the command takes effect, from the state's time
        double extraMargin_m = 0.0; // added to Config::safetyMargin_m for this plan (its tracking error)
    };
    struct Plan
    {
        State state = State::Direct;
        PlannedTrajectory trajectory;
        AngleTrajectory heading;
        double timeToTarget_s = 0.0; // Braking: the direct trajectory's time, as if it were free
        std::optional<Eigen::Vector2d> subDestination_m; // Detour only
        std::optional<ObstacleSet::Hit> directHit;       // when and with what the direct trajectory would collide
        Eigen::Vector2d commandVelocity_mps = Eigen::Vector2d::Zero(); // field frame, at t = latency
        double commandOmega_radps = 0.0;
        int candidatesChecked = 0; // trajectories checked against the obstacles (cost indicator)
        // Bad input (non-finite state or goal, limits ≤ 0): the field at fault;
        // the plan is then a full stop (Braking) and commands no speed-up.
        const char *inputError = nullptr;
    };

    explicit TrajectoryPlanner(std::uint32_t seed = 1);
    TrajectoryPlanner(std::uint32_t seed, const Config &config);
    void setConfig(const Config &config) { m_config = config; }
    const Config &config() const { return m_config; }
    // Forget last frame's best and restart the random sequence.
    void reset(std::uint32_t seed);

    Plan plan(const Request &request, const ObstacleSet &obstacles);

    static const char *stateName(State s);
    // The first field of the request that cannot be planned with, or null.
    static const char *inputError(const Request &r);

private:
    struct Candidate
    {
        Eigen::Vector2d subDestination;
        double switchFraction; // of the first leg's duration
        double time_s;
        PlannedTrajectory trajectory;
    };
    double uniform(double lo, double hi);
    Candidate makeCandidate(const Request &r, const Eigen::Vector2d &sub, double switchFraction) const;
    // The worst clearance of t over [0, window] from the obstacles in near
    // (each counted from its clearance at t = 0 if that is < 0); stops early
    // below `stopBelow`.
    double worstClearance(const ObstacleSet &obstacles, const PlannedTrajectory &t, double radius_m, double window_s,
                          double stopBelow) const;
    // Inside the boundary by the robot's radius (unchanged without one).
    static Eigen::Vector2d clampToBoundary(const ObstacleSet &obstacles, Eigen::Vector2d p_m, double radius_m);

    Config m_config;
    std::mt19937 m_rng;
    std::vector<Candidate> m_candidates; // scratch, reused every frame
    std::vector<size_t> m_order;
    std::vector<std::pair<ObstacleSet::Kind, int>> m_near; // scratch: the obstacles the fallback ranks by
    std::optional<Eigen::Vector2d> m_lastSub;
    double m_lastSwitchFraction = 1.0;
};

} // namespace ssl::motion
