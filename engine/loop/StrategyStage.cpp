#include "loop/StrategyStage.h"

#include <algorithm>

namespace ssl::loop {

namespace {
template <class... Ts>
struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
} // namespace

void StrategyStage::setOurTeam(Team team)
{
    if (team == m_ourTeam)
        return;
    m_ourTeam = team;
    clear();
}

RobotTask &StrategyStage::task(RobotId robot)
{
    auto it = m_tasks.find(robot);
    if (it == m_tasks.end())
        it = m_tasks.emplace(robot, RobotTask(robot)).first;
    return it->second;
}

void StrategyStage::clear()
{
    m_tasks.clear();
    m_formation = {};
    m_retargeted.clear();
}

QString StrategyStage::setIntent(const Intent &intent, double now_s, const World *latest)
{
    const auto notOurs = [this](RobotId r) {
        return QStringLiteral("%1 %2 is not ours: the station plays %3")
            .arg(teamName(r.team))
            .arg(r.id)
            .arg(teamName(m_ourTeam));
    };
    return std::visit(
        Overloaded{[&](const HaltIntent &) {
                       m_mode = GameMode::Halted;
                       m_motionReset = true;
                       return QString();
                   },
                   [&](const StopIntent &) {
                       m_motionReset = m_motionReset || m_mode == GameMode::Halted;
                       m_mode = GameMode::Stopped;
                       return QString();
                   },
                   [&](const ResumeIntent &) {
                       m_motionReset = m_motionReset || m_mode == GameMode::Halted;
                       m_mode = GameMode::Running;
                       return QString();
                   },
                   [&](const FormationIntent &f) {
                       for (RobotId r : f.robots)
                           if (r.team != m_ourTeam)
                               return notOurs(r);
                       std::vector<std::optional<Eigen::Vector2d>> starts;
                       for (RobotId r : f.robots) {
                           const auto *tr = latest ? latest->tracked.robot(r) : nullptr;
                           starts.push_back(tr ? std::optional<Eigen::Vector2d>(tr->position_m) : std::nullopt);
                       }
                       m_formation.start(f, starts, now_s);
                       if (m_formation.status().state == ai::FormationExecution::State::Failed)
                           return QStringLiteral("formation not executed: %1")
                               .arg(QString::fromStdString(m_formation.status().error));
                       for (RobotId r : f.robots) {
                           task(r).assign(IdleIntent{r}, now_s); // the formation drives them now
                           m_retargeted.push_back(r);
                       }
                       return QString();
                   },
                   [&](const CancelFormationIntent &) {
                       for (RobotId r : m_formation.status().robots)
                           if (m_formation.drives(r))
                               task(r).assign(IdleIntent{r}, now_s);
                       m_formation.cancel();
                       return QString();
                   },
                   [&](const auto &robotIntent) {
                       if (robotIntent.robot.team != m_ourTeam)
                           return notOurs(robotIntent.robot);
                       m_formation.release(robotIntent.robot);
                       task(robotIntent.robot).assign(robotIntent, now_s);
                       return QString();
                   }},
        intent);
}

std::vector<RobotId> StrategyStage::ourRobots(const World &world, const std::vector<RobotId> &reporting) const
{
    std::vector<RobotId> ids;
    for (const auto &r : world.tracked.robots)
        if (r.robot.team == m_ourTeam)
            ids.push_back(r.robot);
    for (const auto &r : world.predicted.robots)
        if (r.robot.team == m_ourTeam)
            ids.push_back(r.robot);
    for (const auto &[id, t] : m_tasks)
        ids.push_back(id);
    for (RobotId id : reporting)
        if (id.team == m_ourTeam)
            ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

TaskKind StrategyStage::taskOf(RobotId robot) const
{
    if (m_formation.drives(robot))
        return TaskKind::Formation;
    const auto it = m_tasks.find(robot);
    return it == m_tasks.end() ? TaskKind::Idle : it->second.kind();
}

std::vector<RobotId> StrategyStage::takeRetargeted()
{
    for (auto &[id, t] : m_tasks)
        if (t.takeRetarget())
            m_retargeted.push_back(id);
    return std::exchange(m_retargeted, {});
}

bool StrategyStage::takeMotionReset()
{
    return std::exchange(m_motionReset, false);
}

std::vector<SkillRequest> StrategyStage::step(const Input &in)
{
    const World &w = *in.world;
    std::vector<SkillRequest> out;
    const auto lookup = [](const std::map<RobotId, bool> &m, RobotId r) {
        const auto it = m.find(r);
        return it != m.end() && it->second;
    };
    const auto arrivedBefore = [&](RobotId r) { return lookup(in.arrivedBefore, r); };
    for (RobotId id : ourRobots(w, in.reporting)) {
        SkillRequest r;
        r.robot = id;
        const auto *pr = w.predicted.robot(id);
        if (w.mode == GameMode::Halted) {
            r.skill = SkillRequest::Skill::Halt;
            r.task = taskOf(id);
        } else if (m_formation.drives(id)) {
            bool last = false;
            const auto at = m_formation.targetAt(id, w.time_s, &last);
            r.task = TaskKind::Formation;
            r.skill = pr ? SkillRequest::Skill::GoTo : SkillRequest::Skill::Idle;
            r.target = Pose{*at, std::nullopt};
            r.arrivalCounts = last;
        } else {
            r = task(id).request(pr, w.time_s, lookup(in.atTargetBefore, id));
        }
        out.push_back(std::move(r));
    }
    // Formation progress from last frame's arrivals.
    std::vector<bool> arrived;
    for (RobotId r : m_formation.status().robots)
        arrived.push_back(arrivedBefore(r));
    m_formation.update(w.time_s, arrived);
    return out;
}

} // namespace ssl::loop
