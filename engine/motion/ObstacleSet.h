#pragma once

#include "motion/PlannedTrajectory.h"

#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <vector>

namespace ssl {
struct FieldGeometry;
}

namespace ssl::motion {

// Everything one robot must keep clear of, as functions of time t ≥ 0 from
// the planning instant (a value type, built per robot per frame):
// - moving circles: opponents predicted by the tracker at constant velocity,
//   the radius growing with the prediction's uncertainty (r0 + growth·t);
// - trajectories: our robots planned earlier this frame (priority order);
// - circles: the ball when the skill asks to avoid it, the STOP circle
//   (swept along the ball's predicted path);
// - rectangles: defense areas with the rule's margin, goal walls;
// - a boundary the robot must stay inside (field plus run-off).
// Sizes are the obstacles' own; the robot's radius is added when checking.
// A robot that starts inside an obstacle may leave it: inside one, only
// getting deeper than it has been counts as a collision — for a moving one
// (an opponent pushing it) more than 2 cm deeper, as it must speed up before
// it gets away, for a circle (the ball's) it starts more than 5 cm inside
// 1 cm, as the way out often passes round it — and once out, any entry does.
class ObstacleSet
{
public:
    enum class Kind { MovingCircle, Trajectory, Circle, Rectangle, Boundary };
    struct MovingCircle
    {
        Eigen::Vector2d position_m = Eigen::Vector2d::Zero(); // at t = 0
        Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
        double radius_m = 0.09;
        double radiusGrowth_mps = 0.0; // uncertainty: the radius grows by this per second of prediction
        // Near term, where it can be rather than where it is predicted: for
        // t < reachTime_s also ½·reachAcceleration·t² (a blind robot turning
        // now, at this acceleration). Later the prediction alone (a robot
        // replans long before then).
        double reachAcceleration_mps2 = 0.0;
        double reachTime_s = 0.0;
        double radius(double t_s) const
        {
            return radius_m + radiusGrowth_mps * t_s +
                   (t_s < reachTime_s ? 0.5 * reachAcceleration_mps2 * t_s * t_s : 0.0);
        }
        // The largest radius over [0, t_s].
        double maxRadius(double t_s) const
        {
            const double near = std::min(t_s, reachTime_s);
            return std::max(radius(t_s), radius_m + radiusGrowth_mps * near + 0.5 * reachAcceleration_mps2 * near * near);
        }
    };
    struct TrajectoryObstacle
    {
        PlannedTrajectory trajectory;
        double radius_m = 0.09;
        // Uncertainty: the radius grows by this per second of prediction
        // (the robot replans, and follows its plan only so well).
        double radiusGrowth_mps = 0.0;
        // The trajectory's own time at the planning instant (a plan made
        // this long ago, still being followed).
        double timeOffset_s = 0.0;
        double radius(double t_s) const { return radius_m + radiusGrowth_mps * t_s; }
        Eigen::Vector2d position(double t_s) const { return trajectory.position(t_s + timeOffset_s); }
    };
    struct Circle // or, with `to_m`, the circle swept from center_m to to_m (a capsule: a rolling ball's path)
    {
        Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
        double radius_m = 0.0;
        std::optional<Eigen::Vector2d> to_m;
        // Distance from p to the circle's centre (or the nearest point of its segment).
        double centerDistance(const Eigen::Vector2d &p_m) const;
    };
    struct Rectangle // axis-aligned, keep out
    {
        Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
    };
    struct Boundary // axis-aligned, stay inside
    {
        Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
    };
    struct FieldOptions
    {
        bool ownDefenseArea = true;      // false for our goalie
        bool opponentDefenseArea = true;
        double defenseAreaMargin_m = 0.2; // around the painted area (SSL rules: keep 0.2 m in STOP and free kicks)
        double ownDefenseAreaMargin_m = -1.0; // around our own (< 0: the same; the 0.2 m rule is the opponents')
        bool goalWalls = true;
        bool boundary = true;
        double runOff_m = -1.0;          // beyond the lines; < 0: up to the wall (the field's boundary width)
        double ownGoalSign = -1.0;       // our goal at x < 0 (−1) or x > 0 (+1)
    };
    struct Hit
    {
        double time_s = 0.0;
        Kind kind = Kind::Circle;
        int index = 0; // within its kind
    };

    void addMovingCircle(const MovingCircle &c) { m_moving.push_back(c); }
    void addTrajectory(const TrajectoryObstacle &t);
    void addCircle(const Circle &c) { m_circles.push_back(c); }
    void addRectangle(const Rectangle &r) { m_rectangles.push_back(r); }
    void setBoundary(const Boundary &b) { m_boundary = b; }
    void clearBoundary() { m_boundary.reset(); }
    // Defense areas, goal walls and the boundary of this field.
    void addField(const FieldGeometry &field, const FieldOptions &options);
    void clear();

    const std::vector<MovingCircle> &movingCircles() const { return m_moving; }
    const std::vector<TrajectoryObstacle> &trajectories() const { return m_trajectories; }
    const std::vector<Circle> &circles() const { return m_circles; }
    const std::vector<Rectangle> &rectangles() const { return m_rectangles; }
    const std::optional<Boundary> &boundary() const { return m_boundary; }
    bool empty() const;

    // Distance from a robot of this radius at p, at time t, to the nearest
    // obstacle's surface (< 0: overlapping by that much).
    double clearance(const Eigen::Vector2d &p_m, double t_s, double robotRadius_m) const;
    // The same for one obstacle.
    double clearance(Kind kind, int index, const Eigen::Vector2d &p_m, double t_s, double robotRadius_m) const;
    // The first time the trajectory collides, checked every step_s from 0 to
    // min(horizon, its end) (and at that end); holdAtEnd: on to the horizon,
    // standing at its end (a robot that stops and waits). Not for concurrent
    // calls on one set: it caches the trajectory obstacles' positions at the check times.
    std::optional<Hit> firstCollision(const PlannedTrajectory &trajectory, double robotRadius_m, double horizon_s,
                                      double step_s, bool holdAtEnd = false) const;
    // Robots (moving circles, trajectories) are kept this much farther per
    // m/s of speed relative to them (0: off): a fast pass leaves more room
    // for the errors that grow with speed (tracking lag, prediction).
    void setRelativeSpeedMargin(double s) { m_relativeSpeedMargin_s = s; }
    // The part of the robot radius passed to firstCollision that is safety
    // margin, not body (0: unknown). The slack a robot gets to leave
    // something moving that it starts in never lets it from within the margin
    // into touching it: only a robot already touching may get deeper.
    void setContactMargin(double m) { m_contactMargin_m = m; }
    double relativeSpeedMargin() const { return m_relativeSpeedMargin_s; }

private:
    std::vector<MovingCircle> m_moving;
    std::vector<TrajectoryObstacle> m_trajectories;
    std::vector<Circle> m_circles;
    std::vector<Rectangle> m_rectangles;
    std::optional<Boundary> m_boundary;
    double m_relativeSpeedMargin_s = 0.0;
    double m_contactMargin_m = 0.0;
    struct TrajectoryCache
    {
        Eigen::Vector2d lo, hi;                 // bounding box of the whole trajectory
        std::vector<Eigen::Vector2d> positions; // at k·step
        double step_s = 0.0;
    };
    mutable std::vector<TrajectoryCache> m_trajectoryCache; // parallel to m_trajectories
};

} // namespace ssl::motion
