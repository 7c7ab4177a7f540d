#pragma once

#include "ai/skills/GetBall.h"
#include "ai/skills/MatchView.h"
#include "ai/skills/RobotOrder.h"

namespace ssl::ai {

// Kick the ball straight or chip it (45°, the firmware's chip kicker) to a
// target at a chosen speed: get the ball facing the target, turn with it
// until aimed, then fire. The firmware fires once per arming, as soon as its
// capacitor is charged, so the kick is only asked for while the ball sits at
// the kicker and the robot is aimed (a kick in the air wastes ~1.4 s of charge).
class KickSkill
{
public:
    static constexpr double kAimTolerance_rad = 0.06;
    static constexpr double kMaxKick_mps = 6.0;  // SSL rules: at most 6.5 m/s
    static constexpr double kMinKick_mps = 1.0;
    // Fire only with the ball firmly on the front: touching (within this),
    // well inside the kicker's width, and moving with the robot (held by the
    // dribbler, not still rolling in or being driven at).
    static constexpr double kFireAlong_m = 0.012;
    static constexpr double kFireAcrossMargin_m = 0.01;
    static constexpr double kFireRelativeSpeed_mps = 0.3;

    // A shot at a narrow window fires only when aimed inside it: the
    // tolerance leaves the ball (and a margin) within half the window at the
    // goal line, between these bounds (below the lower one the robot's own
    // heading noise would keep it from ever firing).
    static constexpr double kMinAimTolerance_rad = 0.025;
    static constexpr double kWindowMargin_m = 0.02;

    // speed_mps: ball speed off the kicker (straight) or launch speed (chip).
    RobotOrder step(const MatchView &view, const tracking::TrackedRobot &me, const Eigen::Vector2d &target_m,
                    double speed_mps, bool chip, SkillKind label, double aimTolerance_rad = kAimTolerance_rad);
    // The fastest kick (straight, or the chip's launch speed) that leaves
    // the ball no faster than kMaxKick_mps in 3-D: the ball leaves with the
    // robot's velocity added to the kick (SSL rules measure the ball).
    static double speedLimit(const Eigen::Vector2d &robotVelocity_mps, double heading_rad, bool chip);
    // The aim tolerance for a window width_m wide, distance_m away.
    static double windowTolerance(double width_m, double distance_m);
    // The last step asked the firmware to fire.
    bool firing() const { return m_firing; }
    GetBall::Phase phase() const { return m_get.phase(); }
    void reset()
    {
        m_get.reset();
        m_firing = false;
    }

    // Launch speed of a 45° chip landing `distance_m` away (range = v²/g).
    static double chipSpeedFor(double distance_m);

private:
    GetBall m_get;
    bool m_firing = false;
};

} // namespace ssl::ai
