#include "motion/TrajectoryPlanner.h"

#include "core/Angle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ssl::motion {

namespace {
constexpr double kTwoPow32 = 4294967296.0;
constexpr double kMinSwitchFraction = 0.3;
constexpr double kNearGoal_m = 1e-3;
// An escape with this much clearance over its first moments has enough: then
// the one nearest the goal (not the one farthest from everyone).
constexpr double kEscapeClearance_m = 0.05;
// The fallback's ranking looks at robots that can come this fast at each other.
constexpr double kFallbackNearSpeed_mps = 6.0;
} // namespace

TrajectoryPlanner::TrajectoryPlanner(std::uint32_t seed) : m_rng(seed) {}

TrajectoryPlanner::TrajectoryPlanner(std::uint32_t seed, const Config &config) : m_config(config), m_rng(seed) {}

void TrajectoryPlanner::reset(std::uint32_t seed)
{
    m_rng.seed(seed);
    m_lastSub.reset();
    m_lastSwitchFraction = 1.0;
}

const char *TrajectoryPlanner::stateName(State s)
{
    switch (s) {
    case State::Direct:
        return "direct";
    case State::Detour:
        return "detour";
    case State::Braking:
        return "braking";
    }
    return "?";
}

// Uniform in [lo, hi) from the raw 32-bit output (std::uniform_real_distribution
// differs between standard libraries; this does not).
double TrajectoryPlanner::uniform(double lo, double hi)
{
    return lo + (hi - lo) * (static_cast<double>(m_rng()) / kTwoPow32);
}

const char *TrajectoryPlanner::inputError(const Request &r)
{
    if (!r.position_m.allFinite())
        return "position_m";
    if (!r.velocity_mps.allFinite())
        return "velocity_mps";
    if (!std::isfinite(r.orientation_rad))
        return "orientation_rad";
    if (!std::isfinite(r.angularVelocity_radps))
        return "angularVelocity_radps";
    if (!r.goal_m.allFinite())
        return "goal_m";
    if (r.goalOrientation_rad && !std::isfinite(*r.goalOrientation_rad))
        return "goalOrientation_rad";
    if (!r.limits.valid() || !std::isfinite(r.limits.maxSpeed_mps + r.limits.maxAcceleration_mps2 +
                                            r.limits.maxDeceleration_mps2 + r.limits.maxAngularSpeed_radps +
                                            r.limits.maxAngularAcceleration_radps2))
        return "limits";
    if (!std::isfinite(r.latency_s) || r.latency_s < 0.0)
        return "latency_s";
    return nullptr;
}

Eigen::Vector2d TrajectoryPlanner::clampToBoundary(const ObstacleSet &obstacles, Eigen::Vector2d p, double radius)
{
    if (const auto &b = obstacles.boundary()) {
        p.x() = std::clamp(p.x(), b->min_m.x() + radius, b->max_m.x() - radius);
        p.y() = std::clamp(p.y(), b->min_m.y() + radius, b->max_m.y() - radius);
    }
    return p;
}

TrajectoryPlanner::Candidate TrajectoryPlanner::makeCandidate(const Request &r, const Eigen::Vector2d &sub,
                                                              double switchFraction) const
{
    const Trajectory2D first(r.position_m, r.velocity_mps, sub, r.limits);
    const double tSwitch = switchFraction * first.totalTime();
    const Trajectory2D second(first.position(tSwitch), first.velocity(tSwitch), r.goal_m, r.limits);
    return {sub, switchFraction, tSwitch + second.totalTime(), PlannedTrajectory(first, tSwitch, second)};
}

double TrajectoryPlanner::worstClearance(const ObstacleSet &o, const PlannedTrajectory &t, double radius, double window,
                                         double stopBelow) const
{
    double worst = std::numeric_limits<double>::infinity();
    const Eigen::Vector2d p0 = t.position(0.0);
    for (const auto &[kind, index] : m_near) {
        const double start = std::min(0.0, o.clearance(kind, index, p0, 0.0, radius));
        for (double s = m_config.timeStep_s; s <= window + 1e-9; s += m_config.timeStep_s) {
            worst = std::min(worst, o.clearance(kind, index, t.position(s), s, radius) - start);
            if (worst < stopBelow)
                return worst;
        }
    }
    return worst;
}

TrajectoryPlanner::Plan TrajectoryPlanner::plan(const Request &r, const ObstacleSet &obstacles)
{
    const Config &c = m_config;
    const double radius = c.robotRadius_m + c.safetyMargin_m + std::max(0.0, std::isfinite(r.extraMargin_m) ? r.extraMargin_m : 0.0);
    Plan plan;
    if (const char *error = inputError(r)) {
        // Keep whatever is usable: brake from a finite state, else stand still.
        plan.inputError = error;
        plan.state = State::Braking;
        const bool stateOk = r.position_m.allFinite() && r.velocity_mps.allFinite();
        const TrajectoryLimits limits = r.limits.valid() ? r.limits : TrajectoryLimits{};
        plan.trajectory = PlannedTrajectory(
            stateOk ? Trajectory2D::braking(r.position_m, r.velocity_mps, limits) : Trajectory2D());
        plan.timeToTarget_s = 0.0;
        plan.commandVelocity_mps = stateOk ? plan.trajectory.velocity(std::isfinite(r.latency_s) ? r.latency_s : 0.0)
                                           : Eigen::Vector2d::Zero();
        m_lastSub.reset();
        return plan;
    }
    plan.heading = AngleTrajectory(r.orientation_rad, r.angularVelocity_radps,
                                   r.goalOrientation_rad.value_or(r.orientation_rad), r.limits);

    const PlannedTrajectory direct(Trajectory2D(r.position_m, r.velocity_mps, r.goal_m, r.limits));
    plan.timeToTarget_s = direct.totalTime();
    const auto directHit = obstacles.firstCollision(direct, radius, c.horizon_s, c.timeStep_s);
    plan.candidatesChecked = 1;
    auto finish = [&](Plan &p) -> Plan & {
        p.commandVelocity_mps = p.trajectory.velocity(r.latency_s);
        p.commandOmega_radps = p.heading.angularVelocity(r.latency_s);
        return p;
    };
    if (!directHit) {
        plan.state = State::Direct;
        plan.trajectory = direct;
        m_lastSub.reset();
        return finish(plan);
    }
    plan.directHit = directHit;

    // Hopeless: the direct trajectory is already in an obstacle (one it did
    // not start in) deeper than any other trajectory from this state can
    // deviate by then (|Δa| ≤ 2·a_max gives |Δp| ≤ a_max·t²): everything
    // collides, brake without searching.
    const double aMax = std::max(r.limits.maxAcceleration_mps2, r.limits.maxDeceleration_mps2);
    const double tHit = directHit->time_s;
    const bool hopeless =
        obstacles.clearance(directHit->kind, directHit->index, r.position_m, 0.0, radius) >= 0.0 &&
        -obstacles.clearance(directHit->kind, directHit->index, direct.position(tHit), tHit, radius) > aMax * tHit * tHit;
    if (hopeless) {
        plan.state = State::Braking;
        plan.trajectory = PlannedTrajectory(Trajectory2D::braking(r.position_m, r.velocity_mps, r.limits));
        m_lastSub.reset();
        return finish(plan);
    }

    // Sub-destinations around the direct path: along it, beside it on either
    // side; last frame's best first. Every sample draws the same number of
    // random values, so the sequence depends only on the seed and the frame count.
    std::vector<Candidate> &candidates = m_candidates; // kept between frames: no allocation per plan
    candidates.clear();
    if (m_lastSub)
        candidates.push_back(makeCandidate(r, *m_lastSub, m_lastSwitchFraction));
    const Eigen::Vector2d toGoal = r.goal_m - r.position_m;
    const double length = toGoal.norm();
    const Eigen::Vector2d along = length > kNearGoal_m ? Eigen::Vector2d(toGoal / length)
                                  : r.velocity_mps.norm() > 0.0 ? Eigen::Vector2d(r.velocity_mps.normalized())
                                                                : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d beside(-along.y(), along.x());
    const Eigen::Vector2d hitPoint = direct.position(directHit->time_s);
    const double hitAlong = (hitPoint - r.position_m).dot(along);
    for (int i = 0; i < c.samples; ++i) {
        // Half the samples beside the point of the first collision, half anywhere along the path.
        const double u = uniform(0.0, 1.0), lateral = uniform(c.minLateral_m, c.maxLateral_m);
        const double side = uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
        const double fraction = uniform(kMinSwitchFraction, 1.0);
        const double s = (i % 2 == 0) ? hitAlong + (u - 0.5) * 0.5 : u * std::max(length, 0.5);
        Eigen::Vector2d sub = r.position_m + along * s + beside * side * lateral;
        candidates.push_back(makeCandidate(r, clampToBoundary(obstacles, sub, radius), fraction));
    }
    for (int i = 0; i < c.aroundSamples; ++i) {
        // Any direction from the robot, in equal sectors (one random angle in each).
        const double angle = 2.0 * kPi * (i + uniform(0.0, 1.0)) / c.aroundSamples;
        const double distance = uniform(c.minAround_m, c.maxAround_m);
        const double fraction = uniform(kMinSwitchFraction, 1.0);
        const Eigen::Vector2d sub = r.position_m + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        candidates.push_back(makeCandidate(r, clampToBoundary(obstacles, sub, radius), fraction));
    }
    // Fastest first (ties: sampling order), sorting indices, not trajectories.
    m_order.resize(candidates.size());
    for (size_t i = 0; i < m_order.size(); ++i)
        m_order[i] = i;
    std::sort(m_order.begin(), m_order.end(), [&](size_t a, size_t b) {
        return candidates[a].time_s < candidates[b].time_s || (candidates[a].time_s == candidates[b].time_s && a < b);
    });
    const auto takeDetour = [&](const Candidate &k) -> Plan & {
        plan.state = State::Detour;
        plan.trajectory = k.trajectory;
        plan.timeToTarget_s = k.time_s;
        plan.subDestination_m = k.subDestination;
        m_lastSub = k.subDestination;
        m_lastSwitchFraction = k.switchFraction;
        return finish(plan);
    };
    // The candidate whose first collision lies latest, if none is free.
    std::optional<size_t> latest;
    double latestHit_s = directHit->time_s;
    for (const size_t index : m_order) {
        const Candidate &k = candidates[index];
        ++plan.candidatesChecked;
        const auto hit = obstacles.firstCollision(k.trajectory, radius, c.horizon_s, c.timeStep_s);
        if (!hit)
            return takeDetour(k);
        if (hit->time_s > latestHit_s) {
            latestHit_s = hit->time_s;
            latest = index;
        }
    }

    // Nothing is free: brake, and wait where it stops — unless something
    // moving would hit it there sooner than a candidate's first collision
    // (an opponent running into a standing robot): then evade on that
    // candidate, replanned next frame like any detour.
    const PlannedTrajectory braking(Trajectory2D::braking(r.position_m, r.velocity_mps, r.limits));
    ++plan.candidatesChecked;
    if (c.fallbackWindow_s > 0.0) {
        // Every obstacle that can come within reach over the window (a robot
        // at most kNearSpeed_mps relative): robots by distance, the rest always.
        m_near.clear();
        const double reach = kFallbackNearSpeed_mps * c.fallbackWindow_s + 2.0 * radius;
        for (int i = 0; i < static_cast<int>(obstacles.movingCircles().size()); ++i)
            if ((obstacles.movingCircles()[static_cast<size_t>(i)].position_m - r.position_m).norm() <
                reach + obstacles.movingCircles()[static_cast<size_t>(i)].maxRadius(c.fallbackWindow_s))
                m_near.push_back({ObstacleSet::Kind::MovingCircle, i});
        for (int i = 0; i < static_cast<int>(obstacles.trajectories().size()); ++i) {
            const auto &t = obstacles.trajectories()[static_cast<size_t>(i)];
            if ((t.position(0.0) - r.position_m).norm() < reach + t.radius(c.fallbackWindow_s))
                m_near.push_back({ObstacleSet::Kind::Trajectory, i});
        }
        for (int i = 0; i < static_cast<int>(obstacles.circles().size()); ++i)
            m_near.push_back({ObstacleSet::Kind::Circle, i});
        for (int i = 0; i < static_cast<int>(obstacles.rectangles().size()); ++i)
            m_near.push_back({ObstacleSet::Kind::Rectangle, i});
        if (obstacles.boundary())
            m_near.push_back({ObstacleSet::Kind::Boundary, 0});
        const double brakingWorst = worstClearance(obstacles, braking, radius, c.fallbackWindow_s,
                                                   -std::numeric_limits<double>::infinity());
        std::optional<size_t> best;
        double bestWorst = brakingWorst + c.fallbackGain_m;
        for (const size_t index : m_order) {
            ++plan.candidatesChecked;
            const double w = worstClearance(obstacles, candidates[index].trajectory, radius, c.fallbackWindow_s, bestWorst);
            if (w > bestWorst) {
                bestWorst = w;
                best = index;
            }
        }
        if (best)
            return takeDetour(candidates[*best]);
        plan.state = State::Braking;
        plan.trajectory = braking;
        m_lastSub.reset();
        return finish(plan);
    }
    const auto brakingHit = obstacles.firstCollision(braking, radius, c.horizon_s, c.timeStep_s, true);
    if (brakingHit) {
        // Braking is hit: the way out hit latest — a stop somewhere round
        // the robot (away from the goal too; when hit within escapeSafe_s and
        // escapes are on), or the candidate hit latest.
        // Ranked: free (standing there to the horizon) first, then by when
        // they are hit (all later than escapeSafe_s alike: it replans long
        // before), ties by the least clearance over the first
        // escapeClearance_s (room for tracking errors and turns) up to
        // kEscapeClearance_m, then by the distance to the goal.
        std::optional<Candidate> escape;
        double escapeHit_s = brakingHit->time_s, escapeClearance = -std::numeric_limits<double>::infinity();
        double escapeToGoal_m = std::numeric_limits<double>::infinity();
        const double speed = r.velocity_mps.norm();
        const Eigen::Vector2d heading = speed > kNearGoal_m ? Eigen::Vector2d(r.velocity_mps / speed) : along;
        for (int i = 0; brakingHit->time_s < c.escapeSafe_s && i < c.escapeDirections; ++i) {
            const double angle = 2.0 * kPi * i / c.escapeDirections;
            const Eigen::Vector2d dir(heading.x() * std::cos(angle) - heading.y() * std::sin(angle),
                                      heading.x() * std::sin(angle) + heading.y() * std::cos(angle));
            for (const double distance : c.escapeDistances_m) {
                const Eigen::Vector2d stop = clampToBoundary(obstacles, r.position_m + distance * dir, radius);
                PlannedTrajectory t(Trajectory2D(r.position_m, r.velocity_mps, stop, r.limits));
                ++plan.candidatesChecked;
                const auto hit = obstacles.firstCollision(t, radius, c.horizon_s, c.timeStep_s, true);
                const double at = hit ? std::min(hit->time_s, c.escapeSafe_s) : std::numeric_limits<double>::infinity();
                if (at < escapeHit_s)
                    continue;
                double least = std::numeric_limits<double>::infinity();
                for (double s = 0.0; s <= c.escapeClearance_s + 1e-9; s += c.timeStep_s) {
                    const Eigen::Vector2d q = t.position(s);
                    least = std::min(least, obstacles.clearance(q, s, radius));
                    const double reach = 0.5 * c.escapeReach_mps2 * s * s;
                    for (int m = 0; reach > 0.0 && m < static_cast<int>(obstacles.movingCircles().size()); ++m)
                        least = std::min(least, obstacles.clearance(ObstacleSet::Kind::MovingCircle, m, q, s, radius) - reach);
                }
                // Enough clearance is enough: then the stop nearest the goal.
                least = std::min(least, kEscapeClearance_m);
                const double toGoal_m = (stop - r.goal_m).norm();
                if (at > escapeHit_s || least > escapeClearance ||
                    (least == escapeClearance && toGoal_m < escapeToGoal_m)) {
                    escapeHit_s = at;
                    escapeClearance = least;
                    escapeToGoal_m = toGoal_m;
                    escape = Candidate{stop, 1.0, t.totalTime(), t};
                }
            }
        }
        const bool escapeBest = escape && (!latest || escapeHit_s >= std::min(latestHit_s, c.escapeSafe_s));
        const double bestHit_s = escapeBest ? escapeHit_s : latestHit_s;
        if ((escapeBest || latest) && bestHit_s > brakingHit->time_s + c.evadeGain_s) {
            if (!escapeBest)
                return takeDetour(candidates[*latest]);
            plan.state = State::Detour;
            plan.trajectory = escape->trajectory;
            plan.subDestination_m = escape->subDestination;
            m_lastSub.reset();
            return finish(plan);
        }
    }
    plan.state = State::Braking;
    plan.trajectory = braking;
    m_lastSub.reset();
    return finish(plan);
}

} // namespace ssl::motion
