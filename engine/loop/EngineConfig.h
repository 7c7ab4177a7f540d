#pragma once

#include "motion/MotionLimits.h"
#include "core/Team.h"
#include "tracking/TrackerConfig.h"

#include <set>

namespace ssl::loop {

struct EngineConfig
{
    tracking::TrackerConfig tracker;
    motion::MotionLimits limits;
    // SSL rules: under STOP no robot may exceed 1.5 m/s.
    double stopSpeed_mps = 1.5;
    // … and every robot at least this far from the ball (its body: the centre
    // keeps robotRadius_m + stopBallMargin_m more; see motion::BallKeepOut).
    double stopBallDistance_m = 0.5;
    double robotRadius_m = 0.09;
    double stopBallMargin_m = 0.05; // tracking error, latency, firmware overshoot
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
