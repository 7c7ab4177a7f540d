#pragma once

#include "FormationResult.h"

#include <cmath>
#include <sstream>

namespace ssl::ai {

// A circle; robots move radially onto it (a robot at the centre goes along +x).
struct FittedCircle
{
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    double radius = 0.0;

    Eigen::Vector2d project(const Eigen::Vector2d &p) const
    {
        const Eigen::Vector2d d = p - center;
        const double n = d.norm();
        return center + (n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::UnitX()) * radius;
    }
    double distance(const Eigen::Vector2d &p) const { return std::abs((p - center).norm() - radius); }
    double totalDistance(const Points2 &ps) const // thesis eq. 5.60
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
        s << "circle centre (" << center.x() << ", " << center.y() << ") radius " << radius;
        return s.str();
    }
};

} // namespace ssl::ai
