#include "firmware/ports/host/HostRobot.h"

namespace ssl::fw {

HostRobot::HostRobot(const FirmwareConfig& config, const WheelPlantParams& plant)
    : m_config(config), m_drive(plant)
{
    boot();
}

void HostRobot::boot()
{
    m_firmware.emplace(FirmwareHal{m_drive, m_drive, m_serial, m_tick, m_watchdog, m_power, m_power}, m_config);
    m_firmware->start();
}

void HostRobot::step()
{
    const uint32_t period = m_tick.started() ? m_tick.periodUs() : kControlPeriodUs;
    m_drive.advance(period);
    m_power.advance(period);
    m_timeUs += period;
    if (m_watchdog.advance(period)) {
        // MCU reset: the motor drivers see PWM off, the firmware boots again.
        ++m_resets;
        m_watchdog.markReset();
        for (size_t w = 0; w < SimulatedDrive::kWheels; ++w) {
            m_drive.setWheelDuty(w, 0);
        }
        m_tickHung = false;
        m_mainHung = false;
        boot();
        return;
    }
    if (!m_tickHung) {
        m_firmware->controlTick();
    }
    if (!m_mainHung) {
        m_firmware->mainLoopService();
    }
}

void HostRobot::run(uint32_t ms)
{
    for (uint32_t t = 0; t + kControlPeriodMs <= ms; t += kControlPeriodMs) {
        step();
    }
}

} // namespace ssl::fw
