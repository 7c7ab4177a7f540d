#include "loop/MotionStage.h"

#include "core/Angle.h"

#include <algorithm>

namespace ssl::loop {

namespace {
// steer() returns the goal itself when the way is free; a waypoint round the
// ball is metres away from it, never within a micrometre.
constexpr double kSameGoal_m = 1e-6;
} // namespace

void MotionStage::retarget(RobotId robot)
{
    auto &m = m_robots[robot];
    m.stopSide.reset();
    m.controller.retarget();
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

MotionCommand MotionStage::driveTo(RobotMotion &m, const SkillRequest &request, const tracking::TrackedRobot &state,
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
    const auto c = m.controller.step({state.position_m, state.orientation_rad}, {via, target.orientation_rad}, dt_s);
    MotionCommand out;
    out.robot = request.robot;
    out.fieldVelocity_mps = c.fieldVelocity_mps;
    out.omega_radps = c.omega_radps;
    out.frameHeading_rad = state.orientation_rad + 0.5 * c.omega_radps * dt_s;
    const bool direct = (via - goal.position_m).norm() < kSameGoal_m;
    out.arrived = c.arrived && direct;
    out.atTarget = out.arrived;
    out.target = goal;
    if (!direct)
        out.path = {via, goal.position_m};
    return out;
}

std::vector<MotionCommand> MotionStage::step(const Input &in)
{
    std::vector<MotionCommand> out;
    out.reserve(in.requests->size());
    for (const SkillRequest &req : *in.requests) {
        RobotMotion &m = m_robots[req.robot];
        if (!in.keepOut)
            m.stopSide.reset();
        const tracking::TrackedRobot *pr = in.world->predicted.robot(req.robot);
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
            if (in.keepOut && pr && in.keepOut->inside(pr->position_m)) {
                // STOP: an idle robot inside the circle drives out, then stands.
                c = driveTo(m, req, *pr, Pose{pr->position_m, std::nullopt}, in.world->dt_s, in.limits, in.keepOut);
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
            c = driveTo(m, req, *pr, req.target, in.world->dt_s, in.limits, in.keepOut);
            c.arrived = c.arrived && req.arrivalCounts;
            break;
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
