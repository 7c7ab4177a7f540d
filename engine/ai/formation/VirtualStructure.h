#pragma once

#include "FormationResult.h"

namespace ssl::ai {

// A moving formation (virtual structure, thesis 2.1.3, after Lewis and Tan):
// the fitted shape is one rigid body whose pose moves; every robot keeps its
// slot, so its target at time t is the slot carried by the structure's pose.
// The structure frame's origin is the centroid of the slots at t = 0 and its
// heading 0 is the world x axis then; the motion is a constant twist (world
// velocity of the origin, angular rate about it), or a pose given directly.
class VirtualStructure
{
public:
    struct Pose
    {
        Eigen::Vector2d position = Eigen::Vector2d::Zero(); // of the structure's origin, m
        double heading = 0.0;                               // rad
    };

    VirtualStructure() = default;
    // Robot i holds slot i = targets[i] (the output of any formation method).
    static VirtualStructure fromTargets(const Points2 &targets);

    void setMotion(const Eigen::Vector2d &velocity, double angularRate);
    Pose poseAt(double t) const;
    Points2 targetsAt(double t) const;
    Points2 targetsFor(const Pose &pose) const;
    Points2 velocitiesAt(double t) const; // feed-forward slot velocities, m/s
    const Points2 &slots() const { return m_slots; } // in the structure frame
    const Pose &initialPose() const { return m_initial; }

private:
    Points2 m_slots;
    Pose m_initial;
    Eigen::Vector2d m_velocity = Eigen::Vector2d::Zero();
    double m_angularRate = 0.0;
};

} // namespace ssl::ai
