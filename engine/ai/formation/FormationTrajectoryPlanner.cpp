#include "FormationTrajectoryPlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

namespace ssl::ai {

namespace {
constexpr int kOrderAttempts = 16; // robot orders tried: by length, reversed, then shuffled
}

bool FormationTrajectoryPlanner::compatible(const RobotTrajectory &a, const std::vector<const RobotTrajectory *> &others) const
{
    const double need = clearance();
    const double dt = m_limits.timeStep;
    for (const RobotTrajectory *b : others) {
        const double from = std::min(a.startTime(), b->startTime());
        const double to = std::max(a.endTime(), b->endTime());
        // Before both move and after both stop the distance is constant: check the ends and the span.
        for (double t = from;; t += dt) {
            const double tt = std::min(t, to);
            const double d = (a.positionAt(tt) - b->positionAt(tt)).norm();
            // Distance is Lipschitz in the relative speed: between samples it can drop by at
            // most (speed bound a + speed bound b)·dt/2 below the larger of the two samples.
            const double slack = 0.5 * dt * (a.speedBoundAfter(tt, dt) + b->speedBoundAfter(tt, dt));
            if (d < need + slack - 1e-12)
                return false;
            if (tt >= to)
                break;
        }
    }
    return true;
}

bool FormationTrajectoryPlanner::planOrder(const Points2 &starts, const Points2 &targets,
                                           const std::vector<size_t> &order, std::vector<RobotTrajectory> &out) const
{
    const size_t n = starts.size();
    out.assign(n, RobotTrajectory());
    std::vector<const RobotTrajectory *> planned;
    std::vector<char> done(n, 0);
    for (const size_t i : order) {
        // Robots not planned yet are checked against this one when their turn comes
        // (including the time they still wait at their starts).
        std::vector<Points2> routes{{starts[i], targets[i]}};
        const Eigen::Vector2d d = targets[i] - starts[i];
        if (d.norm() > 0.0) {
            const Eigen::Vector2d side = Eigen::Vector2d(-d.y(), d.x()).normalized();
            for (const double k : {1.0, -1.0, 2.0, -2.0, 3.0, -3.0}) // bend round the middle
                routes.push_back({starts[i], 0.5 * (starts[i] + targets[i]) + side * (k * clearance()), targets[i]});
            for (const double k : {1.0, -1.0, 2.0, -2.0}) // change lanes: sideways first, along, back in
                routes.push_back({starts[i], starts[i] + side * (k * clearance()), targets[i] + side * (k * clearance()),
                                  targets[i]});
        }
        bool ok = false;
        for (const Points2 &route : routes) {
            for (double delay = 0.0; delay <= m_limits.maxDelay && !ok; delay += m_limits.delayStep) {
                RobotTrajectory candidate(route, delay, m_limits.maxSpeed, m_limits.maxAcceleration);
                if (compatible(candidate, planned)) {
                    out[i] = candidate;
                    ok = true;
                }
            }
            if (ok)
                break;
        }
        if (!ok)
            return false;
        done[i] = 1;
        planned.push_back(&out[i]);
    }
    return true;
}

FormationPlan FormationTrajectoryPlanner::plan(const Points2 &starts, const Points2 &targets) const
{
    FormationPlan p;
    const size_t n = starts.size();
    if (targets.size() != n) {
        p.error = "starts and targets differ in number";
        return p;
    }
    if (!(m_limits.maxSpeed > 0) || !(m_limits.maxAcceleration > 0) || !(m_limits.timeStep > 0) ||
        !(m_limits.delayStep > 0)) {
        p.error = "speed, acceleration and time steps must be > 0";
        return p;
    }
    const double need = clearance();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            if ((starts[i] - starts[j]).norm() < need - 1e-12)
                p.error = "robots " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                          " start closer than 2R + margin";
            else if ((targets[i] - targets[j]).norm() < need - 1e-12)
                p.error = "targets of robots " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                          " are closer than 2R + margin";
            if (!p.error.empty())
                return p;
        }
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return (targets[a] - starts[a]).norm() > (targets[b] - starts[b]).norm();
    });
    std::mt19937 rng(1); // deterministic
    bool ok = false;
    for (int attempt = 0; attempt < kOrderAttempts && !ok; ++attempt) {
        if (attempt == 1)
            std::reverse(order.begin(), order.end()); // short moves first: they clear the way
        else if (attempt > 1)
            std::shuffle(order.begin(), order.end(), rng);
        ok = planOrder(starts, targets, order, p.trajectories);
    }
    if (!ok) {
        p.error = "no collision-free plan found within the delay limit";
        // Fall back to the direct motions so the caller still has something to show.
        p.trajectories.clear();
        for (size_t i = 0; i < n; ++i)
            p.trajectories.emplace_back(Points2{starts[i], targets[i]}, 0.0, m_limits.maxSpeed, m_limits.maxAcceleration);
    }
    for (const auto &t : p.trajectories)
        p.timeToFormation = std::max(p.timeToFormation, t.endTime());
    p.minClearance = minimumDistance(p.trajectories, m_limits.timeStep);
    p.collisionFree = ok;
    return p;
}

double FormationTrajectoryPlanner::minimumDistance(const std::vector<RobotTrajectory> &trajectories, double dt)
{
    double end = 0.0;
    for (const auto &t : trajectories)
        end = std::max(end, t.endTime());
    double best = std::numeric_limits<double>::infinity();
    for (double t = 0.0;; t += dt) {
        const double tt = std::min(t, end);
        for (size_t i = 0; i < trajectories.size(); ++i)
            for (size_t j = i + 1; j < trajectories.size(); ++j)
                best = std::min(best, (trajectories[i].positionAt(tt) - trajectories[j].positionAt(tt)).norm());
        if (tt >= end)
            break;
    }
    return best;
}

} // namespace ssl::ai
