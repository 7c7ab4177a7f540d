#pragma once

#include "loop/MotionCommand.h"
#include "loop/World.h"
#include "loop/WorldSnapshot.h"
#include "motion/OmniKinematics.h"
#include "net/RadioLinkBook.h"

#include <vector>

namespace ssl::loop {

class StrategyStage;

// Stage 6: the one place a WorldSnapshot is made, once per frame — after a
// frame with detections from that frame's stages, between frames (a paused
// simulator, a silent network) from the last frame's world with the
// telemetry, referee and simulator truth as they are now.
class SnapshotBuilder
{
public:
    struct Input
    {
        const World *world = nullptr;                   // null: nothing tracked yet
        const std::vector<MotionCommand> *motion = nullptr;
        const std::vector<RobotCommand> *commands = nullptr; // sent this frame (empty between frames)
        const StrategyStage *strategy = nullptr;
        const net::RadioLinkBook *radio = nullptr;
        double now_s = 0.0;
    };

    // Fills s.robots (our robots with their task, motion and radio state),
    // s.tracked/predicted and the game state; the caller adds the rest.
    void fill(WorldSnapshot &s, const Input &in) const;

    const motion::OmniKinematics &kinematics() const { return m_kinematics; }

private:
    motion::OmniKinematics m_kinematics;
};

} // namespace ssl::loop
