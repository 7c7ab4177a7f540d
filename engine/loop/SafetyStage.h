#pragma once

#include "loop/MotionCommand.h"
#include "loop/World.h"
#include "motion/BallKeepOut.h"
#include "motion/CollisionGuard.h"
#include "motion/MotionLimits.h"
#include "motion/ReciprocalAvoidance.h"

#include <vector>

namespace ssl::loop {

// Stage 4: the rules every velocity obeys, applied once, in the field frame,
// after the skills chose them:
//  - STOP: manual drive loses the part that would carry the robot into the
//    ball's circle; nothing closes in on the ball faster than it could stop
//    at the circle; no robot above the STOP speed;
//  - the collision guard: our driven robots give way to every tracked robot;
//  - optionally, the avoidance over a short window (motion::ReciprocalAvoidance):
//    pairs of ours resolved reciprocally, ours against the others with
//    full responsibility;
//  - the field boundary: no robot drives through the wall.
class SafetyStage
{
public:
    struct Config
    {
        // The collision guard's clearance between two bodies (its robot
        // radius is the world's).
        double guardMargin_m = motion::CollisionGuard::Params{}.margin_m;
        // A planned robot that is braking (nothing free) keeps its braking
        // command: the guard does not bend it (the avoidance below still
        // checks it). With the avoidance: no robot stuck on 200 seeds of the
        // crowd crossing, which it had without (bench_motion --guard-spares-braking 0|1).
        bool guardSparesBraking = true;
        // The guard leaves pairs of ours to the reciprocal avoidance (with
        // avoidTeammates): each of ours gives way only to the others.
        bool guardSparesTeammates = false;
        // After the guard: pairs of ours whose predicted gap over the window
        // would drop below the margin share the smallest change that keeps
        // it (bench_motion --reciprocal 0|1) …
        bool avoidTeammates = true;
        // … and ours take the nearest command that keeps clear of everyone
        // else, who may be blind (--avoid-others 0|1). Both on: the crowd
        // crossing's contact episodes 15 → 4 (seeds 1–100), 24 → 4 (101–200).
        bool avoidOthers = true;
        motion::ReciprocalAvoidance::Params avoidance; // radius, speed and acceleration set per frame
    };

    SafetyStage() = default;
    explicit SafetyStage(const Config &config) : m_config(config) {}
    const Config &config() const { return m_config; }

    struct Input
    {
        const World *world = nullptr;
        motion::MotionLimits limits;
        const motion::BallKeepOut *keepOut = nullptr;
    };

    // Changes `commands` in place; returns how many velocities it changed.
    int apply(std::vector<MotionCommand> &commands, const Input &input) const;

private:
    Config m_config;
};

} // namespace ssl::loop
