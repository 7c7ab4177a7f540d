#pragma once

#include "core/Team.h"
#include "loop/Intent.h"
#include "loop/PlanStatus.h"
#include "loop/World.h"
#include "motion/BallKeepOut.h"
#include "motion/ObstacleSet.h"
#include "motion/TrajectoryLimits.h"
#include "motion/TrajectoryPlanner.h"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace ssl::loop {

// The planned half of the skills → motion stage: every frame, every robot
// with a goal gets a time-optimal trajectory (motion::TrajectoryPlanner)
// checked against what it must keep clear of, built here from the World:
//  - the other team, predicted at constant velocity by the tracker, the
//    radius growing with the prediction's age (uncertainty);
//  - our robots planned earlier this frame, as their trajectories (priority
//    order: the goalie first, then by id), and ours without a goal (idle,
//    manual, halted) at their predicted velocity;
//  - the ball when the skill asks (avoidBall), the STOP circle;
//  - both defense areas with the rules' margin (our goalie may enter ours),
//    the goal walls and the field boundary plus run-off.
// A goal inside an obstacle is replaced by the nearest free point and
// reported as blocked, so a robot never circles a goal it cannot reach.
class PlannedDrive
{
public:
    struct Config
    {
        motion::TrajectoryPlanner::Config planner;
        double opponentRadius_m = RobotSpec::kSslRadius_m;
        double opponentUncertainty_mps = 0.1; // growth of an opponent's radius per second of prediction, at speed
        // The first opponentReach_s of the prediction: where an opponent can
        // be if it turns now at this acceleration (it may be blind to us).
        // Off: on the crowd crossing it gave more contacts, not fewer (more
        // robots find nothing free; bench_motion --reach-acceleration).
        double opponentReachAcceleration_mps2 = 0.0;
        double opponentReach_s = 0.3;
        // Our robots planned after this one are seen at their velocity, the
        // radius growing by this per second (they replan and may brake or turn).
        double teammateUncertainty_mps = 0.0;
        // … or, when set, by the plan they made last frame (still being
        // followed), the radius growing by teammateUncertainty_mps.
        bool teammatesByLastPlan = false;
        // Our robots planned earlier this frame: their trajectory's radius
        // grows by this per second (they follow their plans only so well).
        double plannedTeammateUncertainty_mps = 0.0;
        // Robots are kept this much farther per m/s of relative speed
        // (ObstacleSet::setRelativeSpeedMargin; 0: off).
        double relativeSpeedMargin_s = 0.0;
        // Each robot's margin grows by this share of how far it was from
        // its last plan (smoothed), up to maxTrackingMargin_m (0: off).
        double trackingMarginGain = 0.0;
        double maxTrackingMargin_m = 0.05;
        // Priority: 0 the goalie then by id; 1 the goalie, then the robot
        // with the least time to its target first.
        int priorityOrder = 0;
        // A robot within the safety margin of another (not touching) may not
        // get into touching it while it gets away (ObstacleSet::setContactMargin).
        bool contactMarginGuard = false;
        double ballAvoidRadius_m = 0.0215 + 0.05; // ball + margin, when a skill avoids it
        // STOP: besides the ball's circle, where it rolls within the
        // planner's horizon, slowing down at this (a carpet's rolling
        // friction), robot centres kept the rule's distance plus
        // stopBallPathMargin_m from it; the velocity is the tracked one
        // smoothed (this share of the new one per frame), the path counted
        // from this speed on.
        double ballRollingDeceleration_mps2 = 0.5;
        double stopBallPathMargin_m = 0.02;
        double ballVelocitySmoothing = 0.15;
        double stopBallPathMinSpeed_mps = 0.1;
        double defenseAreaMargin_m = 0.05;        // around our defense area (a defender touching the ball partly in it fouls) …
        // … around theirs while the game runs: only touching the ball with
        // the body partly inside fouls, so the body may come to the line (the
        // planner's safety margin off it): a ball resting 3 cm outside is taken …
        double theirDefenseAreaMargin_m = 0.0;
        // … and in STOP and free kicks not yet taken: the rules' 0.2 m and 2 cm
        // for tracking (b8: a robot standing at the edge overshot by 3 cm while
        // braking, 0.19 m from the area as the grace ended).
        double stopDefenseAreaMargin_m = 0.22;
        std::uint32_t seed = 1;                   // each robot's planner: seed + team·16 + id
        // The command's last check when nothing free was found (braking, or
        // evading on the least bad candidate): if speeding to the command and
        // holding it would run into a robot within 0.4 s (opponents where they
        // can be, opponentReach*), the command that keeps most clearance
        // instead — standing, or one of a few directions at a moderate speed.
        // Off by default: measured no better (bench_motion --command-check 1).
        bool commandCheck = false;
        // A robot that has had to brake (nothing free) for this many frames
        // in a row is planned before our others, so they go round it
        // (0: off, the default — measured no better: --stuck-frames 30).
        int stuckPriorityFrames = 0;
        // STOP: robots too close to the ball (inside its circle or on its way
        // as it rolls) are planned right after the goalie, the nearest
        // first, so the others see their ways out as trajectories and keep
        // clear of them (planned later, an escaper met teammates still
        // standing where it had to go and braked until STOP's grace ran out).
        bool escapersFirst = true;
    };
    struct Goal
    {
        RobotId robot;
        Pose target;
        bool avoidBall = false;
        motion::TrajectoryLimits limits;
        double ballClearance_m = 0.0; // avoidBall: robot centre to ball centre, at least (0: ballAvoidRadius_m)
        bool mayEnterDefenseAreas = false; // neither defense area is an obstacle (the ball placer)
    };
    struct Input
    {
        const World *world = nullptr;
        std::vector<Goal> goals;
        const motion::BallKeepOut *keepOut = nullptr; // STOP with the ball tracked
        std::optional<int> goalieId;                  // our goalie (may enter our defense area)
        double lookahead_s = 0.0;                     // the command is the plan's velocity this far ahead
    };
    struct Result
    {
        RobotId robot;
        motion::TrajectoryPlanner::Plan plan;
        PlanStatus status;
        Pose goal; // what was planned to (target, moved out of the STOP circle or out of an obstacle)
    };

    PlannedDrive() = default;
    explicit PlannedDrive(const Config &config) : m_config(config) {}
    const Config &config() const { return m_config; }

    // One frame. Robots of Input::goals only; results in the same order.
    std::vector<Result> plan(const Input &input);
    // STOP: the ball's keep-out circle (the obstacle's own size: robot
    // centres stay keepOut.radius() away) …
    motion::ObstacleSet::Circle stopBallObstacle(const motion::BallKeepOut &keepOut) const;
    // … and, while it rolls, the circle swept along its predicted path (last frame's velocity).
    std::optional<motion::ObstacleSet::Circle> stopBallPath(const motion::BallKeepOut &keepOut) const;
    // A robot centre at p is too close to that path.
    bool inStopBallPath(const motion::BallKeepOut &keepOut, const Eigen::Vector2d &p_m) const;
    // Forget last frame's detour (a new goal, a robot placed by hand).
    void reset(RobotId robot);
    void clear()
    {
        m_planners.clear();
        m_latches.clear();
        m_brakingFrames.clear();
        m_lastPlans.clear();
        m_trackingError_m.clear();
    }

    // The nearest point to `goal` (within maxSearch_m) a robot of `radius`
    // can stand on at time t: `goal` itself when it is free.
    static std::optional<Eigen::Vector2d> nearestFree(const motion::ObstacleSet &obstacles, const Eigen::Vector2d &goal_m,
                                                      const Eigen::Vector2d &from_m, double t_s, double radius_m);
    static constexpr double kSearchStep_m = 0.04;
    static constexpr double kMaxSearch_m = 1.0;
    static constexpr double kFullUncertaintySpeed_mps = 1.0; // opponents this fast get the whole growth
    static constexpr double kLatchSameGoal_m = 0.02; // a goal moved less than this is the same goal
    // A free point found has this clearance (beyond the collision guard's
    // separation, which would otherwise slide the robot round the obstacle);
    // it stays chosen down to −this.
    static constexpr double kFreeMargin_m = 0.04;
    static constexpr double kCircleTolerance_m = 0.01; // BallKeepOut's band on its circle
    static constexpr double kLastPlanFresh_s = 0.2;     // a plan older than this is not followed any more
    static constexpr double kTrackingSmoothing = 0.2;   // share of the new tracking error per frame
    static constexpr double kShrinkSlack_m = 0.005;     // shrunkTheirAreaMargin leaves the robot this far clear

private:
    motion::TrajectoryPlanner &plannerFor(RobotId robot);
    // theirAreaMargin_m: their area's margin instead of defenseAreaMargin(w).
    motion::ObstacleSet baseObstacles(const Input &in, bool goalie, bool inOwnArea = false, bool inTheirArea = false,
                                      std::optional<double> theirAreaMargin_m = std::nullopt) const;
    double defenseAreaMargin(const World &w) const;
    // p inside the defense area at goalSign's end, grown by the obstacle's margin and our radius.
    bool inDefenseArea(const World &w, const Eigen::Vector2d &p, double goalSign) const;
    // A robot at p inside their area's margin but with its body still
    // outside the area (STOP's 0.2 m band): the margin that just clears it
    // (it may not go deeper while it gets out). Unset otherwise.
    std::optional<double> shrunkTheirAreaMargin(const World &w, const Eigen::Vector2d &p) const;
    // Config::commandCheck on a plan that is not free (see there).
    void checkCommand(motion::TrajectoryPlanner::Plan &plan, const motion::ObstacleSet &obstacles,
                      const tracking::TrackedRobot &me, const motion::TrajectoryLimits &limits) const;

    Config m_config;
    std::map<RobotId, motion::TrajectoryPlanner> m_planners;
    struct Latch
    {
        Eigen::Vector2d goal = Eigen::Vector2d::Zero(); // the blocked goal …
        std::optional<Eigen::Vector2d> free;            // … and the free point chosen for it
    };
    std::map<RobotId, Latch> m_latches;
    std::map<RobotId, int> m_brakingFrames; // frames in a row planned Braking
    struct LastPlan
    {
        double time_s = 0.0; // the world's time it was planned at
        motion::PlannedTrajectory trajectory;
    };
    std::map<RobotId, LastPlan> m_lastPlans;         // every robot's plan of the last frame
    std::map<RobotId, double> m_trackingError_m;     // smoothed |position − last plan's|
    Eigen::Vector2d m_ballVelocity_mps = Eigen::Vector2d::Zero(); // smoothed
    // A free kick not yet taken (the rules' 0.2 m from the opponents' area
    // holds until the ball moves): its command counter and where the ball was.
    static constexpr double kFreeKickTaken_m = 0.05;
    std::optional<std::uint32_t> m_freeKickCounter;
    Eigen::Vector2d m_freeKickBall_m = Eigen::Vector2d::Zero();
    bool m_freeKickPending = false;
    void followFreeKick(const World &w);
};

} // namespace ssl::loop
