#pragma once

#include "core/RobotSpec.h"

#include <Eigen/Core>

namespace ssl::motion {

// Keeps robot centres out of a circle around the ball — what the SSL rules
// ask during STOP: no robot closer than 0.5 m to the ball. A robot's body
// reaches its radius beyond its centre, so the centre must stay
//     radius() = distance + robot radius + margin
// from the ball (0.5 + 0.09 + 0.05 = 0.64 m by default).
//
// Three tools, all in the field frame (m, m/s):
//  - goal(): a goal inside the circle is moved radially out onto it; a goal
//    on the ball (within a few cm: tracking noise) goes out on the robot's side.
//  - steer(): the point to drive to this cycle. A robot inside the circle
//    drives straight (radially) out; a straight path that would cross the
//    circle is replaced by the way around it — tangent from the robot, arc,
//    tangent to the goal, the shorter side — represented by one waypoint on
//    the robot's tangent line, as far along that line as the whole way
//    around is long (so the go-to-point braking curve brakes for the real
//    remaining distance). Re-planned every cycle, the robot slides around
//    the circle.
//  - limitVelocity(): removes the part of a velocity that closes in on the
//    ball faster than the robot could stop at the circle (√(2·a·gap));
//    inside the circle every inward component is removed, moving out or
//    sideways stays allowed. Safety net for the AI and the limit for manual
//    drive.
//
// A robot within `tolerance` inside the circle counts as on it (vision noise
// must not make it flip between "escape" and "go around").
class BallKeepOut
{
public:
    struct Params
    {
        double distance_m = 0.5;    // SSL rules under STOP (RefereeState::kStopBallDistance_m)
        double robotRadius_m = RobotSpec::kSslRadius_m;
        double margin_m = 0.05;     // tracking error, latency, the firmware's overshoot
        double tolerance_m = 0.01;  // band inside the circle that counts as on it
    };

    BallKeepOut(const Eigen::Vector2d &ball_m, const Params &params);
    explicit BallKeepOut(const Eigen::Vector2d &ball_m) : BallKeepOut(ball_m, Params{}) {}

    const Eigen::Vector2d &ball() const { return m_ball; }
    double radius() const { return m_radius; }
    // What the rules ask, without the margin: distance + robot radius.
    double ruleRadius() const { return m_params.distance_m + m_params.robotRadius_m; }
    // Closer to the ball than radius() − tolerance.
    bool inside(const Eigen::Vector2d &point_m) const;

    // The goal moved out of the circle (unchanged when outside or on it).
    Eigen::Vector2d goal(const Eigen::Vector2d &goal_m, const Eigen::Vector2d &robot_m) const;
    // Where to drive now to reach goal(goal_m) without entering the circle.
    Eigen::Vector2d steer(const Eigen::Vector2d &robot_m, const Eigen::Vector2d &goal_m) const;
    // velocity_mps without what would carry the robot into the circle at
    // deceleration_mps2.
    Eigen::Vector2d limitVelocity(const Eigen::Vector2d &robot_m, const Eigen::Vector2d &velocity_mps,
                                  double deceleration_mps2) const;
    // Shortest distance from the ball to the segment a–b.
    double clearance(const Eigen::Vector2d &a_m, const Eigen::Vector2d &b_m) const;

private:
    // Unit vector from the ball towards p; `fallback` when p is on the ball.
    Eigen::Vector2d outward(const Eigen::Vector2d &p, const Eigen::Vector2d &fallback) const;

    Eigen::Vector2d m_ball;
    Params m_params;
    double m_radius;
};

} // namespace ssl::motion
