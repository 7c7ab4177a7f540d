#pragma once

#include "core/Team.h"
#include "tracking/TrackedWorld.h"

#include <Eigen/Core>

#include <deque>
#include <map>

namespace ssl::loop {

// Predicts our own robots across the latency with the commands we already
// sent, not by extrapolating the tracked velocity: from the tracked state at
// the capture time, the velocity follows each command (in force from
// sentTime + commandDelay) with a first-order response of time constant τ.
// This is what makes the loop stable with the thesis's 150 ms: constant-
// velocity extrapolation cannot know that the robot has been told to brake.
// Robots without command history (opponents) are left as the tracker
// extrapolated them.
class CommandPredictor
{
public:
    struct Params
    {
        double commandDelay_s = 0.006;   // sink → wheels acting
        double response_s = 0.05;        // velocity time constant of the robot
        double history_s = 1.0;          // commands kept
        double integrationStep_s = 0.002;
    };

    explicit CommandPredictor(const Params &params) : m_params(params) {}
    CommandPredictor() : CommandPredictor(Params{}) {}
    void setParams(const Params &params) { m_params = params; }

    // A command left the sink at sentAt_s (field-frame velocity, ω).
    void recordCommand(RobotId robot, double sentAt_s, const Eigen::Vector2d &fieldVelocity_mps, double omega_radps);
    void clear() { m_history.clear(); }
    void forget(RobotId robot) { m_history.erase(robot); }

    // `tracked` at its capture time → every robot with history predicted to `time_s`.
    tracking::TrackedWorld predict(const tracking::TrackedWorld &tracked, const tracking::TrackedWorld &extrapolated,
                                   double time_s) const;

private:
    struct Sent
    {
        double at_s;
        Eigen::Vector2d velocity;
        double omega;
    };

    Params m_params;
    std::map<RobotId, std::deque<Sent>> m_history;
};

} // namespace ssl::loop
