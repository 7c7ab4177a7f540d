#include "sim/GoalWalls.h"

#include <algorithm>
#include <cmath>

namespace ssl::sim {

GoalWalls::GoalWalls(const FieldGeometry &field) : m_height_m(field.goalHeight_m)
{
    if (!field.hasGoalWalls())
        return;
    for (const double s : {1.0, -1.0})
        for (const Box &b : field.goalWalls(s))
            m_boxes.push_back(b);
}

std::optional<GoalWalls::Contact> GoalWalls::contact(const Box &box, const Eigen::Vector2d &c, double r) const
{
    const Eigen::Vector2d q = c.cwiseMax(box.min_m).cwiseMin(box.max_m);
    const Eigen::Vector2d d = c - q;
    const double dist = d.norm();
    if (dist >= r)
        return std::nullopt;
    if (dist > 1e-12)
        return Contact{d / dist, r - dist};
    // The centre is inside the wall (a step too long, or placed there): out
    // through the nearest face.
    const double faces[4] = {c.x() - box.min_m.x(), box.max_m.x() - c.x(), c.y() - box.min_m.y(), box.max_m.y() - c.y()};
    const Eigen::Vector2d normals[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    const int k = int(std::min_element(faces, faces + 4) - faces);
    return Contact{normals[k], faces[k] + r};
}

std::optional<GoalWalls::Contact> GoalWalls::contact(const Eigen::Vector2d &centre_m, double radius_m) const
{
    std::optional<Contact> deepest;
    for (const Box &b : m_boxes)
        if (auto c = contact(b, centre_m, radius_m); c && (!deepest || c->depth_m > deepest->depth_m))
            deepest = c;
    return deepest;
}

bool GoalWalls::push(Eigen::Vector2d &centre_m, double radius_m, double restitution,
                     std::initializer_list<Eigen::Vector2d *> velocities) const
{
    bool hit = false;
    for (const Box &b : m_boxes) {
        const auto c = contact(b, centre_m, radius_m);
        if (!c)
            continue;
        hit = true;
        centre_m += c->normal * c->depth_m;
        for (Eigen::Vector2d *v : velocities) {
            const double into = v->dot(c->normal);
            if (into < 0.0)
                *v -= (1.0 + restitution) * into * c->normal;
        }
    }
    return hit;
}

} // namespace ssl::sim
