#pragma once

#include "ai/roles/Role.h"
#include "core/Team.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <vector>

namespace ssl::ai {

// Who plays which role this frame: slots (a role and where it is needed)
// against robots, by cost = time to reach (seconds, from the caller), solved
// as a minimum-cost assignment (ai::HungarianAssignment). Hysteresis: a
// robot keeps the role it had last frame unless the new assignment is
// better by more than kSwitchMargin_s for that robot's slot (its cost is
// reduced by that much, times the slot's weight; two robots swapping need
// twice that), so two robots about equally far do not swap every frame on
// vision noise. For slots with a place (supporters, defenders) the bonus
// holds only for a slot near the place the robot had.
class RoleAssigner
{
public:
    static constexpr double kSwitchMargin_s = 0.4;

    // Same role, and a slot with a place: the robot keeps its bonus only
    // for a slot whose place is within this of the one it had (several
    // supporters share a role; without it they swap places freely).
    static constexpr double kSamePlace_m = 0.3;

    struct Slot
    {
        Role role = Role::None;
        double weight = 1.0; // the attacker's time counts more than a supporter's
        std::optional<Eigen::Vector2d> place_m; // where the slot is (unset: anywhere, e.g. the ball)
    };

    // cost(i, j): robot i to slot j. Returns the role index per robot
    // (−1: no slot). Slots are in priority order: with fewer robots than
    // slots, the last slots stay empty.
    std::vector<int> assign(const std::vector<RobotId> &robots, const std::vector<Slot> &slots, Eigen::MatrixXd cost);
    // The role each robot got in the last assign().
    Role roleOf(RobotId robot) const;
    void clear() { m_last.clear(); }

private:
    struct Held
    {
        Role role = Role::None;
        std::optional<Eigen::Vector2d> place_m;
    };
    std::map<RobotId, Held> m_last;
};

} // namespace ssl::ai
