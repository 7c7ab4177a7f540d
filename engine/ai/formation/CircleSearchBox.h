#pragma once

#include "FormationResult.h"

namespace ssl::ai {

// The search intervals of the circle brute force (thesis eqs. 5.61–5.63),
// shared by the exact optimum so that both answer the same question.
struct CircleSearchBox
{
    double cxMin = 0, cxMax = 0, cyMin = 0, cyMax = 0, rMin = 0, rMax = 0;

    // The thesis gives no intervals. Default: centres within the robots'
    // bounding box grown by its diagonal D on every side, radii in [0, 2D].
    static CircleSearchBox around(const Points2 &robots);
    bool valid() const;
};

} // namespace ssl::ai
