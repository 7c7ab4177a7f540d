#pragma once

#include "core/FieldGeometry.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ssl::sim {

// The two goals' walls (FieldGeometry::goalWalls, goalHeight_m high) as the
// simulator's bodies meet them (grSim builds the same). A ball shot in stops inside, a
// ball rolling past the goal outside the field bounces off its outer face,
// and robots cannot drive through them.
class GoalWalls
{
public:
    explicit GoalWalls(const FieldGeometry &field);

    using Box = FieldGeometry::Box;
    struct Contact
    {
        Eigen::Vector2d normal; // out of the wall, towards the circle's centre
        double depth_m = 0.0;   // how far the circle is inside the wall
    };

    // The deepest overlap of a circle with a wall, if it overlaps one.
    std::optional<Contact> contact(const Eigen::Vector2d &centre_m, double radius_m) const;
    // Moves a circle out of every wall it overlaps and reflects the part of
    // each velocity (several: a ball's velocity and its spin) that goes into
    // the wall, times the restitution. True when it touched a wall.
    bool push(Eigen::Vector2d &centre_m, double radius_m, double restitution,
              std::initializer_list<Eigen::Vector2d *> velocities) const;

    double height_m() const { return m_height_m; }
    const std::vector<Box> &boxes() const { return m_boxes; }

private:
    std::optional<Contact> contact(const Box &box, const Eigen::Vector2d &centre_m, double radius_m) const;

    std::vector<Box> m_boxes;
    double m_height_m = 0.0;
};

} // namespace ssl::sim
