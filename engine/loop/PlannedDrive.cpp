#include "loop/PlannedDrive.h"

#include "core/Angle.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace ssl::loop {

namespace {
constexpr int kSearchAngles = 16;

double elapsedUs(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - since).count();
}

// The command check: how far ahead, at which spacing, and the commands it
// may choose from instead (directions round the robot at these speeds).
constexpr double kCheckAhead_s = 0.4;
constexpr double kCheckStep_s = 0.025;
constexpr int kCheckDirections = 8;
constexpr std::array<double, 2> kCheckSpeeds_mps{0.6, 1.2};
constexpr double kCheckNear_m = 1.5; // robots farther than this cannot matter within kCheckAhead_s

// The robots' clearance along "from (p, v) the velocity goes to u at a, then
// stays", worst over kCheckAhead_s; a robot it starts in counts from how
// deep it is then.
double worstClearance(const motion::ObstacleSet &o, const std::vector<std::pair<motion::ObstacleSet::Kind, int>> &near,
                      const Eigen::Vector2d &p, const Eigen::Vector2d &v, const Eigen::Vector2d &u, double a, double radius)
{
    const Eigen::Vector2d dv = u - v;
    const double tRamp = a > 0.0 ? dv.norm() / a : 0.0;
    const Eigen::Vector2d acc = tRamp > 0.0 ? Eigen::Vector2d(dv / tRamp) : Eigen::Vector2d::Zero();
    double worst = std::numeric_limits<double>::infinity();
    for (const auto &[kind, index] : near) {
        const double start = std::min(0.0, o.clearance(kind, index, p, 0.0, radius));
        for (double t = kCheckStep_s; t <= kCheckAhead_s + 1e-9; t += kCheckStep_s) {
            const double tr = std::min(t, tRamp);
            const Eigen::Vector2d q = p + v * t + 0.5 * acc * tr * tr + acc * tr * (t - tr);
            worst = std::min(worst, o.clearance(kind, index, q, t, radius) - start);
        }
    }
    return worst;
}

void describe(const motion::ObstacleSet &o, double t, PlanStatus &s)
{
    s.circles.clear();
    s.rectangles.clear();
    for (const auto &c : o.movingCircles())
        s.circles.push_back({c.position_m + c.velocity_mps * t, c.radius_m});
    for (const auto &c : o.trajectories())
        s.circles.push_back({c.trajectory.position(t), c.radius_m});
    for (const auto &c : o.circles()) {
        s.circles.push_back({c.center_m, c.radius_m});
        if (c.to_m) // a swept circle: where it ends too
            s.circles.push_back({*c.to_m, c.radius_m});
    }
    for (const auto &r : o.rectangles())
        s.rectangles.push_back({r.min_m, r.max_m});
}
} // namespace

motion::TrajectoryPlanner &PlannedDrive::plannerFor(RobotId robot)
{
    auto it = m_planners.find(robot);
    if (it == m_planners.end()) {
        const auto seed = m_config.seed + static_cast<std::uint32_t>(robot.team == Team::Yellow ? 16 : 0) +
                          static_cast<std::uint32_t>(robot.id);
        it = m_planners.emplace(robot, motion::TrajectoryPlanner(seed, m_config.planner)).first;
    }
    return it->second;
}

void PlannedDrive::reset(RobotId robot)
{
    m_latches.erase(robot);
    m_brakingFrames.erase(robot);
    m_lastPlans.erase(robot);
    m_trackingError_m.erase(robot);
    auto it = m_planners.find(robot);
    if (it != m_planners.end()) {
        const auto seed = m_config.seed + static_cast<std::uint32_t>(robot.team == Team::Yellow ? 16 : 0) +
                          static_cast<std::uint32_t>(robot.id);
        it->second.reset(seed);
    }
}

std::optional<Eigen::Vector2d> PlannedDrive::nearestFree(const motion::ObstacleSet &o, const Eigen::Vector2d &goal,
                                                         const Eigen::Vector2d &from, double t, double radius)
{
    if (o.clearance(goal, t, radius) >= 0.0)
        return goal;
    // Found points keep a margin, so vision noise on the obstacle does not
    // make them blocked again on the next frame.
    // Rings around the goal, the first angle towards the robot: the nearest
    // free ring, and on it the point closest to the robot.
    const Eigen::Vector2d toRobot = from - goal;
    const double a0 = toRobot.norm() > 1e-9 ? std::atan2(toRobot.y(), toRobot.x()) : 0.0;
    for (double r = kSearchStep_m; r <= kMaxSearch_m + 1e-9; r += kSearchStep_m) {
        std::optional<Eigen::Vector2d> best;
        double bestDistance = 0.0;
        for (int k = 0; k < kSearchAngles; ++k) {
            const double a = a0 + 2.0 * kPi * k / kSearchAngles;
            const Eigen::Vector2d p = goal + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (o.clearance(p, t, radius) < kFreeMargin_m)
                continue;
            const double d = (p - from).norm();
            if (!best || d < bestDistance) {
                best = p;
                bestDistance = d;
            }
        }
        if (best)
            return best;
    }
    return std::nullopt;
}

double PlannedDrive::defenseAreaMargin(const World &w) const
{
    // Theirs: the rules' 0.2 m holds in STOP and free kicks until the ball
    // is in play; while running, touching the ball partly inside is the foul.
    return w.mode == GameMode::Stopped || m_freeKickPending ? m_config.stopDefenseAreaMargin_m
                                                            : m_config.theirDefenseAreaMargin_m;
}

void PlannedDrive::followFreeKick(const World &w)
{
    using Command = net::RefereeState::Command;
    const auto c = w.referee ? w.referee->command : Command::Halt;
    const bool freeKick = c == Command::DirectFreeBlue || c == Command::DirectFreeYellow ||
                          c == Command::IndirectFreeBlue || c == Command::IndirectFreeYellow;
    if (!freeKick || !w.tracked.ball) {
        m_freeKickCounter.reset();
        m_freeKickPending = false;
        return;
    }
    const Eigen::Vector2d ball = w.tracked.ball->position_m;
    if (m_freeKickCounter != w.referee->commandCounter) {
        m_freeKickCounter = w.referee->commandCounter;
        m_freeKickBall_m = ball;
        m_freeKickPending = true;
    } else if ((ball - m_freeKickBall_m).norm() > kFreeKickTaken_m) {
        m_freeKickPending = false; // taken: running play from here on
    }
}

bool PlannedDrive::inDefenseArea(const World &w, const Eigen::Vector2d &p, double goalSign) const
{
    const FieldGeometry &f = w.field;
    const double m = (goalSign == w.ourGoalSign() ? m_config.defenseAreaMargin_m : defenseAreaMargin(w)) +
                     m_config.planner.robotRadius_m;
    const double x = goalSign * p.x();
    return x > f.halfLength() - f.defenseAreaDepth_m - m && x < f.halfLength() + m &&
           std::abs(p.y()) < 0.5 * f.defenseAreaWidth_m + m;
}

std::optional<double> PlannedDrive::shrunkTheirAreaMargin(const World &w, const Eigen::Vector2d &p) const
{
    const double goalSign = -w.ourGoalSign();
    if (!inDefenseArea(w, p, goalSign))
        return std::nullopt;
    // Per axis, the centre's distance to the area (the obstacle is the area
    // grown by the margin as a box: the robot clears it when one axis does).
    const FieldGeometry &f = w.field;
    const double x = goalSign * p.x(), line = f.halfLength();
    const double dx = std::max({line - f.defenseAreaDepth_m - x, 0.0, x - line});
    const double dy = std::max(std::abs(p.y()) - 0.5 * f.defenseAreaWidth_m, 0.0);
    const double m = std::max(dx, dy) - m_config.planner.robotRadius_m - m_config.planner.safetyMargin_m - kShrinkSlack_m;
    if (m <= 0.0)
        return std::nullopt; // the body is at the area: it drives out across it
    return m;
}

motion::ObstacleSet PlannedDrive::baseObstacles(const Input &in, bool goalie, bool inOwnArea, bool inTheirArea,
                                                std::optional<double> theirAreaMargin_m) const
{
    const World &w = *in.world;
    motion::ObstacleSet o;
    motion::ObstacleSet::FieldOptions fo;
    // A robot inside a defense area it must keep out of (our goalie in the
    // other goal after half time, a robot pushed in) drives out across it:
    // leaving it by the nearest edge is what the rule wants, but from the
    // goal mouth that edge is the goal line, so the area is not an obstacle
    // until the robot is out.
    fo.ownDefenseArea = !goalie && !inOwnArea;
    fo.opponentDefenseArea = !inTheirArea;
    fo.ownGoalSign = w.ourGoalSign();
    fo.defenseAreaMargin_m = theirAreaMargin_m.value_or(defenseAreaMargin(w));
    // The rules' 0.2 m in STOP is from the opponents' area; ours only must
    // not be entered (a robot escaping the ball beside it may pass close).
    fo.ownDefenseAreaMargin_m = m_config.defenseAreaMargin_m;
    // The walls without the safety margin (the boundary sits that much
    // beyond them): a ball resting at the wall is fetched with the robot's
    // body a few mm off it, which the margin would forbid.
    fo.runOff_m = w.field.boundaryWidth_m + m_config.planner.safetyMargin_m;
    o.addField(w.field, fo);
    o.setRelativeSpeedMargin(m_config.relativeSpeedMargin_s);
    if (m_config.contactMarginGuard)
        o.setContactMargin(m_config.planner.safetyMargin_m);
    // The prediction's uncertainty grows with the opponent's speed: one
    // standing still stays where it is, one running may turn.
    for (const auto &r : w.predicted.robots)
        if (!w.isOurs(r.robot))
            o.addMovingCircle({r.position_m, r.velocity_mps, m_config.opponentRadius_m,
                               m_config.opponentUncertainty_mps * std::min(1.0, r.velocity_mps.norm() / kFullUncertaintySpeed_mps),
                               m_config.opponentReachAcceleration_mps2, m_config.opponentReach_s});
    if (in.keepOut) {
        o.addCircle(stopBallObstacle(*in.keepOut));
        if (const auto path = stopBallPath(*in.keepOut))
            o.addCircle(*path);
    }
    return o;
}

void PlannedDrive::checkCommand(motion::TrajectoryPlanner::Plan &plan, const motion::ObstacleSet &o,
                                const tracking::TrackedRobot &me, const motion::TrajectoryLimits &limits) const
{
    // A free plan was checked against the same obstacles over the horizon:
    // nothing to add. Braking (nothing was free) or evading: the command
    // the planner chose may still run into someone within a few frames.
    if (plan.state == motion::TrajectoryPlanner::State::Direct)
        return;
    const double radius = m_config.planner.robotRadius_m + m_config.planner.safetyMargin_m;
    if (plan.state == motion::TrajectoryPlanner::State::Detour &&
        !o.firstCollision(plan.trajectory, radius, m_config.planner.horizon_s, m_config.planner.timeStep_s))
        return;
    std::vector<std::pair<motion::ObstacleSet::Kind, int>> near;
    for (int i = 0; i < static_cast<int>(o.movingCircles().size()); ++i)
        if ((o.movingCircles()[static_cast<size_t>(i)].position_m - me.position_m).norm() < kCheckNear_m)
            near.push_back({motion::ObstacleSet::Kind::MovingCircle, i});
    for (int i = 0; i < static_cast<int>(o.trajectories().size()); ++i)
        if ((o.trajectories()[static_cast<size_t>(i)].trajectory.position(0.0) - me.position_m).norm() < kCheckNear_m)
            near.push_back({motion::ObstacleSet::Kind::Trajectory, i});
    if (near.empty())
        return;
    const double a = limits.maxAcceleration_mps2;
    const Eigen::Vector2d planned = plan.commandVelocity_mps;
    const double plannedWorst = worstClearance(o, near, me.position_m, me.velocity_mps, planned, a, radius);
    if (plannedWorst >= 0.0)
        return;
    // The command that keeps the most clearance (the nearest to the plan's
    // among equals): standing, or a few directions at a moderate speed,
    // never faster than the limits.
    Eigen::Vector2d best = planned;
    double bestWorst = plannedWorst;
    const auto consider = [&](const Eigen::Vector2d &u) {
        if (u.norm() > limits.maxSpeed_mps + 1e-9 || (limits.maxSpeed_mps <= 0.0 && !u.isZero()))
            return;
        const double w = worstClearance(o, near, me.position_m, me.velocity_mps, u, a, radius);
        if (w > bestWorst + 1e-6 || (w > bestWorst - 1e-6 && (u - planned).norm() < (best - planned).norm())) {
            best = u;
            bestWorst = w;
        }
    };
    consider(Eigen::Vector2d::Zero());
    for (const double speed : kCheckSpeeds_mps)
        for (int k = 0; k < kCheckDirections; ++k) {
            const double angle = 2.0 * kPi * k / kCheckDirections;
            consider(std::min(speed, limits.maxSpeed_mps) * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
        }
    plan.commandVelocity_mps = best;
}

motion::ObstacleSet::Circle PlannedDrive::stopBallObstacle(const motion::BallKeepOut &keepOut) const
{
    // The circle keeps robot centres keepOut.radius() from the ball; the
    // planner adds its own radius and margin to every obstacle.
    // A goal BallKeepOut::goal() put on the circle stays free (its tolerance band).
    const double own = m_config.planner.robotRadius_m + m_config.planner.safetyMargin_m;
    return {keepOut.ball(), std::max(0.0, keepOut.radius() - own - kCircleTolerance_m), std::nullopt};
}

std::optional<motion::ObstacleSet::Circle> PlannedDrive::stopBallPath(const motion::BallKeepOut &keepOut) const
{
    // A rolling ball (the smoothed velocity: a still ball's tracked one
    // jitters by a few dm/s): everywhere it will be within the horizon, so a
    // robot in front of it gets out of its way before it comes. Robot
    // centres keep the rule's distance plus stopBallPathMargin_m from it.
    const double speed = m_ballVelocity_mps.norm(), a = m_config.ballRollingDeceleration_mps2;
    if (speed < m_config.stopBallPathMinSpeed_mps || a <= 0.0)
        return std::nullopt;
    const double t = std::min(m_config.planner.horizon_s, speed / a);
    const double own = m_config.planner.robotRadius_m + m_config.planner.safetyMargin_m;
    return motion::ObstacleSet::Circle{keepOut.ball(), std::max(0.0, keepOut.ruleRadius() + m_config.stopBallPathMargin_m - own),
                                       keepOut.ball() + m_ballVelocity_mps / speed * (speed * t - 0.5 * a * t * t)};
}

bool PlannedDrive::inStopBallPath(const motion::BallKeepOut &keepOut, const Eigen::Vector2d &p) const
{
    const double own = m_config.planner.robotRadius_m + m_config.planner.safetyMargin_m;
    const auto path = stopBallPath(keepOut);
    return path && path->centerDistance(p) < path->radius_m + own;
}

std::vector<PlannedDrive::Result> PlannedDrive::plan(const Input &in)
{
    const World &w = *in.world;
    followFreeKick(w);
    std::vector<Result> results(in.goals.size());
    // The ball's velocity smoothed over frames (for its path under STOP).
    const Eigen::Vector2d ballVelocity = w.predicted.ball ? w.predicted.ball->velocity_mps : Eigen::Vector2d::Zero();
    m_ballVelocity_mps += m_config.ballVelocitySmoothing * (ballVelocity - m_ballVelocity_mps);
    // Priority: the goalie first, then by id (deterministic).
    std::vector<size_t> order(in.goals.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    const auto isGoalie = [&](const Goal &g) { return in.goalieId && g.robot.id == *in.goalieId; };
    // A robot that has found nothing free for a while goes next: the others
    // see its way out as a trajectory and keep clear of it, instead of all
    // waiting for each other.
    const auto isStuck = [&](const Goal &g) {
        const auto it = m_brakingFrames.find(g.robot);
        return m_config.stuckPriorityFrames > 0 && it != m_brakingFrames.end() && it->second >= m_config.stuckPriorityFrames;
    };
    // How far inside STOP's circle (or the rolling ball's way) a robot is
    // (0: not inside).
    const auto escapeDepth = [&](const Goal &g) {
        const auto *r = w.predicted.robot(g.robot);
        if (!m_config.escapersFirst || !in.keepOut || !r)
            return 0.0;
        if (!in.keepOut->inside(r->position_m) && !inStopBallPath(*in.keepOut, r->position_m))
            return 0.0;
        return std::max(1e-9, in.keepOut->radius() - (r->position_m - in.keepOut->ball()).norm());
    };
    std::vector<double> depth(in.goals.size());
    for (size_t i = 0; i < depth.size(); ++i)
        depth[i] = escapeDepth(in.goals[i]);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        const Goal &ga = in.goals[a], &gb = in.goals[b];
        if (isGoalie(ga) != isGoalie(gb))
            return isGoalie(ga);
        if ((depth[a] > 0.0) != (depth[b] > 0.0))
            return depth[a] > 0.0;
        if (depth[a] != depth[b])
            return depth[a] > depth[b];
        if (isStuck(ga) != isStuck(gb))
            return isStuck(ga);
        if (m_config.priorityOrder == 1) {
            // The robot nearest its target first (it will be out of the way soonest).
            const auto *ra = w.predicted.robot(ga.robot), *rb = w.predicted.robot(gb.robot);
            const double da = ra ? (ga.target.position_m - ra->position_m).norm() : 0.0;
            const double db = rb ? (gb.target.position_m - rb->position_m).norm() : 0.0;
            if (da != db)
                return da < db;
        }
        return ga.robot.id < gb.robot.id;
    });

    std::optional<motion::ObstacleSet> fieldPlayers, goalieSet;
    std::vector<const Result *> planned;
    const double radius = m_config.planner.robotRadius_m + m_config.planner.safetyMargin_m;
    for (const size_t index : order) {
        const auto start = std::chrono::steady_clock::now();
        const Goal &g = in.goals[index];
        Result &res = results[index];
        res.robot = g.robot;
        res.goal = g.target;
        const tracking::TrackedRobot *me = w.predicted.robot(g.robot);
        if (!me)
            continue; // MotionStage does not ask for untracked robots

        const bool goalie = isGoalie(g);
        // (A robot allowed in both is planned as one already inside both.)
        const bool inOwnArea = g.mayEnterDefenseAreas || (!goalie && inDefenseArea(w, me->position_m, w.ourGoalSign()));
        // In STOP's band round their area but not at it: the area stays an
        // obstacle, shrunk to clear the robot (it used to be dropped, and a
        // robot pushed into the band on a detour then drove into the area).
        const std::optional<double> shrunk =
            g.mayEnterDefenseAreas ? std::nullopt : shrunkTheirAreaMargin(w, me->position_m);
        const bool inTheirArea =
            g.mayEnterDefenseAreas || (!shrunk && inDefenseArea(w, me->position_m, -w.ourGoalSign()));
        std::optional<motion::ObstacleSet> inArea;
        std::optional<motion::ObstacleSet> &base =
            inOwnArea || inTheirArea || shrunk ? inArea : goalie ? goalieSet : fieldPlayers;
        if (!base)
            base = baseObstacles(in, goalie, inOwnArea, inTheirArea, shrunk);
        motion::ObstacleSet o = *base;
        if (g.avoidBall && w.predicted.ball)
            o.addCircle({w.predicted.ball->position_m, std::max(m_config.ballAvoidRadius_m, g.ballClearance_m - radius), std::nullopt});
        motion::TrajectoryPlanner::Request rq;
        rq.position_m = me->position_m;
        rq.velocity_mps = me->velocity_mps;
        rq.orientation_rad = me->orientation_rad;
        rq.angularVelocity_radps = me->angularVelocity_radps;
        rq.goalOrientation_rad = g.target.orientation_rad;
        rq.limits = g.limits;
        rq.latency_s = in.lookahead_s;
        // How far the robot is from where its last plan put it now (smoothed):
        // a robot that follows its plans badly keeps more room.
        if (m_config.trackingMarginGain > 0.0) {
            double &err = m_trackingError_m[g.robot];
            const auto last = m_lastPlans.find(g.robot);
            const double age = last != m_lastPlans.end() ? w.predicted.time_s - last->second.time_s : -1.0;
            if (age >= 0.0 && age < kLastPlanFresh_s)
                err += kTrackingSmoothing * ((me->position_m - last->second.trajectory.position(age)).norm() - err);
            rq.extraMargin_m = std::min(m_config.maxTrackingMargin_m, m_config.trackingMarginGain * err);
        }
        Eigen::Vector2d goal = g.target.position_m;
        if (in.keepOut)
            goal = in.keepOut->goal(goal, me->position_m);
        // Is the goal free now of the field, the ball and the opponents?
        // (Where they are now: one passing over the goal is the planner's
        // business, one standing on it is not.)
        // The free point found last frame for the same goal is kept while it
        // stays free, so the robot does not wander round the obstacle.
        bool blocked = false;
        Latch &latch = m_latches[g.robot];
        if (o.clearance(goal, 0.0, radius) < 0.0) {
            blocked = true;
            if (latch.free && (latch.goal - goal).norm() < kLatchSameGoal_m &&
                o.clearance(*latch.free, 0.0, radius) >= -kFreeMargin_m)
                goal = *latch.free;
            else if (const auto free = nearestFree(o, goal, me->position_m, 0.0, radius))
                latch = {goal, free}, goal = *free;
            else
                latch = {goal, std::nullopt}, goal = me->position_m; // nowhere near is free: stay (and brake) where it is
        } else {
            latch = {};
        }
        rq.goal_m = goal;
        // Our other robots come last: a goal next to a teammate is not
        // blocked (it will move, or it is a formation neighbour), only a path
        // through one is.
        for (const auto &r : w.predicted.robots) {
            if (!w.isOurs(r.robot) || r.robot == g.robot)
                continue;
            const auto earlier = std::find_if(planned.begin(), planned.end(),
                                              [&](const Result *p) { return p->robot == r.robot; });
            const auto last = m_lastPlans.find(r.robot);
            const double age = last != m_lastPlans.end() ? w.predicted.time_s - last->second.time_s : -1.0;
            if (earlier != planned.end())
                o.addTrajectory({(*earlier)->plan.trajectory, m_config.opponentRadius_m,
                                 m_config.plannedTeammateUncertainty_mps, 0.0});
            else if (m_config.teammatesByLastPlan && age >= 0.0 && age < kLastPlanFresh_s)
                o.addTrajectory({last->second.trajectory, m_config.opponentRadius_m, m_config.teammateUncertainty_mps, age});
            else
                o.addMovingCircle({r.position_m, r.velocity_mps, m_config.opponentRadius_m,
                                   m_config.teammateUncertainty_mps, 0.0, 0.0});
        }

        res.goal.position_m = goal;

        res.plan = plannerFor(g.robot).plan(rq, o);
        if (m_config.commandCheck && !res.plan.inputError)
            checkCommand(res.plan, o, *me, rq.limits);
        int &braking = m_brakingFrames[g.robot];
        braking = res.plan.state == motion::TrajectoryPlanner::State::Braking ? braking + 1 : 0;
        PlanStatus &s = res.status;
        s.state = res.plan.state;
        s.timeToTarget_s = res.plan.timeToTarget_s;
        s.goalBlocked = blocked;
        s.goal_m = goal;
        s.subDestination_m = res.plan.subDestination_m;
        const double end = std::min(res.plan.trajectory.totalTime(), PlanStatus::kSample_s * PlanStatus::kMaxSamples);
        for (double t = 0.0; t < end; t += PlanStatus::kSample_s)
            s.trajectory_m.push_back(res.plan.trajectory.position(t));
        s.trajectory_m.push_back(res.plan.trajectory.position(end));
        describe(o, 0.0, s);
        planned.push_back(&res);
        m_lastPlans[g.robot] = {w.predicted.time_s, res.plan.trajectory};
        s.planTime_us = elapsedUs(start);
    }
    return results;
}

} // namespace ssl::loop
