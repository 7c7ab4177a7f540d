#pragma once
// The robot firmware application, register-free: it reaches the hardware
// only through hal/ interfaces, so the very same object runs on the MCU
// (ports/mps2-an386), in host tests and in the station's simulator
// (ports/host/HostRobot).
//
// Threading: controlTick() runs in the control interrupt every 2 ms and does
// all the work (radio in, failsafe, Hall, speed loops, PWM, telemetry out);
// mainLoopService() runs in the main loop and only refreshes the watchdog.
#include "firmware/core/CommandFailsafe.h"
#include "firmware/core/FirmwareConfig.h"
#include "firmware/core/HallSpeedEstimator.h"
#include "firmware/core/LoopWatchdog.h"
#include "firmware/core/RadioLink.h"
#include "firmware/core/SpeedController.h"
#include "firmware/core/StepTest.h"
#include "firmware/core/WheelMixer.h"
#include "firmware/hal/Adc.h"
#include "firmware/hal/HallCapture.h"
#include "firmware/hal/Kicker.h"
#include "firmware/hal/MotorPwm.h"
#include "firmware/hal/SerialPort.h"
#include "firmware/hal/TickSource.h"
#include "firmware/hal/Watchdog.h"
#include "firmware/protocol/Telemetry.h"

#include <stdint.h>

namespace ssl::fw {

struct FirmwareHal
{
    hal::MotorPwm& pwm;
    hal::HallCapture& hall;
    hal::SerialPort& radio;
    hal::TickSource& tick;
    hal::Watchdog& watchdog;
    hal::Adc& adc;
    hal::Kicker& kicker;
};

class RobotFirmware final : private RadioLinkListener
{
public:
    static constexpr int kWheels = 4;

    RobotFirmware(const FirmwareHal& hal, const FirmwareConfig& config = {});

    // Motors off, Hall history from the current lines, watchdog and tick started.
    void start();
    // Every kControlPeriodUs, from the tick interrupt.
    void controlTick();
    // As often as possible from the main loop.
    void mainLoopService() { m_loopWatchdog.mainLoopService(); }

    // --- introspection (tests, simulator) ---
    uint32_t uptimeMs() const { return m_uptimeMs; }
    bool failsafeEngaged() const { return m_failsafe.engaged(); }
    const CommandFailsafe& failsafe() const { return m_failsafe; }
    float setpointHz(int wheel) const { return m_setpointHz[wheel]; }
    float measuredHz(int wheel) const { return m_hallEstimators[wheel].hallHz(); }
    int16_t dutySteps(int wheel) const { return m_duty[wheel]; }
    const SpeedControllerGains& gains() const { return m_controllers[0].gains(); }
    const HallSpeedEstimator& hallEstimator(int wheel) const { return m_hallEstimators[wheel]; }
    const RadioLink& radio() const { return m_radio; }
    const StepTest& stepTest() const { return m_stepTest; }
    const WheelMixer& mixer() const { return m_mixer; }
    uint32_t kicksFired() const { return m_kicksFired; }
    uint32_t messagesForOtherRobots() const { return m_otherRobot; }
    // Fills a telemetry report as it would be sent now.
    Telemetry makeTelemetry();

private:
    void onRadioCommand(const RadioCommand& command) override;
    void onSetGains(const SetGains& gains) override;
    void onStepTestRequest(const StepTestRequest& request) override;
    void onStepTestResend(const StepTestResend& request) override;

    void processHall(uint16_t captureNow);
    void runSpeedLoops();
    void runKicker();
    void sendReports();
    void motorsOff();

    FirmwareHal m_hal;
    FirmwareConfig m_config;
    RadioLink m_radio;
    LoopWatchdog m_loopWatchdog;
    CommandFailsafe m_failsafe;
    WheelMixer m_mixer;
    HallSpeedEstimator m_hallEstimators[kWheels];
    SpeedController m_controllers[kWheels];
    StepTest m_stepTest;

    uint32_t m_uptimeMs = 0;
    float m_setpointHz[kWheels] = {0.0f, 0.0f, 0.0f, 0.0f};
    int16_t m_duty[kWheels] = {0, 0, 0, 0};
    int16_t m_dribblerDuty = 0;
    bool m_halted = false;
    uint32_t m_zeroSetpointTicks = 0; // consecutive ticks with all setpoints zero
    bool m_gainsRejected = false;
    uint16_t m_lastSequence = 0;
    uint16_t m_gainsSequence = 0;
    uint16_t m_kickSpeedMmPerS = 0;
    bool m_kickChip = false;
    bool m_kickArmed = true; // re-armed by a command with kick speed 0
    uint32_t m_kicksFired = 0;
    uint32_t m_otherRobot = 0;
    uint32_t m_lastTelemetryMs = 0;
    uint32_t m_reportedInvalid[kWheels] = {0, 0, 0, 0};
};

} // namespace ssl::fw
