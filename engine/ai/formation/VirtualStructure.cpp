#include "VirtualStructure.h"

#include "core/Angle.h"

#include <cmath>

namespace ssl::ai {

VirtualStructure VirtualStructure::fromTargets(const Points2 &targets)
{
    VirtualStructure s;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto &t : targets)
        centroid += t;
    if (!targets.empty())
        centroid /= static_cast<double>(targets.size());
    s.m_initial.position = centroid;
    for (const auto &t : targets)
        s.m_slots.push_back(t - centroid);
    return s;
}

void VirtualStructure::setMotion(const Eigen::Vector2d &velocity, double angularRate)
{
    m_velocity = velocity;
    m_angularRate = angularRate;
}

VirtualStructure::Pose VirtualStructure::poseAt(double t) const
{
    return Pose{m_initial.position + m_velocity * t, m_initial.heading + m_angularRate * t};
}

Points2 VirtualStructure::targetsFor(const Pose &pose) const
{
    Points2 out;
    out.reserve(m_slots.size());
    for (const auto &q : m_slots)
        out.emplace_back(pose.position + toFieldFrame(q, pose.heading));
    return out;
}

Points2 VirtualStructure::targetsAt(double t) const { return targetsFor(poseAt(t)); }

Points2 VirtualStructure::velocitiesAt(double t) const
{
    const Pose p = poseAt(t);
    Points2 out;
    for (const auto &q : m_slots) {
        const Eigen::Vector2d r = toFieldFrame(q, p.heading);
        out.emplace_back(m_velocity + m_angularRate * Eigen::Vector2d(-r.y(), r.x())); // v + ω × r
    }
    return out;
}

} // namespace ssl::ai
