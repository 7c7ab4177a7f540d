#pragma once
// Robot -> station status report (type 0x81), sent every telemetry period.
// Body, 59 bytes:
//
//   0  u8   team
//   1  u8   robot_id
//   2  u16  last_sequence          sequence of the last valid RadioCommand
//   4  u32  uptime_ms              firmware time = control ticks x 2 ms  [ms]
//   8  u8   status                 kStatus* bits below
//   9  u8   hall_fault_mask        bit n: wheel n saw an invalid Hall transition
//                                  since the previous telemetry
//  10  i16  wheel_speed_dhz[4]     measured Hall frequency, signed     [0.1 Hz]
//  18  i16  wheel_setpoint_dhz[4]  speed-controller setpoint           [0.1 Hz]
//  26  i16  duty_steps[4]          PWM duty applied, -600..600 [duty steps]
//  34  u16  battery_mv             battery voltage                     [mV]
//  36  u8   kicker_v               kicker capacitor voltage            [V]
//  37  u8   hall_invalid[4]        invalid Hall transitions per wheel, wraps
//  41  u32  last_command_rx_ms     uptime when the last valid command arrived [ms]
//  45  u32  failsafe_trip_ms       uptime when the failsafe last engaged [ms]
//  49  u16  gains_sequence         sequence of the last accepted SetGains
//  51  u16  rx_frames_ok           XBee frames with a good checksum, wraps
//  53  u16  rx_frame_errors        XBee length/checksum/truncation errors, wraps
//  55  u16  rx_message_errors      envelope/body rejects (version, CRC, ...), wraps
//  57  u16  rx_garbage_bytes       bytes skipped while hunting for 0x7E, wraps
//
// Hall frequency f relates to motor speed as rpm = 60 f / 8 (thesis eq. 3.4).
#include "firmware/protocol/Message.h"
#include "firmware/protocol/RobotAddress.h"

#include <stdint.h>

namespace ssl::fw {

constexpr uint8_t kStatusFailsafe = 0x01;      // no valid command for the timeout: motors off
constexpr uint8_t kStatusHallFault = 0x02;     // some wheel: invalid transition this period
constexpr uint8_t kStatusStepTest = 0x04;      // an open-loop step test is running
constexpr uint8_t kStatusHalted = 0x08;        // last command had the halt flag
constexpr uint8_t kStatusWatchdogReset = 0x10; // the last reset was caused by the watchdog
constexpr uint8_t kStatusGainsRejected = 0x20; // the last SetGains was outside the stable region
constexpr uint8_t kStatusKickerReady = 0x40;   // capacitor charged enough to kick

struct Telemetry
{
    static constexpr MessageType kType = MessageType::Telemetry;
    static constexpr size_t kMinBodySize = 59;
    static constexpr size_t kMaxBodySize = 59;
    static constexpr size_t kWheels = 4;

    RobotAddress address;
    uint16_t lastSequence = 0;
    uint32_t uptimeMs = 0;
    uint8_t status = 0;
    uint8_t hallFaultMask = 0;
    int16_t wheelSpeedDeciHz[kWheels] = {0, 0, 0, 0};
    int16_t wheelSetpointDeciHz[kWheels] = {0, 0, 0, 0};
    int16_t dutySteps[kWheels] = {0, 0, 0, 0};
    uint16_t batteryMillivolts = 0;
    uint8_t kickerVolts = 0;
    uint8_t hallInvalidCount[kWheels] = {0, 0, 0, 0};
    uint32_t lastCommandRxMs = 0;
    uint32_t failsafeTripMs = 0;
    uint16_t gainsSequence = 0;
    uint16_t rxFramesOk = 0;
    uint16_t rxFrameErrors = 0;
    uint16_t rxMessageErrors = 0;
    uint16_t rxGarbageBytes = 0;

    constexpr void writeBody(ByteWriter& w) const
    {
        address.write(w);
        w.u16(lastSequence);
        w.u32(uptimeMs);
        w.u8(status);
        w.u8(hallFaultMask);
        for (int16_t v : wheelSpeedDeciHz) {
            w.i16(v);
        }
        for (int16_t v : wheelSetpointDeciHz) {
            w.i16(v);
        }
        for (int16_t v : dutySteps) {
            w.i16(v);
        }
        w.u16(batteryMillivolts);
        w.u8(kickerVolts);
        for (uint8_t v : hallInvalidCount) {
            w.u8(v);
        }
        w.u32(lastCommandRxMs);
        w.u32(failsafeTripMs);
        w.u16(gainsSequence);
        w.u16(rxFramesOk);
        w.u16(rxFrameErrors);
        w.u16(rxMessageErrors);
        w.u16(rxGarbageBytes);
    }

    static constexpr ParseStatus readBody(ByteReader& r, Telemetry& out)
    {
        Telemetry t;
        if (!RobotAddress::read(r, t.address)) {
            return ParseStatus::BadField;
        }
        t.lastSequence = r.u16();
        t.uptimeMs = r.u32();
        t.status = r.u8();
        t.hallFaultMask = r.u8();
        for (int16_t& v : t.wheelSpeedDeciHz) {
            v = r.i16();
        }
        for (int16_t& v : t.wheelSetpointDeciHz) {
            v = r.i16();
        }
        for (int16_t& v : t.dutySteps) {
            v = r.i16();
        }
        t.batteryMillivolts = r.u16();
        t.kickerVolts = r.u8();
        for (uint8_t& v : t.hallInvalidCount) {
            v = r.u8();
        }
        t.lastCommandRxMs = r.u32();
        t.failsafeTripMs = r.u32();
        t.gainsSequence = r.u16();
        t.rxFramesOk = r.u16();
        t.rxFrameErrors = r.u16();
        t.rxMessageErrors = r.u16();
        t.rxGarbageBytes = r.u16();
        out = t;
        return ParseStatus::Ok;
    }
};

static_assert(Telemetry::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);

} // namespace ssl::fw
