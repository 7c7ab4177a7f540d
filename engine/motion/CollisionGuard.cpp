#include "motion/CollisionGuard.h"

#include <algorithm>
#include <cmath>

namespace ssl::motion {

int CollisionGuard::apply(std::vector<Body> &bodies) const
{
    const double separation = minimumSeparation();
    std::vector<Eigen::Vector2d> adjusted(bodies.size());
    int changed = 0;
    for (size_t i = 0; i < bodies.size(); ++i) {
        adjusted[i] = bodies[i].velocity_mps;
        if (!bodies[i].driven)
            continue;
        bool touched = false;
        for (size_t j = 0; j < bodies.size(); ++j) {
            if (i == j)
                continue;
            const Eigen::Vector2d offset = bodies[j].position_m - bodies[i].position_m;
            const double distance = offset.norm();
            if (distance < 1e-9)
                continue;
            const Eigen::Vector2d towards = offset / distance;
            // Closing speed of the pair, and our share of what must go:
            // half against another driven robot, all of it against anyone else.
            const double closing = (adjusted[i] - bodies[j].velocity_mps).dot(towards);
            const double allowed = std::max(0.0, distance - separation) / m_params.reactionTime_s;
            if (closing <= allowed)
                continue;
            const double share = bodies[j].driven ? 0.5 : 1.0;
            const double excess = share * (closing - allowed);
            const Eigen::Vector2d right(towards.y(), -towards.x());
            adjusted[i] += -excess * towards + m_params.sidestepGain * excess * right;
            touched = true;
        }
        if (touched)
            ++changed;
    }
    for (size_t i = 0; i < bodies.size(); ++i)
        bodies[i].velocity_mps = adjusted[i];
    return changed;
}

} // namespace ssl::motion
