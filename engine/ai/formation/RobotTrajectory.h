#pragma once

#include "FormationResult.h"

namespace ssl::ai {

// A time-parameterised path: wait at the first waypoint until startTime, then
// each straight segment from rest to rest with a trapezoidal speed profile
// (max speed, max acceleration); stays at the last waypoint afterwards.
class RobotTrajectory
{
public:
    RobotTrajectory() = default;
    RobotTrajectory(Points2 waypoints, double startTime, double maxSpeed, double maxAcceleration);

    Eigen::Vector2d positionAt(double t) const;
    Eigen::Vector2d velocityAt(double t) const;
    double speedBoundAfter(double t, double dt) const; // max speed in [t, t + dt]
    double startTime() const { return m_startTime; }
    double endTime() const { return m_endTime; }
    const Points2 &waypoints() const { return m_waypoints; }
    double length() const;

private:
    // distance and speed along a segment of length L, τ after its start
    void profile(double L, double tau, double &s, double &v) const;
    double duration(double L) const;

    Points2 m_waypoints;
    std::vector<double> m_segmentStart; // times
    double m_startTime = 0.0, m_endTime = 0.0;
    double m_vMax = 1.0, m_aMax = 1.0;
};

} // namespace ssl::ai
