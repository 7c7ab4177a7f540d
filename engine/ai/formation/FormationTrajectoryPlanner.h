#pragma once

#include "core/RobotSpec.h"

#include "FormationPlan.h"

namespace ssl::ai {

// Collision-free trajectories from the starts to the assigned targets, a pure
// function the engine loop follows with go-to-point (sample positionAt(t)).
// Prioritised planning: robots in order of decreasing path length each get the
// straight path with a trapezoidal profile and the earliest start delay that
// keeps them ≥ 2R + margin from every robot planned before (which wait at their
// starts before moving and stay at their targets after); if no delay works, a
// detour (round a side waypoint, or a lane change), then another robot order.
// Prioritised planning is not complete: it can fail (collisionFree = false). Checked at a time
// step with a speed-dependent slack, so the clearance holds between samples.
class FormationTrajectoryPlanner
{
public:
    struct Limits
    {
        double maxSpeed = 2.0;        // m/s
        double maxAcceleration = 3.0; // m/s²
        double robotRadius = RobotSpec::kSslRadius_m; // m
        double margin = 0.02;         // m, gap between robot bodies
        double timeStep = 0.01;       // s, collision check
        double delayStep = 0.05;      // s, start delays tried
        double maxDelay = 20.0;       // s
    };

    FormationTrajectoryPlanner() = default;
    explicit FormationTrajectoryPlanner(const Limits &limits) : m_limits(limits) {}

    FormationPlan plan(const Points2 &starts, const Points2 &targets) const;
    double clearance() const { return 2 * m_limits.robotRadius + m_limits.margin; }

    // Smallest centre distance between any two trajectories, sampled every dt.
    static double minimumDistance(const std::vector<RobotTrajectory> &trajectories, double dt);

private:
    bool compatible(const RobotTrajectory &candidate, const std::vector<const RobotTrajectory *> &others) const;
    bool planOrder(const Points2 &starts, const Points2 &targets, const std::vector<size_t> &order,
                   std::vector<RobotTrajectory> &out) const;

    Limits m_limits;
};

} // namespace ssl::ai
