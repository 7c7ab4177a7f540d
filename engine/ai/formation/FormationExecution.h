#pragma once

#include "FormationIntent.h"
#include "FormationPreview.h"

#include "core/Team.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace ssl::ai {

// A formation being carried out: solved and planned once, from the robots'
// tracked positions when the request arrives, then each robot follows its
// planned trajectory (position at t − t0, with the trajectory's own speed
// profile) until every one has arrived. The strategy stage owns one.
class FormationExecution
{
public:
    enum class State { None, Executing, Done, Failed, Cancelled };
    struct Status
    {
        State state = State::None;
        FormationKind kind = FormationKind::Line;
        std::string method;
        std::vector<RobotId> robots;   // in execution
        Points2 targets;               // robots[i] → targets[i]
        double elapsed_s = 0.0;
        double timeToFormation_s = 0.0;
        int arrived = 0;               // robots on their targets
        std::string error;             // Failed: why
    };

    // starts[i]: robot intent.robots[i] now (unset: not tracked — the request fails).
    void start(const FormationIntent &intent, const std::vector<std::optional<Eigen::Vector2d>> &starts, double now_s);
    void cancel();
    // A robot given another task leaves the formation.
    void release(RobotId robot);

    bool drives(RobotId robot) const;
    // Where `robot` should be at now_s; last: its trajectory has ended.
    std::optional<Eigen::Vector2d> targetAt(RobotId robot, double now_s, bool *last = nullptr) const;
    // Progress: arrived[i] for status().robots[i].
    void update(double now_s, const std::vector<bool> &arrived);

    const Status &status() const { return m_status; }
    static QString stateName(State s);

private:
    Status m_status;
    std::vector<RobotTrajectory> m_trajectories;
    double m_start_s = 0.0;
};

} // namespace ssl::ai
