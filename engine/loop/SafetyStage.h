#pragma once

#include "loop/MotionCommand.h"
#include "loop/World.h"
#include "motion/BallKeepOut.h"
#include "motion/CollisionGuard.h"
#include "motion/MotionLimits.h"

#include <vector>

namespace ssl::loop {

// Stage 4: the rules every velocity obeys, applied once, in the field frame,
// after the skills chose them:
//  - STOP: manual drive loses the part that would carry the robot into the
//    ball's circle; nothing closes in on the ball faster than it could stop
//    at the circle; no robot above the STOP speed;
//  - the collision guard: our driven robots give way to every tracked robot;
//  - the field boundary: no robot drives through the wall.
class SafetyStage
{
public:
    struct Input
    {
        const World *world = nullptr;
        motion::MotionLimits limits;
        const motion::BallKeepOut *keepOut = nullptr;
    };

    // Changes `commands` in place; returns how many velocities it changed.
    int apply(std::vector<MotionCommand> &commands, const Input &input) const;

private:
};

} // namespace ssl::loop
