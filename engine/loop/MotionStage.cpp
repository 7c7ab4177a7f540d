#include "loop/MotionStage.h"

#include "core/Angle.h"

#include <algorithm>

namespace ssl::loop {

namespace {
// steer() returns the goal itself when the way is free; a waypoint round the
// ball is metres away from it, never within a micrometre.
constexpr double kSameGoal_m = 1e-6;
// Thesis mode: a goal closer than this to another robot's centre is on it
// (two bodies plus the collision guard's margin), and is moved out to it.
constexpr double kRobotGoalMargin_m = 0.05;
} // namespace

void MotionStage::retarget(RobotId robot)
{
    auto &m = m_robots[robot];
    m.stopSide.reset();
    m.heldHeading.reset();
    m.freeGoal.reset();
    m.controller.retarget();
    m_planned.reset(robot);
}

motion::TrajectoryLimits MotionStage::limitsFor(RobotId robot, const Input &in) const
{
    motion::TrajectoryLimits l = in.trajectoryLimits;
    if (in.robotLimits)
        if (const auto it = in.robotLimits->find(robot); it != in.robotLimits->end())
            l = it->second;
    return in.keepOut || in.world->mode == GameMode::Stopped ? l.forStop() : l;
}

bool MotionStage::moveOffRobots(const World &w, RobotId self, const Eigen::Vector2d &from, Eigen::Vector2d &goal,
                                std::optional<Eigen::Vector2d> &latched)
{
    const double keep = 2.0 * w.robotSpec.radius_m + kRobotGoalMargin_m;
    const auto onRobot = [&](const Eigen::Vector2d &p, double slack) {
        for (const auto &r : w.predicted.robots)
            if (r.robot != self && (p - r.position_m).norm() < keep - slack)
                return &r;
        return static_cast<const tracking::TrackedRobot *>(nullptr);
    };
    const tracking::TrackedRobot *other = onRobot(goal, 0.0);
    if (!other) {
        latched.reset();
        return false;
    }
    // The point chosen before stays while it is free (else the goal would
    // follow the robot round the other one, the guard pushing it sideways).
    if (latched && !onRobot(*latched, kRobotGoalMargin_m)) {
        goal = *latched;
        return true;
    }
    // Out on the side the robot comes from (or the goal's side, if it is on the other robot).
    const Eigen::Vector2d d = goal - other->position_m;
    const Eigen::Vector2d side = d.norm() > 1e-3 ? d : from - other->position_m;
    goal = other->position_m + (side.norm() > 1e-9 ? Eigen::Vector2d(side.normalized()) : Eigen::Vector2d(1.0, 0.0)) * keep;
    latched = goal;
    return true;
}

MotionCommand MotionStage::followPlan(RobotMotion &m, const SkillRequest &request, const tracking::TrackedRobot &state,
                                      const PlannedDrive::Result &result, const Input &in)
{
    MotionCommand out;
    out.robot = request.robot;
    out.target = result.goal;
    out.plan = result.status;
    out.goalBlocked = result.status.goalBlocked;
    const auto &plan = result.plan;
    const motion::TrajectoryLimits lim =
        request.maxSpeed_mps ? limitsFor(request.robot, in).capped(*request.maxSpeed_mps) : limitsFor(request.robot, in);
    const double dt = in.world->dt_s;
    const double distance = (result.goal.position_m - state.position_m).norm();
    // Near the goal go-to-point finishes (and holds: a neighbour's plan
    // grazing the last centimetres must not make an arrived robot restart),
    // unless the planner has to brake for something about to hit it.
    const bool near = distance < kFinalApproach_m;
    if (!plan.inputError && near && plan.state != motion::TrajectoryPlanner::State::Braking) {
        // Its tolerances and heading control, the planner's translation
        // limits (the heading settles on go-to-point's gentler ones: the
        // planner's 30 rad/s² makes it dither by ±2° at the Hall floor).
        motion::MotionLimits ml = in.limits;
        ml.maxSpeed_mps = lim.maxSpeed_mps;
        ml.maxAcceleration_mps2 = lim.maxAcceleration_mps2;
        ml.maxDeceleration_mps2 = std::min(lim.maxDeceleration_mps2, lim.maxAcceleration_mps2); // its curve needs a_dec ≤ a_max
        m.controller.setLimits(ml);
        const auto c = m.controller.step({state.position_m, state.orientation_rad},
                                         {result.goal.position_m, result.goal.orientation_rad}, dt);
        out.fieldVelocity_mps = c.fieldVelocity_mps;
        out.omega_radps = c.omega_radps;
        out.atTarget = c.arrived;
        out.arrived = c.arrived && !out.goalBlocked;
    } else {
        if (!near)
            m.controller.retarget(); // no arrival held from an earlier approach
        out.fieldVelocity_mps = plan.commandVelocity_mps;
        out.omega_radps = std::clamp(plan.commandOmega_radps, -lim.maxAngularSpeed_radps, lim.maxAngularSpeed_radps);
    }
    out.frameHeading_rad = state.orientation_rad + 0.5 * out.omega_radps * dt;
    return out;
}

void MotionStage::resetMotion(RobotId robot)
{
    m_robots[robot].controller.reset();
}

void MotionStage::resetAll()
{
    for (auto &[id, m] : m_robots)
        m.controller.reset();
}

MotionCommand MotionStage::driveTo(RobotMotion &m, const World &world, const SkillRequest &request, const tracking::TrackedRobot &state,
                                   const Pose &target, double dt_s, const motion::MotionLimits &limits,
                                   const motion::BallKeepOut *keepOut)
{
    m.controller.setLimits(limits);
    Pose goal = target;                       // where the robot ends up (out of the keep-out circle)
    Eigen::Vector2d via = target.position_m;  // where it drives this cycle (a waypoint round the circle)
    if (keepOut) {
        if (!m.stopSide)
            m.stopSide = state.position_m - keepOut->ball();
        goal.position_m = keepOut->goal(target.position_m, keepOut->ball() + *m.stopSide);
        via = keepOut->steer(state.position_m, goal.position_m);
    }
    Eigen::Vector2d free = goal.position_m;
    const bool blocked = moveOffRobots(world, request.robot, state.position_m, free, m.freeGoal);
    if (blocked && (via - goal.position_m).norm() < kSameGoal_m)
        via = free;
    goal.position_m = free;
    const auto c = m.controller.step({state.position_m, state.orientation_rad}, {via, target.orientation_rad}, dt_s);
    MotionCommand out;
    out.robot = request.robot;
    out.fieldVelocity_mps = c.fieldVelocity_mps;
    out.omega_radps = c.omega_radps;
    out.frameHeading_rad = state.orientation_rad + 0.5 * c.omega_radps * dt_s;
    const bool direct = (via - goal.position_m).norm() < kSameGoal_m;
    out.atTarget = c.arrived && direct;
    out.arrived = out.atTarget && !blocked;
    out.goalBlocked = blocked;
    out.target = goal;
    if (!direct)
        out.path = {via, goal.position_m};
    return out;
}

std::vector<MotionCommand> MotionStage::step(const Input &in)
{
    // Planned: every robot with a goal at once, in priority order against
    // each other's trajectories.
    std::vector<PlannedDrive::Result> plans;
    const auto planFor = [&](RobotId r) -> const PlannedDrive::Result * {
        for (const auto &p : plans)
            if (p.robot == r)
                return &p;
        return nullptr;
    };
    // Under STOP too: the ball's circle, swept along its predicted path, is
    // one more obstacle (PlannedDrive).
    if (in.mode == MotionMode::Planned) {
        PlannedDrive::Input pi;
        pi.world = in.world;
        pi.keepOut = in.keepOut;
        pi.goalieId = in.goalieId;
        pi.lookahead_s = in.lookahead_s;
        for (const SkillRequest &req : *in.requests) {
            const tracking::TrackedRobot *pr = in.world->predicted.robot(req.robot);
            if (!pr)
                continue;
            RobotMotion &m = m_robots[req.robot];
            // STOP: a goal inside the ball's circle goes out onto it on the
            // side the robot was on when STOP came (kept, so the goal does not
            // slide round the circle with the robot).
            const auto outOfCircle = [&](Eigen::Vector2d goal) {
                if (!in.keepOut)
                    return goal;
                if (!m.stopSide)
                    m.stopSide = pr->position_m - in.keepOut->ball();
                return in.keepOut->goal(goal, in.keepOut->ball() + *m.stopSide);
            };
            if (req.skill == SkillRequest::Skill::GoTo) {
                // No heading asked: keep the one it had when the goal was given.
                Pose target = req.target;
                if (!target.orientation_rad) {
                    if (!m.heldHeading)
                        m.heldHeading = pr->orientation_rad;
                    target.orientation_rad = m.heldHeading;
                }
                target.position_m = outOfCircle(target.position_m);
                motion::TrajectoryLimits l = limitsFor(req.robot, in);
                if (req.maxSpeed_mps)
                    l = l.capped(*req.maxSpeed_mps);
                pi.goals.push_back({req.robot, target, req.avoidBall, l, req.ballClearance_m, req.mayEnterDefenseAreas});
            } else {
                m.heldHeading.reset();
            }
            // An idle robot inside the circle, or where the rolling ball will
            // bring it, gets out of the way and stands (PlannedDrive moves a
            // goal inside an obstacle to the nearest free point).
            if (req.skill == SkillRequest::Skill::Idle && in.keepOut && in.keepOut->inside(pr->position_m))
                // Straight out, on the side it was on when STOP came.
                pi.goals.push_back({req.robot, Pose{outOfCircle(in.keepOut->ball()), std::nullopt}, false, limitsFor(req.robot, in)});
            else if (req.skill == SkillRequest::Skill::Idle && in.keepOut && m_planned.inStopBallPath(*in.keepOut, pr->position_m))
                pi.goals.push_back({req.robot, Pose{pr->position_m, std::nullopt}, false, limitsFor(req.robot, in)});
        }
        plans = m_planned.plan(pi);
    }

    std::vector<MotionCommand> out;
    out.reserve(in.requests->size());
    for (const SkillRequest &req : *in.requests) {
        RobotMotion &m = m_robots[req.robot];
        if (!in.keepOut)
            m.stopSide.reset();
        const tracking::TrackedRobot *pr = in.world->predicted.robot(req.robot);
        const PlannedDrive::Result *plan = planFor(req.robot);
        MotionCommand c;
        c.robot = req.robot;
        switch (req.skill) {
        case SkillRequest::Skill::Halt:
            c.halt = true;
            break;
        case SkillRequest::Skill::Manual: {
            // The operator's command, under the same limits as the AI.
            Eigen::Vector2d v = req.manualVelocity_mps;
            if (v.norm() > in.limits.maxSpeed_mps)
                v *= in.limits.maxSpeed_mps / v.norm();
            c.robotVelocity_mps = v;
            c.omega_radps = std::clamp(req.manualOmega_radps, -in.limits.maxAngularSpeed_radps,
                                       in.limits.maxAngularSpeed_radps);
            c.frameHeading_rad = pr ? pr->orientation_rad : 0.0;
            m.controller.reset();
            break;
        }
        case SkillRequest::Skill::Idle:
            if (plan) {
                c = followPlan(m, req, *pr, *plan, in); // STOP: out of the ball's circle, then stand
            } else if (in.keepOut && pr && in.keepOut->inside(pr->position_m)) {
                // STOP: an idle robot inside the circle drives out, then stands.
                c = driveTo(m, *in.world, req, *pr, Pose{pr->position_m, std::nullopt}, in.world->dt_s, in.limits, in.keepOut);
            } else {
                m.controller.reset();
                c.target = req.shownTarget;
            }
            break;
        case SkillRequest::Skill::GoTo:
            if (!pr) {
                m.controller.reset();
                c.target = req.target;
                break;
            }
            if (plan) {
                c = followPlan(m, req, *pr, *plan, in);
            } else {
                motion::MotionLimits l = in.limits; // go-to-point (and STOP): the skill's speed cap too
                if (req.maxSpeed_mps)
                    l.maxSpeed_mps = std::min(l.maxSpeed_mps, *req.maxSpeed_mps);
                c = driveTo(m, *in.world, req, *pr, req.target, in.world->dt_s, l, in.keepOut);
            }
            c.arrived = c.arrived && req.arrivalCounts;
            break;
        }
        if (!c.halt) {
            // The match AI's kicker and dribbler go to the robot as asked.
            c.kickSpeed_mps = req.kickSpeed_mps;
            c.chip = req.chip;
            c.dribbler_rpm = req.dribbler_rpm;
        }
        c.path.insert(c.path.end(), req.pathAhead.begin(), req.pathAhead.end());
        out.push_back(std::move(c));
    }
    return out;
}

void MotionStage::commit(const std::vector<MotionCommand> &sent)
{
    for (const MotionCommand &c : sent)
        if (c.fieldVelocity_mps)
            m_robots[c.robot].controller.setCommandedVelocity(*c.fieldVelocity_mps);
}

} // namespace ssl::loop
