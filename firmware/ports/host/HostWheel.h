#pragma once
// One wheel's speed loop on the host: WheelPlant + HallSpeedEstimator +
// SpeedController, stepped one control period (2 ms) at a time in the same
// order as RobotFirmware::controlTick (plant runs for the period with the
// last duty, then measure, control, apply). For controller studies,
// closed-loop tests and the station's simulator.
#include "firmware/core/HallSpeedEstimator.h"
#include "firmware/core/SpeedController.h"
#include "firmware/ports/host/WheelPlant.h"

#include <stdint.h>

namespace ssl::fw {

class HostWheel
{
public:
    explicit HostWheel(const WheelPlantParams& plant = {}, const SpeedControllerGains& gains = {},
                       const HallConfig& hall = {});

    void setSetpointHz(float hz) { m_setpointHz = hz; }
    // Open loop: apply this duty instead of the controller's (nullopt-free:
    // call closeLoop() to return to closed loop; the controller restarts from rest).
    void setOpenLoopDuty(int16_t duty);
    void closeLoop();

    // One control period. Returns the duty applied for the next period.
    int16_t step();
    // steps for ms milliseconds (rounded down to whole periods)
    void run(uint32_t ms);

    float setpointHz() const { return m_setpointHz; }
    float measuredHz() const { return m_estimator.hallHz(); }
    float trueHz() const { return m_plant.hallHz(); }
    int16_t duty() const { return m_duty; }
    double timeS() const { return static_cast<double>(m_plant.timeUs()) * 1e-6; }
    uint32_t steps() const { return m_steps; }

    WheelPlant& plant() { return m_plant; }
    SpeedController& controller() { return m_controller; }
    const HallSpeedEstimator& estimator() const { return m_estimator; }

private:
    WheelPlant m_plant;
    HallSpeedEstimator m_estimator;
    SpeedController m_controller;
    float m_setpointHz = 0.0f;
    bool m_openLoop = false;
    int16_t m_openLoopDuty = 0;
    int16_t m_duty = 0;
    uint32_t m_steps = 0;
};

} // namespace ssl::fw
