#include "firmware/ports/host/HostWheel.h"

#include "firmware/core/ControlTiming.h"

namespace ssl::fw {

HostWheel::HostWheel(const WheelPlantParams& plant, const SpeedControllerGains& gains, const HallConfig& hall)
    : m_plant(plant), m_estimator(hall), m_controller(gains)
{
    m_estimator.reset(m_plant.hallState(), m_plant.captureNow());
}

void HostWheel::setOpenLoopDuty(int16_t duty)
{
    m_openLoop = true;
    m_openLoopDuty = duty;
}

void HostWheel::closeLoop()
{
    m_openLoop = false;
    m_controller.reset();
}

int16_t HostWheel::step()
{
    m_plant.advance(kControlPeriodUs);
    hal::HallEdge edges[16];
    size_t n = 0;
    while ((n = m_plant.drainEdges(edges, 16)) > 0) {
        for (size_t i = 0; i < n; ++i) {
            m_estimator.onEdge(edges[i].state, edges[i].captureCount);
        }
    }
    m_estimator.update(m_plant.captureNow());
    if (m_openLoop) {
        m_duty = m_openLoopDuty;
    } else {
        m_controller.update(m_setpointHz, m_estimator.hallHz());
        m_duty = m_controller.dutySteps();
    }
    m_plant.setDuty(m_duty);
    ++m_steps;
    return m_duty;
}

void HostWheel::run(uint32_t ms)
{
    for (uint32_t t = 0; t + kControlPeriodMs <= ms; t += kControlPeriodMs) {
        step();
    }
}

} // namespace ssl::fw
