#pragma once

#include "sim/WorldTruth.h"

namespace ssl::sim {
class GoalWalls;
}

namespace ssl::sim {

// A 43 mm, 46 g golf ball: slides after a kick, then rolls with a constant
// rolling-friction deceleration, flies ballistically when chipped, bounces
// off the floor and the walls.
//
// Sliding (the league's two-phase straight-kick model, ER-Force ETDP 2016;
// the geometry's BallModelStraightTwoPhase): a kicker hits the ball at its
// equator, so it leaves without spin and its contact point slips on the
// carpet. Kinetic friction μs g decelerates the centre (v̇ = −μs g) and spins
// the ball up (solid sphere, I = 2/5 m r²: the rolling speed ω r grows at
// 5/2 μs g) until ω r = v: rolling starts at 5/7 of the speed the sliding
// started with, after t = 2 v0 / (7 μs g) and d = 12 v0² / (49 μs g). From
// then on rolling friction only. The spin is kept as the ball's rolling
// velocity u = ω × r (the speed it would roll at); the ball slides while
// v ≠ u. A placed ball (teleport, dribbler, a robot's push) rolls.
class SimBall
{
public:
    static constexpr double kRadius_m = 0.0215;
    static constexpr double kMass_kg = 0.046;
    static constexpr double kGravity_mps2 = 9.81;
    static constexpr double kRollingDeceleration_mps2 = 0.5; // carpet, SSL-typical 0.3–0.6
    // μs g of a ball sliding on carpet: ≈ 0.3 g (the league's two-phase model
    // uses −3 m/s² as acc_slide; measured SSL carpets give 2.5–4 m/s²).
    static constexpr double kSlidingDeceleration_mps2 = 3.0;
    // Solid sphere: sliding ends at this fraction of the speed it began with.
    static constexpr double kRollingSpeedFraction = 5.0 / 7.0;
    static constexpr double kFloorRestitution = 0.5;
    static constexpr double kWallRestitution = 0.6;
    // The goals' inner walls are covered with foam (rules 2.1.3: "energy
    // absorbing material … to lessen the speed of deflections").
    static constexpr double kGoalRestitution = 0.2;

    // Realism knobs (scenario "ball_physics"; `sim --serve --ball-*`): the defaults are the constants above.
    struct Params
    {
        double rollingDeceleration_mps2 = kRollingDeceleration_mps2; // rolling friction, a = μr g [m/s²]
        double slidingDeceleration_mps2 = kSlidingDeceleration_mps2; // kinetic friction while sliding, μs g [m/s²]; 0: no sliding phase
        double floorRestitution = kFloorRestitution;                 // bounce after a chip [0–1]
        double wallRestitution = kWallRestitution;                   // bounce off the field walls [0–1]
        double goalRestitution = kGoalRestitution;                   // bounce off the goals' walls [0–1]
    };
    void setParams(const Params &params) { m_params = params; }
    const Params &params() const { return m_params; }

    // Placed rolling (its spin matches its velocity).
    void place(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero());
    // Kicked: the velocity without any spin, so it slides first.
    void kick(const Eigen::Vector3d &velocity);
    // goals: their walls stop the ball below their height (none: the boundary walls only).
    void step(double dt, double wallX, double wallY, const GoalWalls *goals = nullptr);

    const Eigen::Vector3d &position() const { return m_position; }
    const Eigen::Vector3d &velocity() const { return m_velocity; }
    // Sets the velocity with a matching spin (pushed, held): it rolls.
    void setVelocity(const Eigen::Vector3d &v)
    {
        m_velocity = v;
        m_rolling = v.head<2>();
    }
    void setPosition(const Eigen::Vector3d &p) { m_position = p; }
    bool onFloor() const { return m_position.z() <= kRadius_m + 1e-9 && std::abs(m_velocity.z()) < 1e-9; }
    // On the floor with its contact point slipping (after a kick, before it rolls).
    bool sliding() const { return onFloor() && (m_velocity.head<2>() - m_rolling).norm() > 0.0; }
    // ω × r: the speed the ball's spin would roll it at [m/s].
    const Eigen::Vector2d &rollingVelocity() const { return m_rolling; }
    BallTruth truth() const;

private:
    void slide(double dt);
    void roll(double dt);

    Eigen::Vector3d m_position{0.0, 0.0, kRadius_m};
    Eigen::Vector3d m_velocity = Eigen::Vector3d::Zero();
    Eigen::Vector2d m_rolling = Eigen::Vector2d::Zero();
    Params m_params;
};

} // namespace ssl::sim
