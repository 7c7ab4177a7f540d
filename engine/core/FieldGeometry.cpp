#include "core/FieldGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl {

FieldGeometry FieldGeometry::thesis()
{
    FieldGeometry f;
    f.name = QStringLiteral("thesis");
    f.length_m = 6.05;
    f.width_m = 4.05;
    f.boundaryWidth_m = 0.225;
    f.goalWidth_m = 0.7;
    f.goalDepth_m = 0.18;
    f.defenseAreaDepth_m = 0.5;
    f.defenseAreaWidth_m = 1.0;
    f.centerCircleRadius_m = 0.5;
    return f;
}

FieldGeometry FieldGeometry::divisionB()
{
    FieldGeometry f;
    f.name = QStringLiteral("division-b");
    return f;
}

FieldGeometry FieldGeometry::divisionA()
{
    FieldGeometry f;
    f.name = QStringLiteral("division-a");
    f.length_m = 12.0;
    f.width_m = 9.0;
    f.goalWidth_m = 1.8;
    f.defenseAreaDepth_m = 1.8;
    f.defenseAreaWidth_m = 3.6;
    return f;
}

FieldGeometry FieldGeometry::byName(const QString &name, bool *ok)
{
    const QString n = name.trimmed().toLower();
    if (ok)
        *ok = true;
    if (n == QLatin1String("thesis"))
        return thesis();
    if (n == QLatin1String("division-b") || n == QLatin1String("b"))
        return divisionB();
    if (n == QLatin1String("division-a") || n == QLatin1String("a"))
        return divisionA();
    if (ok)
        *ok = false;
    return {};
}

bool FieldGeometry::insideWalls(const Eigen::Vector2d &p, double margin) const
{
    return std::abs(p.x()) <= wallX() - margin && std::abs(p.y()) <= wallY() - margin;
}

std::array<FieldGeometry::Box, 3> FieldGeometry::goalWalls(double goalSign) const
{
    const double line = halfLength(), g = 0.5 * goalWidth_m, d = goalDepth_m, t = goalWallThickness_m;
    // x from the goal line outwards, mirrored for the negative goal.
    const auto box = [&](double x0, double x1, double y0, double y1) {
        const double a = goalSign * x0, b = goalSign * x1;
        return Box{Eigen::Vector2d(std::min(a, b), y0), Eigen::Vector2d(std::max(a, b), y1)};
    };
    return {box(line + d, line + d + t, -g - t, g + t), // back
            box(line, line + d + t, g, g + t),          // sides
            box(line, line + d + t, -g - t, -g)};
}

double FieldGeometry::goalWallDistance(const Eigen::Vector2d &p) const
{
    double best = std::numeric_limits<double>::infinity();
    if (!hasGoalWalls())
        return best;
    for (const double sign : {1.0, -1.0})
        for (const Box &b : goalWalls(sign))
            best = std::min(best, (p - p.cwiseMax(b.min_m).cwiseMin(b.max_m)).norm());
    return best;
}

std::vector<FieldGeometry::Segment> FieldGeometry::lineSegments() const
{
    const double hl = halfLength(), hw = halfWidth();
    std::vector<Segment> s{
        {{-hl, -hw}, {hl, -hw}}, // touch lines
        {{-hl, hw}, {hl, hw}},
        {{-hl, -hw}, {-hl, hw}}, // goal lines
        {{hl, -hw}, {hl, hw}},
        {{0.0, -hw}, {0.0, hw}}, // halfway line
    };
    // Defence areas: rectangles in front of each goal.
    const double d = defenseAreaDepth_m, w = 0.5 * defenseAreaWidth_m;
    for (double side : {-1.0, 1.0}) {
        const double x0 = side * hl, x1 = side * (hl - d);
        s.push_back({{x0, -w}, {x1, -w}});
        s.push_back({{x0, w}, {x1, w}});
        s.push_back({{x1, -w}, {x1, w}});
    }
    return s;
}

std::vector<FieldGeometry::Arc> FieldGeometry::arcs() const
{
    return {{{0.0, 0.0}, centerCircleRadius_m, 0.0, 2.0 * M_PI}};
}

} // namespace ssl
