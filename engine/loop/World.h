#pragma once

#include "core/FieldGeometry.h"
#include "core/FieldSide.h"
#include "core/GameMode.h"
#include "core/RobotSpec.h"
#include "core/Team.h"
#include "net/RefereeState.h"
#include "tracking/TrackedWorld.h"

#include <optional>

namespace ssl::loop {

// Stage 1's output, every later stage's input: the tracked world of one
// frame with everything the match needs to know about it, as one value.
struct World
{
    double time_s = 0.0;          // engine clock when the frame was taken from the source
    double dt_s = 1.0 / 60.0;     // since the previous frame (clamped)
    double captureTime_s = 0.0;   // newest capture used
    double horizon_s = 0.0;       // capture → the commands of this frame act
    tracking::TrackedWorld tracked;   // at captureTime_s
    tracking::TrackedWorld predicted; // at captureTime_s + horizon_s: ours with their commands, others by the tracker
    FieldGeometry field;
    Team ourTeam = Team::Blue;
    FieldSide ourSide = FieldSide::Negative; // the half our goal is on
    GameMode mode = GameMode::Running;
    std::optional<net::RefereeState> referee;
    RobotSpec robotSpec;

    bool isOurs(RobotId r) const { return r.team == ourTeam; }
    // +1 when our goal is at +x, −1 at −x: multiply an x to read it "towards our goal".
    double ourGoalSign() const { return ourSide == FieldSide::Positive ? 1.0 : -1.0; }
};

} // namespace ssl::loop
