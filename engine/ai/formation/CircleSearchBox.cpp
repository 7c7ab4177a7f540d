#include "CircleSearchBox.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

CircleSearchBox CircleSearchBox::around(const Points2 &robots)
{
    CircleSearchBox b;
    if (robots.empty())
        return b;
    Eigen::Vector2d lo = robots.front(), hi = robots.front();
    for (const auto &p : robots) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double diagonal = (hi - lo).norm();
    b.cxMin = lo.x() - diagonal;
    b.cxMax = hi.x() + diagonal;
    b.cyMin = lo.y() - diagonal;
    b.cyMax = hi.y() + diagonal;
    b.rMin = 0.0;
    b.rMax = 2.0 * diagonal;
    return b;
}

bool CircleSearchBox::valid() const
{
    for (const double v : {cxMin, cxMax, cyMin, cyMax, rMin, rMax})
        if (!std::isfinite(v))
            return false;
    return cxMin <= cxMax && cyMin <= cyMax && 0.0 <= rMin && rMin <= rMax;
}

} // namespace ssl::ai
