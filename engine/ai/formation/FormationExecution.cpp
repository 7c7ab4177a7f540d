#include "FormationExecution.h"

#include "FormationSetup.h"

#include <algorithm>

namespace ssl::ai {

QString FormationExecution::stateName(State s)
{
    switch (s) {
    case State::None: return QStringLiteral("none");
    case State::Executing: return QStringLiteral("executing");
    case State::Done: return QStringLiteral("done");
    case State::Failed: return QStringLiteral("failed");
    case State::Cancelled: return QStringLiteral("cancelled");
    }
    return QStringLiteral("none");
}

void FormationExecution::start(const FormationIntent &intent, const std::vector<std::optional<Eigen::Vector2d>> &starts,
                               double now_s)
{
    m_status = Status{};
    m_trajectories.clear();
    m_status.kind = intent.kind;
    m_status.method = intent.method;
    m_start_s = now_s;
    const auto fail = [&](std::string why) {
        m_status.state = State::Failed;
        m_status.error = std::move(why);
        m_status.robots.clear();
    };
    m_status.robots = intent.robots;
    Points2 positions;
    std::vector<int> ids;
    for (size_t i = 0; i < intent.robots.size(); ++i) {
        if (i >= starts.size() || !starts[i])
            return fail("robot " + teamName(intent.robots[i].team).toStdString() + " " +
                        std::to_string(intent.robots[i].id) + " is not tracked");
        positions.push_back(*starts[i]);
        ids.push_back(intent.robots[i].id);
    }
    const FormationPreview p = FormationSetup::preview(intent, ids, positions);
    if (!p.result.ok())
        return fail(p.result.error.empty() ? "no solution" : p.result.error);
    if (!p.plan.collisionFree)
        return fail(p.planError.empty() ? "no collision-free plan" : p.planError);
    m_trajectories = p.plan.trajectories;
    m_status.targets = p.result.targets;
    m_status.timeToFormation_s = p.plan.timeToFormation;
    m_status.state = State::Executing;
}

void FormationExecution::cancel()
{
    if (m_status.state == State::Executing || m_status.state == State::Done)
        m_status.state = State::Cancelled;
}

void FormationExecution::release(RobotId robot)
{
    const auto it = std::find(m_status.robots.begin(), m_status.robots.end(), robot);
    if (it == m_status.robots.end() || m_status.state == State::Failed)
        return;
    const auto i = static_cast<size_t>(it - m_status.robots.begin());
    m_status.robots.erase(it);
    if (i < m_status.targets.size())
        m_status.targets.erase(m_status.targets.begin() + static_cast<std::ptrdiff_t>(i));
    if (i < m_trajectories.size())
        m_trajectories.erase(m_trajectories.begin() + static_cast<std::ptrdiff_t>(i));
    if (m_status.robots.empty() && m_status.state == State::Executing)
        m_status.state = State::Cancelled;
}

bool FormationExecution::drives(RobotId robot) const
{
    return (m_status.state == State::Executing || m_status.state == State::Done) &&
           std::find(m_status.robots.begin(), m_status.robots.end(), robot) != m_status.robots.end();
}

std::optional<Eigen::Vector2d> FormationExecution::targetAt(RobotId robot, double now_s, bool *last) const
{
    if (!drives(robot))
        return std::nullopt;
    const auto i = static_cast<size_t>(std::find(m_status.robots.begin(), m_status.robots.end(), robot) -
                                       m_status.robots.begin());
    const double t = now_s - m_start_s;
    if (last)
        *last = t >= m_trajectories[i].endTime();
    return m_trajectories[i].positionAt(t);
}

void FormationExecution::update(double now_s, const std::vector<bool> &arrived)
{
    if (m_status.state != State::Executing && m_status.state != State::Done)
        return;
    m_status.elapsed_s = now_s - m_start_s;
    m_status.arrived = static_cast<int>(std::count(arrived.begin(), arrived.end(), true));
    if (m_status.state == State::Executing && m_status.arrived == static_cast<int>(m_status.robots.size()) &&
        m_status.elapsed_s >= m_status.timeToFormation_s)
        m_status.state = State::Done;
}

} // namespace ssl::ai
