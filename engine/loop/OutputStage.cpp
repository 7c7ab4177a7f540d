#include "loop/OutputStage.h"

#include "core/Angle.h"

namespace ssl::loop {

RobotCommand OutputStage::mixed(RobotCommand c) const
{
    if (m_wheelSpeedRobots.count(c.robot)) {
        const auto rpm = m_kinematics.motorRpm({c.vx_mps, c.vy_mps, c.omega_radps}); // thesis eq. 5.29
        c.wheelRpm = std::array<double, 4>{rpm[0], rpm[1], rpm[2], rpm[3]};
    }
    return c;
}

RobotCommand OutputStage::toRobot(const MotionCommand &m) const
{
    RobotCommand c = RobotCommand::stop(m.robot);
    if (m.halt) {
        c.halt = true;
        return mixed(c);
    }
    const Eigen::Vector2d v = m.fieldVelocity_mps ? toRobotFrame(*m.fieldVelocity_mps, m.frameHeading_rad)
                                                  : m.robotVelocity_mps;
    c.vx_mps = v.x();
    c.vy_mps = v.y();
    c.omega_radps = m.omega_radps;
    c.kickSpeed_mps = m.kickSpeed_mps;
    c.chip = m.chip;
    c.dribbler_rpm = m.dribbler_rpm;
    return mixed(c);
}

std::vector<RobotCommand> OutputStage::toRobots(const std::vector<MotionCommand> &motion) const
{
    std::vector<RobotCommand> out;
    out.reserve(motion.size());
    for (const auto &m : motion)
        out.push_back(toRobot(m));
    return out;
}

RobotCommand OutputStage::halt(RobotId robot) const
{
    RobotCommand c = RobotCommand::stop(robot);
    c.halt = true;
    return mixed(c);
}

} // namespace ssl::loop
