#include "loop/RobotTask.h"

#include <algorithm>
#include <cmath>

namespace ssl::loop {

namespace {
// A patrolling robot pauses this long on each waypoint.
constexpr double kPatrolDwell_s = 0.5;
// Trajectory: how far ahead of "now" the path is drawn.
constexpr int kPathPreviewSamples = 20;

template <class... Ts>
struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

Eigen::Vector2d trajectoryAt(const TrajectoryIntent &t, double since_s)
{
    if (t.times_s.empty())
        return Eigen::Vector2d::Zero();
    if (since_s <= t.times_s.front())
        return t.positions_m.front();
    for (size_t i = 1; i < t.times_s.size(); ++i) {
        if (since_s <= t.times_s[i]) {
            const double span = t.times_s[i] - t.times_s[i - 1];
            const double a = span > 0.0 ? (since_s - t.times_s[i - 1]) / span : 1.0;
            return (1.0 - a) * t.positions_m[i - 1] + a * t.positions_m[i];
        }
    }
    return t.positions_m.back();
}
} // namespace

void RobotTask::assign(const GoToIntent &intent, double)
{
    m_stopSide.reset();
    m_task = GoTo{intent.target};
    m_controller.retarget();
}

void RobotTask::assign(const PatrolIntent &intent, double)
{
    m_stopSide.reset();
    m_task = intent.waypoints.empty() ? decltype(m_task)(Idle{}) : decltype(m_task)(Patrol{intent.waypoints, 0, -1.0});
    m_controller.retarget();
}

void RobotTask::assign(const TrajectoryIntent &intent, double now_s)
{
    m_stopSide.reset();
    if (intent.times_s.empty() || intent.times_s.size() != intent.positions_m.size()) {
        m_task = Idle{};
        return;
    }
    m_task = Trajectory{intent, now_s};
    m_controller.retarget();
}

void RobotTask::assign(const ManualDriveIntent &intent, double now_s)
{
    m_task = Manual{intent, now_s + ManualDriveIntent::kHold_s};
}

void RobotTask::assign(const IdleIntent &, double)
{
    m_task = Idle{};
}

QString RobotTask::name() const
{
    return std::visit(Overloaded{[](const Idle &) { return QStringLiteral("idle"); },
                                 [](const GoTo &) { return QStringLiteral("go to"); },
                                 [](const Patrol &) { return QStringLiteral("patrol"); },
                                 [](const Trajectory &) { return QStringLiteral("trajectory"); },
                                 [](const Manual &) { return QStringLiteral("manual"); }},
                      m_task);
}

RobotTask::Output RobotTask::driveTo(const tracking::TrackedRobot &state, const Pose &target, double dt_s,
                                     const motion::MotionLimits &limits, const motion::BallKeepOut *keepOut)
{
    if (!keepOut)
        m_stopSide.reset();
    m_controller.setLimits(limits);
    Pose goal = target;          // where the robot ends up (projected out of the keep-out circle)
    Eigen::Vector2d via = target.position_m; // where it drives this cycle (a waypoint around the circle)
    if (keepOut) {
        // A goal on the ball goes out on the side the robot was on when STOP
        // met this task — latched, or the goal would follow every sideways
        // nudge of the robot round the circle.
        if (!m_stopSide)
            m_stopSide = state.position_m - keepOut->ball();
        goal.position_m = keepOut->goal(target.position_m, keepOut->ball() + *m_stopSide);
        via = keepOut->steer(state.position_m, goal.position_m);
    }
    motion::GoToPoint::State s{state.position_m, state.orientation_rad};
    motion::GoToPoint::Target t{via, target.orientation_rad};
    const auto c = m_controller.step(s, t, dt_s);
    Output out;
    out.command = RobotCommand::stop(m_robot);
    out.command.vx_mps = c.robotVelocity_mps.x();
    out.command.vy_mps = c.robotVelocity_mps.y();
    out.command.omega_radps = c.omega_radps;
    // steer() returns the goal itself when the way is free; a waypoint
    // around the ball is metres away from it, never within a micrometre.
    const bool direct = (via - goal.position_m).norm() < 1e-6;
    out.arrived = c.arrived && direct;
    out.target = goal;
    if (!direct)
        out.path = {via, goal.position_m};
    out.fieldVelocity_mps = c.fieldVelocity_mps;
    out.frameHeading_rad = state.orientation_rad + 0.5 * c.omega_radps * dt_s;
    return out;
}

void RobotTask::overrideVelocity(Output &output, const Eigen::Vector2d &fieldVelocity_mps)
{
    output.fieldVelocity_mps = fieldVelocity_mps;
    const Eigen::Vector2d v = motion::GoToPoint::toRobotFrame(fieldVelocity_mps, output.frameHeading_rad);
    output.command.vx_mps = v.x();
    output.command.vy_mps = v.y();
    m_controller.setCommandedVelocity(fieldVelocity_mps);
}

RobotTask::Output RobotTask::step(const tracking::TrackedRobot *predicted, double now_s, double dt_s,
                                  const motion::MotionLimits &limits, const motion::BallKeepOut *keepOut)
{
    if (!keepOut)
        m_stopSide.reset();
    if (auto *manual = std::get_if<Manual>(&m_task)) {
        Output out;
        out.command = RobotCommand::stop(m_robot);
        if (now_s <= manual->until_s) {
            // The operator's command, under the same speed limits as the AI.
            Eigen::Vector2d v(manual->drive.vx_mps, manual->drive.vy_mps);
            if (v.norm() > limits.maxSpeed_mps)
                v *= limits.maxSpeed_mps / v.norm();
            if (keepOut && predicted) {
                // STOP: the operator still drives, but not into the circle
                // around the ball (robot frame → field frame and back).
                const double h = predicted->orientation_rad;
                const Eigen::Vector2d field(std::cos(h) * v.x() - std::sin(h) * v.y(),
                                            std::sin(h) * v.x() + std::cos(h) * v.y());
                v = motion::GoToPoint::toRobotFrame(
                    keepOut->limitVelocity(predicted->position_m, field, limits.maxDeceleration_mps2), h);
            }
            out.command.vx_mps = v.x();
            out.command.vy_mps = v.y();
            out.command.omega_radps = std::clamp(manual->drive.omega_radps, -limits.maxAngularSpeed_radps,
                                                 limits.maxAngularSpeed_radps);
        }
        m_controller.reset();
        return out;
    }
    if (keepOut && predicted && std::holds_alternative<Idle>(m_task) && keepOut->inside(predicted->position_m))
        return driveTo(*predicted, Pose{predicted->position_m, std::nullopt}, dt_s, limits, keepOut); // out, then stand
    if (!predicted || std::holds_alternative<Idle>(m_task)) {
        m_controller.reset();
        Output out;
        out.command = RobotCommand::stop(m_robot);
        if (auto *g = std::get_if<GoTo>(&m_task))
            out.target = g->target;
        return out;
    }
    if (auto *g = std::get_if<GoTo>(&m_task))
        return driveTo(*predicted, g->target, dt_s, limits, keepOut);
    if (auto *p = std::get_if<Patrol>(&m_task)) {
        Output out = driveTo(*predicted, p->waypoints[p->next], dt_s, limits, keepOut);
        if (out.arrived) {
            if (p->dwellUntil_s < 0.0)
                p->dwellUntil_s = now_s + kPatrolDwell_s;
            else if (now_s >= p->dwellUntil_s) {
                p->next = (p->next + 1) % p->waypoints.size();
                p->dwellUntil_s = -1.0;
            }
        }
        for (size_t i = 0; i < p->waypoints.size(); ++i)
            out.path.push_back(p->waypoints[(p->next + i) % p->waypoints.size()].position_m);
        out.arrived = false; // a patrol never ends
        return out;
    }
    auto &t = std::get<Trajectory>(m_task);
    const double since = now_s - t.start_s;
    const bool last = since >= t.path.times_s.back();
    Pose target{trajectoryAt(t.path, since), last ? t.path.finalOrientation_rad : std::nullopt};
    Output out = driveTo(*predicted, target, dt_s, limits, keepOut);
    out.arrived = out.arrived && last;
    const double remaining = std::max(0.0, t.path.times_s.back() - since);
    for (int i = 0; i <= kPathPreviewSamples; ++i)
        out.path.push_back(trajectoryAt(t.path, since + remaining * i / kPathPreviewSamples));
    return out;
}

} // namespace ssl::loop
