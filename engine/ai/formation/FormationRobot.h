#pragma once

#include <Eigen/Core>

namespace ssl::ai {

// A robot offered to the formation picker: its SSL id and where it is now.
struct FormationRobot
{
    int id = 0;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

} // namespace ssl::ai
