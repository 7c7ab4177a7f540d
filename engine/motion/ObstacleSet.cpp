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
constexpr int kMaxSteps = 400; // check times per trajectory (the step grows for longer horizons)
constexpr int kMaxRelevant = 64;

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
        if (o.goalWalls) {
            const double g = 0.5 * f.goalWidth_m, t = f.goalWallThickness_m, d = f.goalDepth_m;
            auto box = [&](double x0, double x1, double y0, double y1) {
                addRectangle({{std::min(side * x0, side * x1), y0}, {std::max(side * x0, side * x1), y1}});
            };
            box(hl, hl + d + t, g, g + t);           // side walls
            box(hl, hl + d + t, -g - t, -g);
            box(hl + d, hl + d + t, -g - t, g + t);   // back wall
        }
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
        return (p - o.trajectory.position(t)).norm() - o.radius_m - r;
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
    auto noteStart = [&](Kind kind, int count) {
        for (int i = 0; i < count; ++i) {
            const double c = clearance(kind, i, p0, 0.0, r);
            if (c < 0.0)
                escapes.push_back({kind, i, movesTowards(kind) ? c - kEscapeSlack_m : c});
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
    for (int i = 0; i < static_cast<int>(m_trajectories.size()); ++i) {
        TrajectoryCache &cache = m_trajectoryCache[static_cast<size_t>(i)];
        const double reach = m_trajectories[static_cast<size_t>(i)].radius_m;
        const bool relevant = overlaps(cache.lo.array() - reach, cache.hi.array() + reach);
        trajectories.add(i, relevant);
        if (!relevant)
            continue;
        if (cache.step_s != step) {
            cache.positions.clear();
            cache.step_s = step;
        }
        const PlannedTrajectory &other = m_trajectories[static_cast<size_t>(i)].trajectory;
        for (int k = static_cast<int>(cache.positions.size()); k <= steps; ++k)
            cache.positions.push_back(other.position(k * step));
    }
    for (int i = 0; i < static_cast<int>(m_moving.size()); ++i) {
        const MovingCircle &c = m_moving[static_cast<size_t>(i)];
        const Eigen::Vector2d q = c.position_m + c.velocity_mps * end;
        const double reach = c.maxRadius(end);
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

    for (int k = 0; k <= steps; ++k) {
        const double t = std::min(end, k * step);
        const Eigen::Vector2d p = k == 0 ? p0 : traj.position(t);
        for (Escape &e : escapes) {
            const double c = clearance(e.kind, e.index, p, t, r);
            if (c < e.allowed - kDeeperTolerance_m)
                return Hit{t, e.kind, e.index};
            e.allowed = c >= 0.0 ? 0.0 : std::max(e.allowed, movesTowards(e.kind) ? c - kEscapeSlack_m : c);
        }
        for (int n = 0; n < moving.count(m_moving.size()); ++n) {
            const int i = moving.at(n);
            const MovingCircle &c = m_moving[static_cast<size_t>(i)];
            const double reach = c.radius(t) + r;
            if ((p - (c.position_m + c.velocity_mps * t)).squaredNorm() < reach * reach &&
                collides(Kind::MovingCircle, i))
                return Hit{t, Kind::MovingCircle, i};
        }
        for (int n = 0; n < trajectories.count(m_trajectories.size()); ++n) {
            const int i = trajectories.at(n);
            const TrajectoryObstacle &o = m_trajectories[static_cast<size_t>(i)];
            const TrajectoryCache &cache = m_trajectoryCache[static_cast<size_t>(i)];
            const double reach = o.radius_m + r;
            // On the grid from the cache; the last check time (the end) directly.
            const Eigen::Vector2d q = k * step <= end && static_cast<size_t>(k) < cache.positions.size()
                                          ? cache.positions[static_cast<size_t>(k)]
                                          : o.trajectory.position(t);
            if ((p - q).squaredNorm() < reach * reach && collides(Kind::Trajectory, i))
                return Hit{t, Kind::Trajectory, i};
        }
        for (int n = 0; n < circles.count(m_circles.size()); ++n) {
            const int i = circles.at(n);
            const Circle &c = m_circles[static_cast<size_t>(i)];
            const double reach = c.radius_m + r;
            const bool in = c.to_m ? c.centerDistance(p) < reach : (p - c.center_m).squaredNorm() < reach * reach;
            if (in && collides(Kind::Circle, i))
                return Hit{t, Kind::Circle, i};
        }
        for (int n = 0; n < rectangles.count(m_rectangles.size()); ++n) {
            const int i = rectangles.at(n);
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
