#include "firmware/core/RobotFirmware.h"

#include "firmware/core/MotorUnits.h"

namespace ssl::fw {

namespace {

constexpr float kMillisPerUnit = 1000.0f; // mm/s -> m/s, mrad/s -> rad/s
constexpr size_t kEdgeBatch = 16;

float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

int16_t roundToInt16(float v)
{
    return static_cast<int16_t>(v >= 0.0f ? v + 0.5f : v - 0.5f);
}

} // namespace

RobotFirmware::RobotFirmware(const FirmwareHal& hal, const FirmwareConfig& config)
    : m_hal(hal)
    , m_config(config)
    , m_radio(hal.radio, *this)
    , m_loopWatchdog(hal.watchdog)
    , m_failsafe(config.failsafeTimeoutMs)
    , m_mixer(config.geometry)
    , m_hallEstimators{HallSpeedEstimator(config.hall), HallSpeedEstimator(config.hall),
                       HallSpeedEstimator(config.hall), HallSpeedEstimator(config.hall)}
    , m_controllers{SpeedController(config.gains), SpeedController(config.gains),
                    SpeedController(config.gains), SpeedController(config.gains)}
{
}

void RobotFirmware::start()
{
    motorsOff();
    const uint16_t now = m_hal.hall.captureNow();
    for (int w = 0; w < kWheels; ++w) {
        m_hallEstimators[w].reset(m_hal.hall.hallState(static_cast<size_t>(w)), now);
    }
    m_loopWatchdog.start(m_config.watchdogTimeoutMs);
    m_hal.tick.start(kControlPeriodUs);
}

void RobotFirmware::motorsOff()
{
    for (int w = 0; w < kWheels; ++w) {
        m_controllers[w].reset();
        m_duty[w] = 0;
        m_hal.pwm.setWheelDuty(static_cast<size_t>(w), 0);
    }
    m_hal.pwm.setDribblerDuty(0);
}

void RobotFirmware::controlTick()
{
    m_loopWatchdog.controlTickAlive();
    m_uptimeMs += kControlPeriodMs;
    m_radio.poll(m_uptimeMs);
    m_failsafe.update(m_uptimeMs);
    processHall(m_hal.hall.captureNow());
    runSpeedLoops();
    runKicker();
    sendReports();
}

void RobotFirmware::processHall(uint16_t captureNow)
{
    // Step-test samples fall every 1 ms, i.e. twice per control period: one
    // at the middle of the period just elapsed, one now. The capture queue
    // carries timestamps, so the middle sample is the estimate after exactly
    // the edges captured before that instant.
    const uint16_t halfPeriodCounts =
        static_cast<uint16_t>(m_config.hall.captureHz / 1000u * kStepTestSamplePeriodMs);
    const uint16_t midCount = static_cast<uint16_t>(captureNow - halfPeriodCounts);
    const bool sampling = m_stepTest.running();

    for (int w = 0; w < kWheels; ++w) {
        HallSpeedEstimator& estimator = m_hallEstimators[w];
        const bool sampleThis = sampling && m_stepTest.wheel() == w;
        bool midTaken = false;
        hal::HallEdge edges[kEdgeBatch];
        size_t n = 0;
        while ((n = m_hal.hall.drainEdges(static_cast<size_t>(w), edges, kEdgeBatch)) > 0) {
            for (size_t i = 0; i < n; ++i) {
                if (sampleThis && !midTaken && static_cast<int16_t>(edges[i].captureCount - midCount) > 0) {
                    m_stepTest.addSample(estimator.hallHz());
                    midTaken = true;
                }
                estimator.onEdge(edges[i].state, edges[i].captureCount);
            }
        }
        if (sampleThis && !midTaken) {
            m_stepTest.addSample(estimator.hallHz());
        }
        estimator.update(captureNow);
        if (sampleThis) {
            m_stepTest.addSample(estimator.hallHz());
        }
    }
}

void RobotFirmware::runSpeedLoops()
{
    if (m_stepTest.armed()) {
        m_controllers[m_stepTest.wheel()].reset(); // a closed-loop step starts from rest
        m_stepTest.begin(m_hallEstimators[m_stepTest.wheel()].hallHz());
    }
    const bool stepTest = m_stepTest.running();
    bool allZero = true;
    for (float sp : m_setpointHz)
        allZero = allZero && sp == 0.0f;
    m_zeroSetpointTicks = allZero ? m_zeroSetpointTicks + 1 : 0;
    const bool standstill = m_config.standstillAfterTicks != 0 && m_zeroSetpointTicks >= m_config.standstillAfterTicks;
    const bool off = !stepTest && (m_failsafe.engaged() || m_halted || standstill);
    for (int w = 0; w < kWheels; ++w) {
        if (stepTest && m_stepTest.closedLoop() && m_stepTest.wheel() == w) {
            m_controllers[w].update(m_stepTest.setpointHz(), m_hallEstimators[w].hallHz());
            m_duty[w] = m_controllers[w].dutySteps();
        } else if (stepTest) {
            m_controllers[w].reset();
            m_duty[w] = m_stepTest.dutyFor(static_cast<uint8_t>(w));
        } else if (off) {
            m_controllers[w].reset();
            m_duty[w] = 0;
        } else {
            m_controllers[w].update(m_setpointHz[w], m_hallEstimators[w].hallHz());
            m_duty[w] = m_controllers[w].dutySteps();
        }
        m_hal.pwm.setWheelDuty(static_cast<size_t>(w), m_duty[w]);
    }
    m_hal.pwm.setDribblerDuty((stepTest || off) ? 0 : m_dribblerDuty);
}

void RobotFirmware::runKicker()
{
    if (m_kickSpeedMmPerS == 0 || !m_kickArmed || m_failsafe.engaged() || m_halted) {
        return;
    }
    if (m_hal.adc.kickerVolts() < m_config.kickerReadyVolts) {
        return; // stays armed: fires as soon as the capacitor is charged
    }
    const float pulse = clampf(m_config.kickPulseUsPerMmPerS * static_cast<float>(m_kickSpeedMmPerS), 0.0f,
                               static_cast<float>(m_config.kickMaxPulseUs));
    m_hal.kicker.fire(static_cast<uint16_t>(pulse), m_kickChip);
    m_kickArmed = false;
    ++m_kicksFired;
}

void RobotFirmware::sendReports()
{
    m_stepTest.service();
    if (m_stepTest.chunkReady()) {
        m_radio.send(m_stepTest.chunk());
        m_stepTest.chunkTaken();
    }
    const uint32_t period =
        m_stepTest.active() ? m_config.telemetryPeriodDuringStepTestMs : m_config.telemetryPeriodMs;
    if (m_uptimeMs - m_lastTelemetryMs >= period) {
        m_lastTelemetryMs = m_uptimeMs;
        m_radio.send(makeTelemetry());
    }
}

Telemetry RobotFirmware::makeTelemetry()
{
    Telemetry t;
    t.address = m_config.address;
    t.lastSequence = m_lastSequence;
    t.uptimeMs = m_uptimeMs;
    uint8_t status = 0;
    if (m_failsafe.engaged()) {
        status |= kStatusFailsafe;
    }
    if (m_stepTest.active()) {
        status |= kStatusStepTest;
    }
    if (m_halted) {
        status |= kStatusHalted;
    }
    if (m_hal.watchdog.causedLastReset()) {
        status |= kStatusWatchdogReset;
    }
    if (m_gainsRejected) {
        status |= kStatusGainsRejected;
    }
    const uint16_t kickerVolts = m_hal.adc.kickerVolts();
    if (kickerVolts >= m_config.kickerReadyVolts) {
        status |= kStatusKickerReady;
    }
    for (int w = 0; w < kWheels; ++w) {
        const uint32_t invalid = m_hallEstimators[w].invalidTransitions();
        if (invalid != m_reportedInvalid[w]) {
            t.hallFaultMask = static_cast<uint8_t>(t.hallFaultMask | (1u << w));
            m_reportedInvalid[w] = invalid;
        }
        t.hallInvalidCount[w] = static_cast<uint8_t>(invalid & 0xFFu);
        t.wheelSpeedDeciHz[w] = hzToDeciHz(m_hallEstimators[w].hallHz());
        t.wheelSetpointDeciHz[w] = hzToDeciHz(m_setpointHz[w]);
        t.dutySteps[w] = m_duty[w];
    }
    if (t.hallFaultMask != 0) {
        status |= kStatusHallFault;
    }
    t.status = status;
    t.batteryMillivolts = m_hal.adc.batteryMillivolts();
    t.kickerVolts = static_cast<uint8_t>(kickerVolts > 255 ? 255 : kickerVolts);
    t.lastCommandRxMs = m_failsafe.lastCommandMs();
    t.failsafeTripMs = m_failsafe.tripMs();
    t.gainsSequence = m_gainsSequence;
    const XBeeParser& parser = m_radio.parser();
    t.rxFramesOk = static_cast<uint16_t>(parser.framesOk() & 0xFFFFu);
    t.rxFrameErrors = static_cast<uint16_t>(parser.frameErrors() & 0xFFFFu);
    t.rxMessageErrors = static_cast<uint16_t>(m_radio.messageErrors() & 0xFFFFu);
    t.rxGarbageBytes = static_cast<uint16_t>(parser.discardedBytes() & 0xFFFFu);
    return t;
}

void RobotFirmware::onRadioCommand(const RadioCommand& command)
{
    if (command.address != m_config.address) {
        ++m_otherRobot;
        return;
    }
    m_failsafe.commandReceived(m_uptimeMs);
    m_lastSequence = command.sequence;
    m_halted = command.halt();
    if (m_halted) {
        m_stepTest.abort();
        for (float& sp : m_setpointHz) {
            sp = 0.0f;
        }
        m_dribblerDuty = 0;
        m_kickSpeedMmPerS = 0;
        m_kickArmed = true;
        return;
    }
    if (command.mode == DriveMode::RobotVelocity) {
        m_mixer.hallSetpoints(static_cast<float>(command.vxMmPerS) / kMillisPerUnit,
                              static_cast<float>(command.vyMmPerS) / kMillisPerUnit,
                              static_cast<float>(command.omegaMradPerS) / kMillisPerUnit, m_setpointHz);
    } else {
        const float maxHz = m_config.geometry.maxHallHz;
        for (int w = 0; w < kWheels; ++w) {
            m_setpointHz[w] = clampf(motorRpmToHallHz(static_cast<float>(command.wheelRpm[w]),
                                                      m_config.geometry.polePairs),
                                     -maxHz, maxHz);
        }
    }
    const float dribbler = static_cast<float>(command.dribblerRpm) / static_cast<float>(m_config.dribblerMaxRpm);
    m_dribblerDuty = roundToInt16(clampf(dribbler, 0.0f, 1.0f) * static_cast<float>(kPwmMaxDutySteps));
    m_kickSpeedMmPerS = command.kickSpeedMmPerS;
    m_kickChip = (command.flags & kCommandFlagChipKick) != 0;
    if (m_kickSpeedMmPerS == 0) {
        m_kickArmed = true;
    }
}

void RobotFirmware::onSetGains(const SetGains& message)
{
    if (message.address != m_config.address) {
        ++m_otherRobot;
        return;
    }
    SpeedControllerGains gains;
    gains.kpDis = static_cast<float>(message.kpDisMicro) / kGainMicroScale;
    gains.kdDis = static_cast<float>(message.kdDisMicro) / kGainMicroScale;
    if (!SpeedController::gainsStable(gains)) {
        m_gainsRejected = true;
        return;
    }
    m_gainsRejected = false;
    m_gainsSequence = message.sequence;
    for (SpeedController& c : m_controllers) {
        c.setGains(gains);
    }
}

void RobotFirmware::onStepTestRequest(const StepTestRequest& request)
{
    if (request.address != m_config.address) {
        ++m_otherRobot;
        return;
    }
    m_stepTest.arm(request, m_config.address);
}

void RobotFirmware::onStepTestResend(const StepTestResend& request)
{
    if (request.address != m_config.address) {
        ++m_otherRobot;
        return;
    }
    m_stepTest.resend(request);
}

} // namespace ssl::fw
