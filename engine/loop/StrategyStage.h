#pragma once

#include "ai/formation/FormationExecution.h"
#include "loop/Intent.h"
#include "loop/RobotTask.h"
#include "loop/SkillRequest.h"
#include "loop/World.h"

#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace ssl::loop {

// Stage 2: what each of our robots should do this frame. Today: the game
// mode (HALT stops everything; STOP and Running leave the tasks to the
// later stages' rules), the operator's intents per robot and the formation
// being executed (planned here, in the engine thread, from the tracked
// state). Next: plays and roles. Only our team's robots get requests.
class StrategyStage
{
public:
    struct Input
    {
        const World *world = nullptr;
        std::vector<RobotId> reporting;        // our robots whose telemetry arrived
        std::map<RobotId, bool> arrivedBefore;  // last frame: the task was done (motion's verdict)
        std::map<RobotId, bool> atTargetBefore; // last frame: on the frame's target
    };

    explicit StrategyStage(Team ourTeam = Team::Blue) : m_ourTeam(ourTeam) {}
    void setOurTeam(Team team);
    Team ourTeam() const { return m_ourTeam; }

    // Robot intents for the other team are refused (an error, nothing
    // changes). latest: the last world, for planning a formation.
    // Returns an empty string or why the intent was refused.
    QString setIntent(const Intent &intent, double now_s, const World *latest);
    GameMode mode() const { return m_mode; }

    std::vector<SkillRequest> step(const Input &input);

    // Our robots this frame: tracked, tasked or reporting, by id.
    std::vector<RobotId> ourRobots(const World &world, const std::vector<RobotId> &reporting) const;
    TaskKind taskOf(RobotId robot) const;
    const ai::FormationExecution &formation() const { return m_formation; }
    // Robots whose goal changed since the last call (the motion stage restarts their approach).
    std::vector<RobotId> takeRetargeted();
    // Robots that must restart from zero velocity (after HALT).
    bool takeMotionReset();
    void clear();

private:
    RobotTask &task(RobotId robot);

    Team m_ourTeam;
    GameMode m_mode = GameMode::Running;
    std::map<RobotId, RobotTask> m_tasks;
    ai::FormationExecution m_formation;
    std::vector<RobotId> m_retargeted;
    bool m_motionReset = false;
};

} // namespace ssl::loop
