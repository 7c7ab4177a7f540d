#pragma once

#include "motion/MotionLimits.h"

#include <Eigen/Core>

#include <optional>

namespace ssl::motion {

// Drives a holonomic robot to a point (thesis 5.1) — in the thesis's form and
// in ours.
//
// thesisVelocity() is eqs. 5.1–5.11 as written, except that the error angle
// uses atan2 (eq. 5.3's tan⁻¹(e_y/e_x) loses the quadrant and divides by
// zero for e_x = 0): velocity = error vector, saturated at V_thrs, rotated
// into the robot frame by R_z⁻¹(Υ). Its gain is 1 s⁻¹ and it ignores
// acceleration, so a real robot with 150 ms of latency overshoots.
//
// step() is what we drive with: a braking curve v = √(2·a_dec·d) capped at
// the speed limit (linear in the last few centimetres), an acceleration limit
// on the commanded velocity, the same for the heading, and the rotation into
// the robot frame at the heading the robot will have half-way through the
// cycle. Once arrived it commands zero until the robot is pushed out of three times
// the position tolerance or twice the heading tolerance, so vision noise does not make it jitter on the spot.
class GoToPoint
{
public:
    struct State
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        double orientation_rad = 0.0;
    };
    struct Target
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
        std::optional<double> orientation_rad; // unset: keep the current heading (drive without rotating)
    };
    struct Command
    {
        Eigen::Vector2d fieldVelocity_mps = Eigen::Vector2d::Zero();
        double omega_radps = 0.0;
        Eigen::Vector2d robotVelocity_mps = Eigen::Vector2d::Zero(); // x forward, y left
        bool arrived = false;
    };

    // Thesis eqs. 5.1–5.11; returns the robot-frame velocity.
    static Eigen::Vector2d thesisVelocity(const Eigen::Vector2d &robot_m, double orientation_rad,
                                          const Eigen::Vector2d &goal_m, double vThreshold_mps);
    // R_z⁻¹(α) v (eq. 5.10).
    static Eigen::Vector2d toRobotFrame(const Eigen::Vector2d &field, double orientation_rad);
    static double wrapAngle(double a);

    explicit GoToPoint(const MotionLimits &limits = {}) : m_limits(limits) {}
    void setLimits(const MotionLimits &limits) { m_limits = limits; }
    const MotionLimits &limits() const { return m_limits; }

    // One control cycle of length dt_s from the (latency-predicted) state.
    Command step(const State &state, const Target &target, double dt_s);
    // Forget the commanded velocity (after a halt, or when the robot was moved by hand).
    void reset(const Eigen::Vector2d &fieldVelocity_mps = Eigen::Vector2d::Zero(), double omega_radps = 0.0);
    // A new target while moving: keep the commanded velocity (no jerk to a
    // standstill), forget the held heading and the arrival.
    void retarget()
    {
        m_heldHeading.reset();
        m_holding = false;
    }
    // Continue from this velocity (after something downstream changed it).
    void setCommandedVelocity(const Eigen::Vector2d &fieldVelocity_mps) { m_velocity = fieldVelocity_mps; }
    // The fixed heading held while driving without a target orientation.
    std::optional<double> heldHeading() const { return m_heldHeading; }

private:
    static double brakingSpeed(double distance, double maxSpeed, double deceleration, double linearZone);

    MotionLimits m_limits;
    Eigen::Vector2d m_velocity = Eigen::Vector2d::Zero();
    double m_omega = 0.0;
    std::optional<double> m_heldHeading;
    bool m_holding = false; // arrived: zero command until the error leaves the hysteresis band
};

} // namespace ssl::motion
