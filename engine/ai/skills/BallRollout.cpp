#include "ai/skills/BallRollout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssl::ai {

std::vector<Eigen::Vector2d> BallRollout::path(const Eigen::Vector2d &position, const Eigen::Vector2d &velocity,
                                               const FieldGeometry &field, double decel, double restitution)
{
    constexpr double kResting_mps = 1e-3;
    const double a = std::max(decel, 1e-6);
    const double wallX = field.wallX() - kBallRadius_m, wallY = field.wallY() - kBallRadius_m;
    std::vector<Eigen::Vector2d> corners;
    Eigen::Vector2d p(std::clamp(position.x(), -wallX, wallX), std::clamp(position.y(), -wallY, wallY));
    Eigen::Vector2d v = velocity;
    for (int bounce = 0; bounce <= kMaxBounces; ++bounce) {
        const double speed = v.norm();
        if (speed < kResting_mps)
            break;
        const Eigen::Vector2d dir = v / speed;
        const double rest = speed * speed / (2.0 * a); // distance to rest
        // Distance to the first wall along dir (x or y face).
        double hit = std::numeric_limits<double>::infinity();
        int axis = -1;
        for (int k = 0; k < 2; ++k) {
            const double w = k == 0 ? wallX : wallY;
            if (std::abs(dir[k]) < 1e-9)
                continue;
            const double d = ((dir[k] > 0.0 ? w : -w) - p[k]) / dir[k];
            if (d >= 0.0 && d < hit)
                hit = d, axis = k;
        }
        if (axis < 0 || hit >= rest) {
            corners.push_back(p + dir * rest);
            break;
        }
        p += dir * hit;
        corners.push_back(p);
        const double arrival = std::sqrt(std::max(0.0, speed * speed - 2.0 * a * hit));
        v = dir * arrival;
        v[axis] = -restitution * v[axis];
    }
    return corners;
}

} // namespace ssl::ai
