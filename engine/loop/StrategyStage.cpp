#include "loop/StrategyStage.h"

#include <algorithm>

namespace ssl::loop {

namespace {
template <class... Ts>
struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
} // namespace

void StrategyStage::configure(const EngineConfig &config)
{
    setOurTeam(config.ourTeam);
    if (config.playbook != m_playbook) {
        m_match.clear();
        m_play = ai::PlayKind::None;
        m_aiRobots.clear();
        m_aiOrders.clear();
    }
    m_playbook = config.playbook;
    m_match.setStyle(config.playbook == Playbook::Baseline ? ai::MatchPlaybook::Style::Baseline
                                                           : ai::MatchPlaybook::Style::Station);
    m_goalieId = config.goalieId;
    m_limits = config.trajectoryLimits;
    m_robotSpec = config.robot;
}

bool StrategyStage::operatorDrives(RobotId robot, double now_s) const
{
    if (m_formation.drives(robot))
        return true;
    const auto it = m_tasks.find(robot);
    return it != m_tasks.end() && it->second.operatorActive(now_s);
}

ai::Role StrategyStage::roleOf(RobotId robot) const
{
    for (const auto &o : m_aiOrders)
        if (o.robot == robot)
            return o.role;
    return ai::Role::None;
}

ai::SkillKind StrategyStage::skillOf(RobotId robot) const
{
    for (const auto &o : m_aiOrders)
        if (o.robot == robot)
            return o.skill;
    return ai::SkillKind::None;
}

SkillRequest StrategyStage::fromOrder(const ai::RobotOrder &o) const
{
    SkillRequest r;
    r.robot = o.robot;
    r.task = TaskKind::Play;
    r.role = o.role;
    r.aiSkill = o.skill;
    switch (o.motion) {
    case ai::RobotOrder::Motion::Halt:
        r.skill = SkillRequest::Skill::Halt;
        return r;
    case ai::RobotOrder::Motion::Stand:
        r.skill = SkillRequest::Skill::Idle;
        break;
    case ai::RobotOrder::Motion::GoTo:
        r.skill = SkillRequest::Skill::GoTo;
        r.target = Pose{o.target_m, o.heading_rad};
        r.arrivalCounts = o.arrivalCounts;
        r.avoidBall = o.ballClearance_m > 0.0;
        r.mayEnterDefenseAreas = o.mayEnterDefenseAreas;
        r.ballClearance_m = o.ballClearance_m;
        r.maxSpeed_mps = o.maxSpeed_mps;
        break;
    }
    r.kickSpeed_mps = o.kickSpeed_mps;
    r.chip = o.chip;
    r.dribbler_rpm = o.dribbler_rpm;
    return r;
}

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
    m_match.clear();
    m_ballFilter.clear();
    m_aiRobots.clear();
    m_aiOrders.clear();
    m_play = ai::PlayKind::None;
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
    if (std::binary_search(m_aiRobots.begin(), m_aiRobots.end(), robot))
        return TaskKind::Play;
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
    const std::vector<RobotId> ours = ourRobots(w, in.reporting);
    // The match AI: every tracked robot of ours the operator does not drive.
    m_aiRobots.clear();
    m_aiOrders.clear();
    m_play = ai::PlayKind::None;
    if (m_playbook != Playbook::Operator || m_drill) {
        for (RobotId id : ours)
            if (w.predicted.robot(id) && !operatorDrives(id, w.time_s))
                m_aiRobots.push_back(id);
        ai::MatchView view;
        view.time_s = w.time_s;
        view.world = &w.predicted;
        view.field = &w.field;
        view.ourTeam = w.ourTeam;
        view.ourSide = w.ourSide;
        view.mode = w.mode;
        view.referee = w.referee ? &*w.referee : nullptr;
        view.robot = m_robotSpec;
        view.goalieId = w.referee ? (w.ourTeam == Team::Blue ? w.referee->blue.goalkeeper : w.referee->yellow.goalkeeper)
                                  : m_goalieId;
        view.limits = m_limits;
        if (w.predicted.ball) {
            m_ballFilter.update(w.time_s, w.predicted.ball->position_m, w.predicted.ball->velocity_mps);
            view.ballVelocity_mps = m_ballFilter.velocity();
        } else {
            m_ballFilter.clear();
        }
        if (m_drill) {
            // Scripted: the drill's orders, in the robots' order (missing ones stand).
            const std::vector<ai::RobotOrder> drilled = m_drill(view, m_aiRobots);
            for (RobotId id : m_aiRobots) {
                ai::RobotOrder o = w.mode == GameMode::Halted ? ai::RobotOrder::stand(id, ai::SkillKind::Halt) : ai::RobotOrder::stand(id);
                for (const auto &d : drilled)
                    if (d.robot == id)
                        o = d;
                m_aiOrders.push_back(o);
            }
        } else {
            m_aiOrders = m_match.step(view, m_aiRobots);
            m_play = m_match.play();
        }
    }
    std::size_t next = 0; // m_aiOrders follow m_aiRobots, both in id order like `ours`
    for (RobotId id : ours) {
        SkillRequest r;
        r.robot = id;
        const auto *pr = w.predicted.robot(id);
        const ai::RobotOrder *order = next < m_aiOrders.size() && m_aiOrders[next].robot == id ? &m_aiOrders[next++] : nullptr;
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
        } else if (order) {
            r = fromOrder(*order);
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
