#include "ai/roles/RoleAssigner.h"

#include "ai/formation/HungarianAssignment.h"

#include <algorithm>
#include <cmath>

namespace ssl::ai {

Role RoleAssigner::roleOf(RobotId robot) const
{
    const auto it = m_last.find(robot);
    return it == m_last.end() ? Role::None : it->second.role;
}

std::vector<int> RoleAssigner::assign(const std::vector<RobotId> &robots, const std::vector<Slot> &allSlots,
                                      Eigen::MatrixXd cost)
{
    std::vector<int> out(robots.size(), -1);
    const int nr = static_cast<int>(robots.size());
    const int ns = std::min(static_cast<int>(allSlots.size()), nr);
    if (nr == 0 || ns == 0) {
        m_last.clear();
        return out;
    }
    // Rows: slots (the first ns), columns: robots (rows ≤ columns).
    Eigen::MatrixXd c(ns, nr);
    for (int j = 0; j < ns; ++j)
        for (int i = 0; i < nr; ++i) {
            const Slot &slot = allSlots[static_cast<size_t>(j)];
            double v = slot.weight * cost(i, j);
            const auto it = m_last.find(robots[static_cast<size_t>(i)]);
            if (it != m_last.end() && it->second.role == slot.role &&
                (!slot.place_m || !it->second.place_m || (*slot.place_m - *it->second.place_m).norm() < kSamePlace_m))
                v -= kSwitchMargin_s * slot.weight;
            c(j, i) = std::isfinite(v) ? v : 1e6;
        }
    const std::vector<int> robotOfSlot = HungarianAssignment::solve(c);
    std::map<RobotId, Held> now;
    for (int j = 0; j < static_cast<int>(robotOfSlot.size()); ++j) {
        const int i = robotOfSlot[static_cast<size_t>(j)];
        if (i < 0 || i >= nr)
            continue;
        out[static_cast<size_t>(i)] = j;
        now[robots[static_cast<size_t>(i)]] = {allSlots[static_cast<size_t>(j)].role, allSlots[static_cast<size_t>(j)].place_m};
    }
    m_last = std::move(now);
    return out;
}

} // namespace ssl::ai
