#pragma once

#include "sim/WorldTruth.h"

namespace ssl::sim {

// A 43 mm, 46 g golf ball: rolls with a constant rolling-friction deceleration,
// flies ballistically when chipped, bounces off the floor and the walls.
class SimBall
{
public:
    static constexpr double kRadius_m = 0.0215;
    static constexpr double kMass_kg = 0.046;
    static constexpr double kGravity_mps2 = 9.81;
    static constexpr double kRollingDeceleration_mps2 = 0.5; // carpet, SSL-typical 0.3–0.6
    static constexpr double kFloorRestitution = 0.5;
    static constexpr double kWallRestitution = 0.6;

    // Realism knobs (scenario "ball"; `sim --serve --ball-*`): the defaults are the constants above.
    struct Params
    {
        double rollingDeceleration_mps2 = kRollingDeceleration_mps2; // rolling friction, a = μr g [m/s²]
        double floorRestitution = kFloorRestitution;                 // bounce after a chip [0–1]
        double wallRestitution = kWallRestitution;                   // bounce off the field walls [0–1]
    };
    void setParams(const Params &params) { m_params = params; }
    const Params &params() const { return m_params; }

    void place(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero());
    void step(double dt, double wallX, double wallY);

    const Eigen::Vector3d &position() const { return m_position; }
    const Eigen::Vector3d &velocity() const { return m_velocity; }
    void setVelocity(const Eigen::Vector3d &v) { m_velocity = v; }
    void setPosition(const Eigen::Vector3d &p) { m_position = p; }
    bool onFloor() const { return m_position.z() <= kRadius_m + 1e-9 && std::abs(m_velocity.z()) < 1e-9; }
    BallTruth truth() const;

private:
    Eigen::Vector3d m_position{0.0, 0.0, kRadius_m};
    Eigen::Vector3d m_velocity = Eigen::Vector3d::Zero();
    Params m_params;
};

} // namespace ssl::sim
