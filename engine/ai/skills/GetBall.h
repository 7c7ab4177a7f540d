#pragma once

#include "ai/skills/MatchView.h"
#include "ai/skills/RobotOrder.h"
#include "motion/FieldBoundaryGuard.h"

namespace ssl::ai {

// Get a (resting or slow) ball onto the dribbler, facing `direction`:
// drive round the ball to the point behind it (the ball an obstacle), then
// straight in, slowly, with the dribbler on. One per robot (it remembers
// its phase, with hysteresis so noise does not toggle it).
class GetBall
{
public:
    enum class Phase { Approach, Capture, Holding };
    static constexpr double kApproachGap_m = 0.13;   // behind point: contact + this
    static constexpr double kCaptureSpeed_mps = 0.8;
    static constexpr double kAlignEnter_m = 0.05, kAlignLeave_m = 0.09;       // lateral / position error
    static constexpr double kHeadingEnter_rad = 0.2, kHeadingLeave_rad = 0.5;
    // Held once the ball is this close to touching the front (the dribbler
    // grips within ~1 cm: a ball pressed into the wall does not roll on to
    // it, so 3 cm was not enough; 8 mm was too strict for a ball pushed
    // ahead, a penalty kicker never held it), and kept up to this far off.
    static constexpr double kCaptureTolerance_m = 0.015, kHoldTolerance_m = 0.05;
    // The robot's body keeps this from a defense area it may not enter: the
    // planner's margin round the areas (0.05 m) plus its safety margin and a
    // little — a behind point the planner refuses is a robot waiting forever.
    static constexpr double kAreaBodyClearance_m = 0.08;
    // Theirs while the game runs: the planner lets the body come to its line
    // (PlannedDrive's theirDefenseAreaMargin_m 0), less its safety margin and a little.
    static constexpr double kTheirAreaBodyClearance_m = 0.03;
    // A ball this close to their area (or in it) cannot be held from outside it.
    static double theirAreaUnreachable_m(const RobotSpec &robot);
    // From the goal's walls (the planner keeps 0.02 m): a ball resting against
    // a post's front face is held straight on with the body 0.0245 m from it.
    static constexpr double kGoalBodyClearance_m = 0.022;
    static constexpr double kPostBackStep_m = 0.005; // capture target pulled back off a goal wall …
    static constexpr int kPostBackSteps = 6;         // … by at most 3 cm
    static constexpr double kGoalLineClearance_m = 0.005; // … and from the goal line in its mouth
    // A ball inside a goal (after a slow goal: the foam stops it) is fetched
    // from inside: the placer's body may then enter that goal, this clear of
    // its inner walls. Held at the back wall the body is 0.026 m off it, and
    // the tracked ball wanders ±5 mm: more would refuse that ball.
    static constexpr double kInGoalClearance_m = 0.01;
    static constexpr double kInGoalTargetClearance_m = 0.022; // capture target: the planner's 0.02 m and a little
    // … and from the wall (the safety stage's boundary guard lets the body
    // come up to 0.015 m of it): a ball resting at the wall is held with the
    // robot's centre 0.116 m out straight on, so within ~30° of straight on.
    static constexpr double kWallClearance_m = motion::FieldBoundaryGuard::kDefaultMargin_m + 0.003;
    static constexpr double kBallAtWall_m = 0.03; // ball surface to wall: taken straight on below this

    // direction: unit, where the robot should face with the ball (ball → aim).
    RobotOrder step(const MatchView &view, const tracking::TrackedRobot &me, const Eigen::Vector2d &ball_m,
                    Eigen::Vector2d direction);
    Phase phase() const { return m_phase; }
    void reset() { m_phase = Phase::Approach; }

    // A direction the robot can come from: `wanted` unless the robot's body,
    // behind the ball or holding it, would be beyond the wall or touch a
    // defense area it may not enter (our goalie: ours; the ball placer:
    // neither, the rules allow both during placement); then the nearest
    // direction that works.
    // kept: the direction chosen last frame, kept while it still works (to
    // kKeepSlack_m): at a wall two ways round can both be just feasible, and
    // the tracked ball's few mm of noise would switch between them every
    // frame, the robot never settling behind the ball.
    static Eigen::Vector2d feasibleDirection(const MatchView &view, const Eigen::Vector2d &ball_m,
                                             const Eigen::Vector2d &wanted, bool goalie, bool placer = false,
                                             const std::optional<Eigen::Vector2d> &kept = std::nullopt);
    static constexpr double kKeepSlack_m = 0.01;
    // How far the body at p is inside the goal the ball lies in, clear of its
    // inner walls by kInGoalClearance_m (< 0: beyond one); nullopt when the
    // ball is not inside a goal or p is not behind that goal's line.
    static std::optional<double> inGoalRoom(const MatchView &view, const Eigen::Vector2d &ball_m, const Eigen::Vector2d &p);

private:
    Phase m_phase = Phase::Approach;
};

} // namespace ssl::ai
