#pragma once

#include "core/RobotCommand.h"
#include "loop/MotionCommand.h"
#include "motion/OmniKinematics.h"

#include <set>
#include <vector>

namespace ssl::loop {

// Stage 5: the one conversion from the field frame to each robot's frame
// and, for robots driven in the thesis's mode, the one κ wheel mixing
// (thesis eq. 5.29). What comes out goes to the sink as it is.
class OutputStage
{
public:
    void setWheelSpeedRobots(std::set<RobotId> robots) { m_wheelSpeedRobots = std::move(robots); }

    RobotCommand toRobot(const MotionCommand &motion) const;
    std::vector<RobotCommand> toRobots(const std::vector<MotionCommand> &motion) const;
    // A halt for one robot (HALT, exit, lost source), mixed like any other command.
    RobotCommand halt(RobotId robot) const;

    const motion::OmniKinematics &kinematics() const { return m_kinematics; }

private:
    RobotCommand mixed(RobotCommand c) const;

    motion::OmniKinematics m_kinematics;
    std::set<RobotId> m_wheelSpeedRobots;
};

} // namespace ssl::loop
