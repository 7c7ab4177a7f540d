#include "loop/SafetyStage.h"

#include "core/Angle.h"
#include "motion/FieldBoundaryGuard.h"

namespace ssl::loop {

int SafetyStage::apply(std::vector<MotionCommand> &commands, const Input &in) const
{
    const World &w = *in.world;
    int changed = 0;
    const double brake = in.limits.maxDeceleration_mps2;

    // Manual drive under STOP: robot frame → field frame, limited, and back.
    if (in.keepOut)
        for (MotionCommand &c : commands) {
            const auto *pr = w.predicted.robot(c.robot);
            if (c.halt || c.fieldVelocity_mps || !pr || c.robotVelocity_mps.isZero())
                continue;
            const double h = pr->orientation_rad;
            const Eigen::Vector2d field = toFieldFrame(c.robotVelocity_mps, h);
            const Eigen::Vector2d limited = in.keepOut->limitVelocity(pr->position_m, field, brake);
            if (limited != field) {
                c.robotVelocity_mps = toRobotFrame(limited, h);
                ++changed;
            }
        }

    if (w.mode == GameMode::Halted)
        return changed;

    // Collision guard: every tracked robot is an obstacle; ours with a
    // chosen velocity may give way.
    std::vector<motion::CollisionGuard::Body> bodies;
    std::vector<MotionCommand *> driven;
    bodies.reserve(w.predicted.robots.size());
    for (const auto &r : w.predicted.robots) {
        motion::CollisionGuard::Body b;
        b.position_m = r.position_m;
        b.velocity_mps = r.velocity_mps;
        MotionCommand *mine = nullptr;
        for (MotionCommand &c : commands)
            if (c.robot == r.robot && c.fieldVelocity_mps && !c.halt)
                mine = &c;
        if (mine) {
            b.velocity_mps = *mine->fieldVelocity_mps;
            b.driven = true;
        }
        bodies.push_back(b);
        driven.push_back(mine);
    }
    motion::CollisionGuard::Params guardParams;
    guardParams.robotRadius_m = w.robotSpec.radius_m;
    guardParams.margin_m = m_config.guardMargin_m;
    const auto braking = [](const MotionCommand &c) {
        return c.plan && c.plan->state == motion::TrajectoryPlanner::State::Braking;
    };
    const motion::CollisionGuard guard(guardParams);
    if (m_config.guardSparesTeammates && m_config.avoidTeammates) {
        // Each of ours against the others only; pairs of ours are resolved below.
        std::vector<motion::CollisionGuard::Body> adjusted = bodies;
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            if (!driven[i])
                continue;
            std::vector<motion::CollisionGuard::Body> alone{bodies[i]};
            for (std::size_t j = 0; j < bodies.size(); ++j)
                if (!driven[j])
                    alone.push_back(bodies[j]);
            guard.apply(alone);
            adjusted[i] = alone.front();
        }
        bodies = adjusted;
    } else {
        guard.apply(bodies);
    }
    {
        for (std::size_t i = 0; i < bodies.size(); ++i)
            if (driven[i] && bodies[i].velocity_mps != *driven[i]->fieldVelocity_mps &&
                !(m_config.guardSparesBraking && braking(*driven[i]))) {
                driven[i]->fieldVelocity_mps = bodies[i].velocity_mps;
                ++changed;
            }
    }

    // Avoidance over a short window, every command of ours at once.
    if (m_config.avoidTeammates || m_config.avoidOthers) {
        motion::ReciprocalAvoidance::Params p = m_config.avoidance;
        p.robotRadius_m = w.robotSpec.radius_m;
        p.maxSpeed_mps = in.limits.maxSpeed_mps;
        p.acceleration_mps2 = brake;
        p.teammates = m_config.avoidTeammates;
        p.others = m_config.avoidOthers;
        std::vector<motion::ReciprocalAvoidance::Body> mine;
        mine.reserve(w.predicted.robots.size());
        for (std::size_t i = 0; i < w.predicted.robots.size(); ++i) {
            const auto &r = w.predicted.robots[i];
            motion::ReciprocalAvoidance::Body b;
            b.position_m = r.position_m;
            b.velocity_mps = r.velocity_mps;
            if (driven[i]) {
                b.command_mps = *driven[i]->fieldVelocity_mps;
                b.driven = true;
            }
            mine.push_back(b);
        }
        if (motion::ReciprocalAvoidance(p).apply(mine) > 0)
            for (std::size_t i = 0; i < mine.size(); ++i)
                if (driven[i] && mine[i].command_mps != *driven[i]->fieldVelocity_mps) {
                    driven[i]->fieldVelocity_mps = mine[i].command_mps;
                    ++changed;
                }
    }

    // Last word on the skills' velocities: the ball's circle under STOP, the
    // wall, the speed limit.
    const motion::FieldBoundaryGuard boundary(w.field, w.robotSpec.radius_m);
    for (MotionCommand &c : commands) {
        const auto *pr = w.predicted.robot(c.robot);
        if (!pr || !c.fieldVelocity_mps || c.halt)
            continue;
        Eigen::Vector2d v = *c.fieldVelocity_mps;
        if (in.keepOut)
            v = in.keepOut->limitVelocity(pr->position_m, v, brake);
        v = boundary.limitVelocity(pr->position_m, v, brake);
        if (v.norm() > in.limits.maxSpeed_mps)
            v *= in.limits.maxSpeed_mps / v.norm();
        if (v != *c.fieldVelocity_mps) {
            c.fieldVelocity_mps = v;
            ++changed;
        }
    }
    return changed;
}

} // namespace ssl::loop
