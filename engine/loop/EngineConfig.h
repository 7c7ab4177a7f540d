#pragma once

#include "control/MotionLimits.h"
#include "core/Team.h"
#include "tracking/TrackerConfig.h"

#include <set>

namespace ssl::loop {

struct EngineConfig
{
    tracking::TrackerConfig tracker;
    control::MotionLimits limits;
    // SSL rules: under STOP no robot may exceed 1.5 m/s.
    double stopSpeed_mps = 1.5;
    // Time from a command leaving the sink to the wheels acting on it (radio
    // one way + firmware period), added to the measured capture→send latency
    // to get the prediction horizon.
    double commandDelay_s = 0.006;
    // Velocity time constant of our robots (speed loop + body), used to
    // predict them across the latency with the commands already sent.
    double robotResponse_s = 0.05;
    // Robots driven in the thesis's mode: the station mixes to wheel speeds
    // (thesis eq. 5.29) instead of sending robot-frame velocities.
    std::set<RobotId> wheelSpeedRobots;
    // Ball positions kept for the field view's trail.
    int ballTrailLength = 120;
};

} // namespace ssl::loop
