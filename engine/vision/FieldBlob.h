#pragma once

#include "core/RobotPatternColor.h"
#include "vision/Blob.h"

#include <Eigen/Core>

namespace ssl::vision {

// A blob mapped onto the field (on the plane of the object it may belong to).
struct FieldBlob
{
    const Blob *blob = nullptr;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    RobotPatternColor color = RobotPatternColor::Blue;
    double weight = 1.0; // pixel area: how much its centroid is trusted
};

} // namespace ssl::vision
