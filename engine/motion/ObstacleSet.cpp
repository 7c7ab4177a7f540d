#include "motion/ObstacleSet.h"

#include "core/FieldGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace ssl::motion {

namespace {
constexpr double kDeeperTolerance_m = 1e-6;
// How much deeper than its best a robot may get into something moving it
// started in, while it gets away (about the planner's safety margin).
constexpr double kEscapeSlack_m = 0.02;
// … and into a circle (the ball's keep-out) it starts more than
// kDeepInCircle_m inside — past the keep-out's margin, already breaking the
// rule's distance: there the way out often passes round the ball a few mm
// closer first (along a wall, past a ball rolled up against it), and
// refusing that left a3's robot braking where it stood until STOP's grace
// ran out. Nearer the edge a robot never gets deeper: backing off a ball
// rolling at it, 1 cm per frame would add up (loop_tst_enginestop).
// MatchPlaybook::kEscapeDip_m lets the escape lines dip as much.
constexpr double kCircleEscapeSlack_m = 0.01;
constexpr double kDeepInCircle_m = 0.05;
constexpr int kMaxSteps = 400; // check times per trajectory (the step grows for longer horizons)
constexpr int kMaxRelevant = 64;
constexpr double kMaxRelativeSpeed_mps = 8.0; // two robots at full speed head-on, with room
// The relative-speed margin grows to its full size over this much of the
// prediction (a robot it is already within now is not trapped by it).
constexpr double kSpeedMarginRamp_s = 0.1;

// The obstacles of one kind worth checking; past kMaxRelevant, all of them.
class Relevant
{
public:
    void add(int index, bool relevant)
    {
        if (!relevant)
            return;
        if (m_count < kMaxRelevant)
            m_index[static_cast<size_t>(m_count)] = index;
        else
            m_all = true;
        ++m_count;
    }
    int count(size_t total) const { return m_all ? static_cast<int>(total) : m_count; }
    int at(int n) const { return m_all ? n : m_index[static_cast<size_t>(n)]; }

private:
    std::array<int, kMaxRelevant> m_index{};
    int m_count = 0;
    bool m_all = false;
};

double rectangleDistance(const Eigen::Vector2d &lo, const Eigen::Vector2d &hi, const Eigen::Vector2d &p)
{
    const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
    const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
    if (dx > 0.0 || dy > 0.0)
        return std::hypot(dx, dy);
    return -std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
}

double boundaryDistance(const Eigen::Vector2d &lo, const Eigen::Vector2d &hi, const Eigen::Vector2d &p)
{
    return std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
}
} // namespace

double ObstacleSet::Circle::centerDistance(const Eigen::Vector2d &p) const
{
    if (!to_m)
        return (p - center_m).norm();
    const Eigen::Vector2d d = *to_m - center_m;
    const double l2 = d.squaredNorm();
    const double u = l2 > 0.0 ? std::clamp((p - center_m).dot(d) / l2, 0.0, 1.0) : 0.0;
    return (p - (center_m + u * d)).norm();
}

void ObstacleSet::addTrajectory(const TrajectoryObstacle &t)
{
    m_trajectories.push_back(t);
    TrajectoryCache cache;
    t.trajectory.bounds(cache.lo, cache.hi);
    m_trajectoryCache.push_back(std::move(cache));
}

void ObstacleSet::clear()
{
    m_trajectoryCache.clear();
    m_moving.clear();
    m_trajectories.clear();
    m_circles.clear();
    m_rectangles.clear();
    m_boundary.reset();
}

bool ObstacleSet::empty() const
{
    return m_moving.empty() && m_trajectories.empty() && m_circles.empty() && m_rectangles.empty() && !m_boundary;
}

void ObstacleSet::addField(const FieldGeometry &f, const FieldOptions &o)
{
    const double hl = f.halfLength();
    const double halfDefense = 0.5 * f.defenseAreaWidth_m;
    for (const double side : {o.ownGoalSign, -o.ownGoalSign}) {
        const bool own = side == o.ownGoalSign;
        const double m = own && o.ownDefenseAreaMargin_m >= 0.0 ? o.ownDefenseAreaMargin_m : o.defenseAreaMargin_m;
        if ((own && o.ownDefenseArea) || (!own && o.opponentDefenseArea)) {
            // From the goal line inwards, grown by the margin (also past the goal line).
            const double inner = side * (hl - f.defenseAreaDepth_m - m), outer = side * (hl + m);
            addRectangle({{std::min(inner, outer), -halfDefense - m}, {std::max(inner, outer), halfDefense + m}});
        }
        if (o.goalWalls && f.hasGoalWalls())
            for (const FieldGeometry::Box &b : f.goalWalls(side))
                addRectangle({b.min_m, b.max_m});
    }
    if (o.boundary) {
        const double runOff = o.runOff_m < 0.0 ? f.boundaryWidth_m : o.runOff_m;
        setBoundary({{-hl - runOff, -f.halfWidth() - runOff}, {hl + runOff, f.halfWidth() + runOff}});
    }
}

double ObstacleSet::clearance(Kind kind, int index, const Eigen::Vector2d &p, double t, double r) const
{
    const auto i = static_cast<size_t>(index);
    switch (kind) {
    case Kind::MovingCircle: {
        const MovingCircle &c = m_moving[i];
        return (p - (c.position_m + c.velocity_mps * t)).norm() - c.radius(t) - r;
    }
    case Kind::Trajectory: {
        const TrajectoryObstacle &o = m_trajectories[i];
        return (p - o.position(t)).norm() - o.radius(t) - r;
    }
    case Kind::Circle:
        return m_circles[i].centerDistance(p) - m_circles[i].radius_m - r;
    case Kind::Rectangle:
        return rectangleDistance(m_rectangles[i].min_m, m_rectangles[i].max_m, p) - r;
    case Kind::Boundary:
        return m_boundary ? boundaryDistance(m_boundary->min_m, m_boundary->max_m, p) - r
                          : std::numeric_limits<double>::infinity();
    }
    return std::numeric_limits<double>::infinity();
}

double ObstacleSet::clearance(const Eigen::Vector2d &p, double t, double r) const
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(m_moving.size()); ++i)
        best = std::min(best, clearance(Kind::MovingCircle, i, p, t, r));
    for (int i = 0; i < static_cast<int>(m_trajectories.size()); ++i)
        best = std::min(best, clearance(Kind::Trajectory, i, p, t, r));
    for (int i = 0; i < static_cast<int>(m_circles.size()); ++i)
        best = std::min(best, clearance(Kind::Circle, i, p, t, r));
    for (int i = 0; i < static_cast<int>(m_rectangles.size()); ++i)
        best = std::min(best, clearance(Kind::Rectangle, i, p, t, r));
    return std::min(best, clearance(Kind::Boundary, 0, p, t, r));
}

std::optional<ObstacleSet::Hit> ObstacleSet::firstCollision(const PlannedTrajectory &traj, double r, double horizon,
                                                            double step, bool holdAtEnd) const
{
    // Obstacles the robot starts in: how deep it may still be (rises as it gets out).
    struct Escape
    {
        Kind kind;
        int index;
        double allowed;
    };
    std::vector<Escape> escapes;
    const Eigen::Vector2d p0 = traj.position(0.0);
    // Something moving that the robot is already in (an opponent pushing it)
    // keeps coming while the robot speeds up: getting a little deeper first
    // is how every escape from it starts.
    const auto movesTowards = [](Kind kind) { return kind == Kind::MovingCircle || kind == Kind::Trajectory; };
    // How deep it may get from clearance c: a little deeper into something
    // moving, but not from within the margin into touching it.
    const double contact = -m_contactMargin_m;
    const auto allowedFrom = [&](Kind kind, double c) {
        if (kind == Kind::Circle && c < -kDeepInCircle_m)
            return c - kCircleEscapeSlack_m;
        if (!movesTowards(kind))
            return c;
        return c >= contact ? std::min(c, std::max(c - kEscapeSlack_m, contact)) : c - kEscapeSlack_m;
    };
    auto noteStart = [&](Kind kind, int count) {
        for (int i = 0; i < count; ++i) {
            const double c = clearance(kind, i, p0, 0.0, r);
            if (c < 0.0)
                escapes.push_back({kind, i, allowedFrom(kind, c)});
        }
    };
    noteStart(Kind::MovingCircle, static_cast<int>(m_moving.size()));
    noteStart(Kind::Trajectory, static_cast<int>(m_trajectories.size()));
    noteStart(Kind::Circle, static_cast<int>(m_circles.size()));
    noteStart(Kind::Rectangle, static_cast<int>(m_rectangles.size()));
    if (m_boundary)
        noteStart(Kind::Boundary, 1);

    // Inside an obstacle (cheap test failed): a collision unless it is one
    // being escaped (those are checked on their own, below).
    auto collides = [&](Kind kind, int index) {
        for (const Escape &e : escapes)
            if (e.kind == kind && e.index == index)
                return false;
        return true;
    };

    // The box the robot's whole trajectory stays in (closed form): an
    // obstacle whose swept box over the horizon misses it is not looked at.
    const double end = holdAtEnd ? horizon : std::min(horizon, traj.totalTime());
    step = std::max({step, 1e-4, end / kMaxSteps});
    const int steps = std::min(kMaxSteps, static_cast<int>(std::ceil(end / step - 1e-9)));
    Eigen::Vector2d lo, hi;
    traj.bounds(lo, hi);
    lo.array() -= r;
    hi.array() += r;
    auto overlaps = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
        return a.x() <= hi.x() && b.x() >= lo.x() && a.y() <= hi.y() && b.y() >= lo.y();
    };
    Relevant moving, circles, rectangles, trajectories;
    // Robots kept farther by the relative speed: for which are looked at, as
    // far as the fastest pair (kMaxRelativeSpeed_mps) can need.
    const double k = m_relativeSpeedMargin_s;
    for (int i = 0; i < static_cast<int>(m_trajectories.size()); ++i) {
        TrajectoryCache &cache = m_trajectoryCache[static_cast<size_t>(i)];
        const double reach = m_trajectories[static_cast<size_t>(i)].radius(end) + k * kMaxRelativeSpeed_mps;
        const bool relevant = overlaps(cache.lo.array() - reach, cache.hi.array() + reach);
        trajectories.add(i, relevant);
        if (!relevant)
            continue;
        if (cache.step_s != step) {
            cache.positions.clear();
            cache.step_s = step;
        }
        const TrajectoryObstacle &other = m_trajectories[static_cast<size_t>(i)];
        for (int n = static_cast<int>(cache.positions.size()); n <= steps; ++n)
            cache.positions.push_back(other.position(n * step));
    }
    for (int i = 0; i < static_cast<int>(m_moving.size()); ++i) {
        const MovingCircle &c = m_moving[static_cast<size_t>(i)];
        const Eigen::Vector2d q = c.position_m + c.velocity_mps * end;
        const double reach = c.maxRadius(end) + k * kMaxRelativeSpeed_mps;
        moving.add(i, overlaps(c.position_m.cwiseMin(q).array() - reach, c.position_m.cwiseMax(q).array() + reach));
    }
    for (int i = 0; i < static_cast<int>(m_circles.size()); ++i) {
        const Circle &c = m_circles[static_cast<size_t>(i)];
        const Eigen::Vector2d to = c.to_m.value_or(c.center_m);
        circles.add(i, overlaps(c.center_m.cwiseMin(to).array() - c.radius_m, c.center_m.cwiseMax(to).array() + c.radius_m));
    }
    for (int i = 0; i < static_cast<int>(m_rectangles.size()); ++i)
        rectangles.add(i, overlaps(m_rectangles[static_cast<size_t>(i)].min_m, m_rectangles[static_cast<size_t>(i)].max_m));
    const bool boundaryMatters =
        m_boundary && !(lo.x() > m_boundary->min_m.x() && hi.x() < m_boundary->max_m.x() &&
                        lo.y() > m_boundary->min_m.y() && hi.y() < m_boundary->max_m.y());

    for (int n = 0; n <= steps; ++n) {
        const double t = std::min(end, n * step);
        const Eigen::Vector2d p = n == 0 ? p0 : traj.position(t);
        const Eigen::Vector2d v = k > 0.0 ? traj.velocity(t) : Eigen::Vector2d::Zero();
        const double kt = k * std::min(1.0, t / kSpeedMarginRamp_s);
        for (Escape &e : escapes) {
            const double c = clearance(e.kind, e.index, p, t, r);
            if (c < e.allowed - kDeeperTolerance_m)
                return Hit{t, e.kind, e.index};
            e.allowed = c >= 0.0 ? 0.0 : std::max(e.allowed, allowedFrom(e.kind, c));
        }
        for (int m = 0; m < moving.count(m_moving.size()); ++m) {
            const int i = moving.at(m);
            const MovingCircle &c = m_moving[static_cast<size_t>(i)];
            const double reach = c.radius(t) + r + (k > 0.0 ? kt * (v - c.velocity_mps).norm() : 0.0);
            if ((p - (c.position_m + c.velocity_mps * t)).squaredNorm() < reach * reach &&
                collides(Kind::MovingCircle, i))
                return Hit{t, Kind::MovingCircle, i};
        }
        for (int m = 0; m < trajectories.count(m_trajectories.size()); ++m) {
            const int i = trajectories.at(m);
            const TrajectoryObstacle &o = m_trajectories[static_cast<size_t>(i)];
            const TrajectoryCache &cache = m_trajectoryCache[static_cast<size_t>(i)];
            const double reach = o.radius(t) + r + (k > 0.0 ? kt * (v - o.trajectory.velocity(t + o.timeOffset_s)).norm() : 0.0);
            // On the grid from the cache; the last check time (the end) directly.
            const Eigen::Vector2d q = n * step <= end && static_cast<size_t>(n) < cache.positions.size()
                                          ? cache.positions[static_cast<size_t>(n)]
                                          : o.position(t);
            if ((p - q).squaredNorm() < reach * reach && collides(Kind::Trajectory, i))
                return Hit{t, Kind::Trajectory, i};
        }
        for (int m = 0; m < circles.count(m_circles.size()); ++m) {
            const int i = circles.at(m);
            const Circle &c = m_circles[static_cast<size_t>(i)];
            const double reach = c.radius_m + r;
            const bool in = c.to_m ? c.centerDistance(p) < reach : (p - c.center_m).squaredNorm() < reach * reach;
            if (in && collides(Kind::Circle, i))
                return Hit{t, Kind::Circle, i};
        }
        for (int m = 0; m < rectangles.count(m_rectangles.size()); ++m) {
            const int i = rectangles.at(m);
            const Rectangle &b = m_rectangles[static_cast<size_t>(i)];
            if (p.x() > b.min_m.x() - r && p.x() < b.max_m.x() + r && p.y() > b.min_m.y() - r &&
                p.y() < b.max_m.y() + r && rectangleDistance(b.min_m, b.max_m, p) < r && collides(Kind::Rectangle, i))
                return Hit{t, Kind::Rectangle, i};
        }
        if (boundaryMatters && boundaryDistance(m_boundary->min_m, m_boundary->max_m, p) < r &&
            collides(Kind::Boundary, 0))
            return Hit{t, Kind::Boundary, 0};
    }
    return std::nullopt;
}

} // namespace ssl::motion
