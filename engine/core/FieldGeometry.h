#pragma once

#include <Eigen/Core>

#include <QString>

#include <array>
#include <vector>

namespace ssl {

// The field in SI units, origin at the centre, x along the length (towards
// the yellow/positive goal), y along the width, z up. Dimensions follow the
// SSL rules' names (and SSL-Vision's geometry packet).
struct FieldGeometry
{
    QString name;
    double length_m = 9.0;          // goal line to goal line
    double width_m = 6.0;           // touch line to touch line
    double boundaryWidth_m = 0.3;   // beyond the lines, up to the wall
    double goalWidth_m = 1.0;       // inner width
    double goalDepth_m = 0.18;
    double goalWallThickness_m = 0.02;
    double goalHeight_m = 0.155;
    double defenseAreaDepth_m = 1.0; // from the goal line into the field
    double defenseAreaWidth_m = 2.0; // along the goal line
    double centerCircleRadius_m = 0.5;
    double lineWidth_m = 0.01;

    // The thesis's field (1.2: 6.5 × 4.5 m of carpet, 2009 rules: 6.05 × 4.05 m
    // inside the lines with 0.225 m beyond them).
    static FieldGeometry thesis();
    static FieldGeometry divisionB(); // 9 × 6 m
    static FieldGeometry divisionA(); // 12 × 9 m
    // "thesis", "division-b" / "b", "division-a" / "a"; empty name = invalid.
    static FieldGeometry byName(const QString &name, bool *ok = nullptr);

    double halfLength() const { return 0.5 * length_m; }
    double halfWidth() const { return 0.5 * width_m; }
    // Inner face of the boundary wall.
    double wallX() const { return halfLength() + boundaryWidth_m; }
    double wallY() const { return halfWidth() + boundaryWidth_m; }
    bool insideWalls(const Eigen::Vector2d &p, double margin = 0.0) const;

    // A goal's walls from above (rules 2.1.3): its back wall and two side
    // walls, goalWallThickness_m thick, enclosing goalWidth_m × goalDepth_m
    // behind the goal line on the side goalSign (+1: the positive goal).
    // Without goal depth or wall thickness the boxes are degenerate: check
    // hasGoalWalls() (goalWallDistance() is then infinite).
    struct Box
    {
        Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
        Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
    };
    bool hasGoalWalls() const { return goalWallThickness_m > 0.0 && goalDepth_m > 0.0 && goalWidth_m > 0.0; }
    std::array<Box, 3> goalWalls(double goalSign) const; // back, then the two sides
    // From p to the nearest wall of either goal (0 inside one).
    double goalWallDistance(const Eigen::Vector2d &p) const;

    // Painted markings, centre lines of the paint (width lineWidth_m).
    struct Segment
    {
        Eigen::Vector2d a, b;
    };
    struct Arc
    {
        Eigen::Vector2d center;
        double radius_m;
        double from_rad, to_rad;
    };
    std::vector<Segment> lineSegments() const; // boundary, halfway line, goal lines, defence areas
    std::vector<Arc> arcs() const;             // centre circle
};

} // namespace ssl
