#pragma once

#include "core/FieldGeometry.h"

#include <Eigen/Core>

#include <vector>

namespace ssl::ai {

// Where a rolling ball will go until it rests, walls included: a ball that
// leaves the field comes back off the boundary wall (the simulator's and a
// real field's), and in STOP every robot must keep 0.5 m from it all the
// way. Straight rolling at a constant deceleration (BallPath's model),
// reflected at the walls' inner faces with a restitution on the normal
// component; robots are not predicted.
class BallRollout
{
public:
    static constexpr double kWallRestitution = 0.6; // the built-in simulator's default; real walls 0.5–0.7
    static constexpr int kMaxBounces = 3;
    static constexpr double kBallRadius_m = 0.0215;

    // The path's corners after the start: each wall contact, then the rest point.
    static std::vector<Eigen::Vector2d> path(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps,
                                             const FieldGeometry &field, double deceleration_mps2,
                                             double restitution = kWallRestitution);
};

} // namespace ssl::ai
