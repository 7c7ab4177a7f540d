#pragma once

#include "motion/TrajectoryPlanner.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::loop {

// What the planner did for one robot this frame, for the snapshot: the
// robot status panel shows the state and the time to target, the field view
// the trajectory, the sub-destination and the obstacles it was checked against.
struct PlanStatus
{
    using State = motion::TrajectoryPlanner::State;
    struct Circle
    {
        Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
        double radius_m = 0.0; // the obstacle's own size (the robot's radius not added)
    };
    struct Rectangle
    {
        Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
    };

    State state = State::Direct;
    double timeToTarget_s = 0.0;
    // The goal lay inside an obstacle (on a robot, in a defense area, out of
    // the field): the robot drives to the nearest free point instead and
    // the task never counts as arrived.
    bool goalBlocked = false;
    Eigen::Vector2d goal_m = Eigen::Vector2d::Zero(); // what was planned to (the free point when blocked)
    std::optional<Eigen::Vector2d> subDestination_m;  // Detour
    std::vector<Eigen::Vector2d> trajectory_m;        // the plan sampled every kSample_s, from now to its end
    std::vector<Circle> circles;                      // obstacles at the planning instant
    std::vector<Rectangle> rectangles;
    double planTime_us = 0.0;

    static constexpr double kSample_s = 0.05;
    static constexpr int kMaxSamples = 80; // 4 s of trajectory drawn
};

inline const char *planStateName(PlanStatus::State s)
{
    return motion::TrajectoryPlanner::stateName(s);
}

} // namespace ssl::loop
