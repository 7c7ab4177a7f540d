#pragma once

#include "FormationResult.h"

#include <cmath>
#include <sstream>

namespace ssl::ai {

// A line through `point` with unit `direction`; robots move perpendicularly onto it.
struct FittedLine
{
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d direction = Eigen::Vector2d::UnitX();

    // y = a + b·x (the thesis's parametrisation; vertical lines have no such form).
    static FittedLine fromInterceptSlope(double a, double b)
    {
        FittedLine l;
        l.point = Eigen::Vector2d(0.0, a);
        l.direction = Eigen::Vector2d(1.0, b).normalized();
        return l;
    }
    Eigen::Vector2d project(const Eigen::Vector2d &p) const { return point + direction * direction.dot(p - point); }
    double distance(const Eigen::Vector2d &p) const
    {
        const Eigen::Vector2d d = p - point;
        return std::abs(direction.x() * d.y() - direction.y() * d.x());
    }
    double totalDistance(const Points2 &ps) const
    {
        double s = 0.0;
        for (const auto &p : ps)
            s += distance(p);
        return s;
    }
    Points2 projectAll(const Points2 &ps) const
    {
        Points2 out;
        out.reserve(ps.size());
        for (const auto &p : ps)
            out.push_back(project(p));
        return out;
    }
    std::string describe() const
    {
        std::ostringstream s;
        if (std::abs(direction.x()) > 1e-12) {
            const double b = direction.y() / direction.x();
            s << "line y = " << point.y() - b * point.x() << " + " << b << " x";
        } else {
            s << "line x = " << point.x();
        }
        return s.str();
    }
};

} // namespace ssl::ai
