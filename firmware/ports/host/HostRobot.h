#pragma once
// A whole robot on the host: the real RobotFirmware wired to simulated
// hardware (SimulatedDrive, SimulatedPower, HostSerial, HostWatchdog).
// Time is virtual: step() is one 2 ms control period. The test or the
// station's simulator plays the robot's XBee module on the serial side.
// A watchdog expiry resets the firmware (it is constructed afresh, and its
// telemetry then reports kStatusWatchdogReset).
#include "firmware/core/RobotFirmware.h"
#include "firmware/ports/host/HostSerial.h"
#include "firmware/ports/host/HostTickSource.h"
#include "firmware/ports/host/HostWatchdog.h"
#include "firmware/ports/host/SimulatedDrive.h"
#include "firmware/ports/host/SimulatedPower.h"

#include <stddef.h>
#include <stdint.h>
#include <optional>

namespace ssl::fw {

class HostRobot
{
public:
    explicit HostRobot(const FirmwareConfig& config = {}, const WheelPlantParams& plant = {});

    void step();
    void run(uint32_t ms);

    // Bytes the robot's XBee module outputs to the MCU (e.g. 0x90 frames).
    size_t deliver(const uint8_t* data, size_t length) { return m_serial.deliverToRobot(data, length); }
    // Bytes the firmware wrote to the module (0x10 frames).
    size_t take(uint8_t* out, size_t max) { return m_serial.takeFromRobot(out, max); }

    // Fault injection for watchdog tests.
    void hangControlTick(bool hung) { m_tickHung = hung; }
    void hangMainLoop(bool hung) { m_mainHung = hung; }

    RobotFirmware& firmware() { return *m_firmware; }
    const RobotFirmware& firmware() const { return *m_firmware; }
    SimulatedDrive& drive() { return m_drive; }
    const SimulatedDrive& drive() const { return m_drive; }
    SimulatedPower& power() { return m_power; }
    const SimulatedPower& power() const { return m_power; }
    HostWatchdog& watchdog() { return m_watchdog; }
    const HostWatchdog& watchdog() const { return m_watchdog; }
    HostSerial& serial() { return m_serial; }
    const FirmwareConfig& config() const { return m_config; }
    uint64_t timeUs() const { return m_timeUs; }
    uint32_t resets() const { return m_resets; }

private:
    void boot();

    FirmwareConfig m_config;
    SimulatedDrive m_drive;
    SimulatedPower m_power;
    HostSerial m_serial;
    HostTickSource m_tick;
    HostWatchdog m_watchdog;
    std::optional<RobotFirmware> m_firmware;
    uint64_t m_timeUs = 0;
    uint32_t m_resets = 0;
    bool m_tickHung = false;
    bool m_mainHung = false;
};

} // namespace ssl::fw
