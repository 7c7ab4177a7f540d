#pragma once

#include <Eigen/Core>

namespace ssl::vision {

// One connected region of one colour class (thesis 4.2.2's contour, found
// from runs instead): its pixel area and the sub-pixel centroid (mean of its
// pixel centres; (0, 0) is the centre of the top-left pixel, as in OpenCV).
struct Blob
{
    int classIndex = 0;
    int area_px = 0;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int left = 0, top = 0, right = 0, bottom = 0; // bounding box, inclusive
};

} // namespace ssl::vision
