// Wire format: byte layouts written out by hand from the tables in the
// protocol headers (CRC bytes from Python's binascii.crc_hqx(data, 0xFFFF)),
// round trips, and every rejection path of the envelope and the bodies.
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestChunk.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"
#include "firmware/protocol/Telemetry.h"

#include <QtTest>

#include <vector>

using namespace ssl::fw;
using Bytes = std::vector<uint8_t>;

Q_DECLARE_METATYPE(ParseStatus)

namespace {

template <class T>
Bytes serialize(const T& m)
{
    Bytes out(kMaxRfPayload);
    out.resize(serializeMessage(m, out.data(), out.size()));
    return out;
}

// Re-seal a modified message with a correct CRC (to reach the checks behind it).
void reseal(Bytes& b)
{
    const uint16_t crc = crc16CcittFalse(b.data(), b.size() - 2);
    b[b.size() - 2] = static_cast<uint8_t>(crc & 0xFF);
    b[b.size() - 1] = static_cast<uint8_t>(crc >> 8);
}

RadioCommand sampleCommand()
{
    RadioCommand c;
    c.address = {TeamColor::Yellow, 5};
    c.sequence = 0x1234;
    c.mode = DriveMode::WheelSpeeds;
    c.flags = kCommandFlagChipKick;
    c.vxMmPerS = -1;
    c.vyMmPerS = 0x0102;
    c.omegaMradPerS = -300;
    c.wheelRpm[0] = 1500;
    c.wheelRpm[1] = -1500;
    c.wheelRpm[2] = 0;
    c.wheelRpm[3] = 32767;
    c.kickSpeedMmPerS = 6500;
    c.dribblerRpm = 3000;
    return c;
}

} // namespace

class TestWireFormat : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sizes()
    {
        static_assert(RadioCommand::kMaxBodySize == 24);
        static_assert(SetGains::kMaxBodySize == 12);
        static_assert(StepTestRequest::kMinBodySize == 9);  // open loop: the original layout
        static_assert(StepTestRequest::kMaxBodySize == 12); // + mode, setpoint
        static_assert(StepTestResend::kMaxBodySize == 8);
        static_assert(Telemetry::kMaxBodySize == 59);
        static_assert(StepTestChunk::kMaxBodySize == 76);
        QCOMPARE(serialize(sampleCommand()).size(), size_t(28));
        QCOMPARE(serialize(Telemetry{}).size(), size_t(63));
        QVERIFY(StepTestChunk::kMaxBodySize + kEnvelopeOverhead <= kMaxRfPayload);
    }

    void commandLayout()
    {
        const Bytes expected = {
            0x01, 0x01,                   // version 1, type RobotCommand
            0x01, 0x05,                   // yellow, robot 5
            0x34, 0x12,                   // sequence 0x1234 LE
            0x01, 0x02,                   // mode wheel speeds, flags chip
            0xFF, 0xFF,                   // vx -1 mm/s
            0x02, 0x01,                   // vy 0x0102
            0xD4, 0xFE,                   // omega -300 = 0xFED4
            0xDC, 0x05, 0x24, 0xFA,       // 1500, -1500 rpm
            0x00, 0x00, 0xFF, 0x7F,       // 0, 32767 rpm
            0x64, 0x19,                   // kick 6500 mm/s
            0xB8, 0x0B,                   // dribbler 3000 rpm
            0x7C, 0x9B,                   // CRC-16/CCITT-FALSE 0x9B7C, LE
        };
        QCOMPARE(serialize(sampleCommand()), expected);

        RadioCommand parsed;
        QCOMPARE(parseMessage(expected.data(), expected.size(), parsed), ParseStatus::Ok);
        QCOMPARE(parsed.address.team, TeamColor::Yellow);
        QCOMPARE(parsed.address.robotId, uint8_t(5));
        QCOMPARE(parsed.sequence, uint16_t(0x1234));
        QCOMPARE(parsed.mode, DriveMode::WheelSpeeds);
        QCOMPARE(parsed.flags, kCommandFlagChipKick);
        QCOMPARE(parsed.vxMmPerS, int16_t(-1));
        QCOMPARE(parsed.vyMmPerS, int16_t(258));
        QCOMPARE(parsed.omegaMradPerS, int16_t(-300));
        QCOMPARE(parsed.wheelRpm[1], int16_t(-1500));
        QCOMPARE(parsed.wheelRpm[3], int16_t(32767));
        QCOMPARE(parsed.kickSpeedMmPerS, uint16_t(6500));
        QCOMPARE(parsed.dribblerRpm, uint16_t(3000));
        QVERIFY(!parsed.halt());
    }

    void setGainsLayout()
    {
        SetGains g;
        g.address = {TeamColor::Blue, 3};
        g.sequence = 7;
        g.kpDisMicro = 210000; // Kp_dis = 0.21 -> 0x00033450
        g.kdDisMicro = 4000;   // Kd_dis = 0.004 -> 0x00000FA0
        const Bytes expected = {0x01, 0x02, 0x00, 0x03, 0x07, 0x00, 0x50, 0x34, 0x03, 0x00,
                                0xA0, 0x0F, 0x00, 0x00, 0x45, 0x67};
        QCOMPARE(serialize(g), expected);
        SetGains back;
        QCOMPARE(parseMessage(expected.data(), expected.size(), back), ParseStatus::Ok);
        QCOMPARE(back.kpDisMicro, 210000);
        QCOMPARE(back.kdDisMicro, 4000);
    }

    void stepTestRequestLayout()
    {
        StepTestRequest r;
        r.address = {TeamColor::Blue, 2};
        r.sequence = 9;
        r.wheel = 2;
        r.dutySteps = 600;
        r.sampleCount = 300;
        const Bytes expected = {0x01, 0x03, 0x00, 0x02, 0x09, 0x00, 0x02, 0x58, 0x02, 0x2C, 0x01, 0x52, 0x90};
        QCOMPARE(serialize(r), expected);
    }

    void closedLoopStepRequestLayout()
    {
        StepTestRequest r;
        r.address = {TeamColor::Blue, 2};
        r.sequence = 9;
        r.wheel = 1;
        r.sampleCount = 300;
        r.mode = StepTestMode::ClosedLoop;
        r.setpointDeciHz = 2000; // 200 Hz
        const Bytes b = serialize(r);
        QCOMPARE(b.size(), size_t(2 + 12 + 2));
        // body bytes 9..11: mode 1, setpoint 2000 = 0x07D0 LE
        QCOMPARE(b[2 + 9], uint8_t(0x01));
        QCOMPARE(b[2 + 10], uint8_t(0xD0));
        QCOMPARE(b[2 + 11], uint8_t(0x07));
        StepTestRequest back;
        QCOMPARE(parseMessage(b.data(), b.size(), back), ParseStatus::Ok);
        QVERIFY(back.closedLoop());
        QCOMPARE(back.setpointDeciHz, int16_t(2000));
        // a duty in closed loop, a setpoint past 540 Hz, an unknown mode: refused
        StepTestRequest bad = r;
        bad.dutySteps = 100;
        Bytes bb = serialize(bad);
        QCOMPARE(parseMessage(bb.data(), bb.size(), back), ParseStatus::BadField);
        bad = r;
        bad.setpointDeciHz = 5401;
        bb = serialize(bad);
        QCOMPARE(parseMessage(bb.data(), bb.size(), back), ParseStatus::BadField);
        bb = serialize(r);
        bb[2 + 9] = 2;
        reseal(bb);
        QCOMPARE(parseMessage(bb.data(), bb.size(), back), ParseStatus::BadField);
    }

    void stepTestResendLayout()
    {
        StepTestResend r;
        r.address = {TeamColor::Yellow, 4};
        r.sequence = 0x0102;
        r.firstSample = 64;
        r.count = 32;
        const Bytes b = serialize(r);
        const Bytes head = {0x01, 0x04, 0x01, 0x04, 0x02, 0x01, 0x40, 0x00, 0x20, 0x00};
        QCOMPARE(Bytes(b.begin(), b.begin() + 10), head);
        StepTestResend back;
        QCOMPARE(parseMessage(b.data(), b.size(), back), ParseStatus::Ok);
        QCOMPARE(back.firstSample, uint16_t(64));
        r.count = 0;
        const Bytes zero = serialize(r);
        QCOMPARE(parseMessage(zero.data(), zero.size(), back), ParseStatus::BadField);
    }

    void telemetryOffsets()
    {
        Telemetry t;
        t.address = {TeamColor::Yellow, 15};
        t.lastSequence = 0xBEEF;
        t.uptimeMs = 0x01020304;
        t.status = kStatusFailsafe | kStatusHallFault;
        t.wheelSpeedDeciHz[0] = -5;
        t.wheelSetpointDeciHz[3] = 2000;
        t.dutySteps[1] = -600;
        t.batteryMillivolts = 16200;
        t.kickerVolts = 200;
        t.hallInvalidCount[2] = 9;
        t.lastCommandRxMs = 1000;
        t.failsafeTripMs = 1100;
        t.gainsSequence = 3;
        t.rxFramesOk = 1;
        t.rxFrameErrors = 2;
        t.rxMessageErrors = 3;
        t.rxGarbageBytes = 0xABCD;
        const Bytes b = serialize(t);
        QCOMPARE(b.size(), size_t(63));
        const size_t o = kEnvelopeHeaderSize; // body offset in the payload
        QCOMPARE(b[0], uint8_t(1));
        QCOMPARE(b[1], uint8_t(0x81));
        QCOMPARE(b[o + 0], uint8_t(1));
        QCOMPARE(b[o + 1], uint8_t(15));
        QCOMPARE(b[o + 2], uint8_t(0xEF));
        QCOMPARE(b[o + 3], uint8_t(0xBE));
        QCOMPARE(b[o + 4], uint8_t(0x04));
        QCOMPARE(b[o + 7], uint8_t(0x01));
        QCOMPARE(b[o + 8], uint8_t(0x03));
        QCOMPARE(b[o + 10], uint8_t(0xFB)); // -5 = 0xFFFB
        QCOMPARE(b[o + 11], uint8_t(0xFF));
        QCOMPARE(b[o + 24], uint8_t(0xD0)); // setpoint[3] 2000 = 0x07D0 at 18 + 6
        QCOMPARE(b[o + 25], uint8_t(0x07));
        QCOMPARE(b[o + 28], uint8_t(0xA8)); // duty[1] -600 = 0xFDA8 at 26 + 2
        QCOMPARE(b[o + 29], uint8_t(0xFD));
        QCOMPARE(b[o + 34], uint8_t(0x48)); // 16200 mV = 0x3F48
        QCOMPARE(b[o + 35], uint8_t(0x3F));
        QCOMPARE(b[o + 36], uint8_t(200));
        QCOMPARE(b[o + 39], uint8_t(9));    // hall_invalid[2] at 37 + 2
        QCOMPARE(b[o + 41], uint8_t(0xE8)); // 1000 = 0x03E8
        QCOMPARE(b[o + 42], uint8_t(0x03));
        QCOMPARE(b[o + 45], uint8_t(0x4C)); // 1100 = 0x044C
        QCOMPARE(b[o + 49], uint8_t(3));
        QCOMPARE(b[o + 51], uint8_t(1));
        QCOMPARE(b[o + 53], uint8_t(2));
        QCOMPARE(b[o + 55], uint8_t(3));
        QCOMPARE(b[o + 57], uint8_t(0xCD));
        QCOMPARE(b[o + 58], uint8_t(0xAB));

        Telemetry back;
        QCOMPARE(parseMessage(b.data(), b.size(), back), ParseStatus::Ok);
        QCOMPARE(back.uptimeMs, t.uptimeMs);
        QCOMPARE(back.dutySteps[1], int16_t(-600));
        QCOMPARE(back.rxGarbageBytes, uint16_t(0xABCD));
        QCOMPARE(back.failsafeTripMs, uint32_t(1100));
    }

    void stepChunkVariableLength()
    {
        StepTestChunk c;
        c.address = {TeamColor::Blue, 1};
        c.sequence = 4;
        c.wheel = 3;
        c.dutySteps = -600;
        c.totalSamples = 100;
        c.firstSample = 96;
        c.count = 3;
        c.hallDeciHz[0] = 1;
        c.hallDeciHz[1] = -2;
        c.hallDeciHz[2] = 5400;
        const Bytes b = serialize(c);
        QCOMPARE(b.size(), size_t(4 + 12 + 6));
        QCOMPARE(b[2 + 11], uint8_t(3));    // count
        QCOMPARE(b[2 + 16], uint8_t(0x18)); // 5400 = 0x1518
        QCOMPARE(b[2 + 17], uint8_t(0x15));
        StepTestChunk back;
        QCOMPARE(parseMessage(b.data(), b.size(), back), ParseStatus::Ok);
        QCOMPARE(back.count, uint8_t(3));
        QCOMPARE(back.hallDeciHz[1], int16_t(-2));
        QCOMPARE(back.firstSample, uint16_t(96));

        // count says 3, body carries 2 samples
        Bytes shortBody(b.begin(), b.end() - 4);
        shortBody.push_back(0);
        shortBody.push_back(0);
        reseal(shortBody);
        QCOMPARE(parseMessage(shortBody.data(), shortBody.size(), back), ParseStatus::BadLength);

        Bytes bad = b;
        bad[2 + 11] = 0; // count 0
        reseal(bad);
        QCOMPARE(parseMessage(bad.data(), bad.size(), back), ParseStatus::BadField);
        bad = b;
        bad[2 + 9] = 98; // first 98 + 3 > total 100
        reseal(bad);
        QCOMPARE(parseMessage(bad.data(), bad.size(), back), ParseStatus::BadField);
    }

    void envelopeErrors()
    {
        const Bytes good = serialize(sampleCommand());
        RadioCommand c;
        QCOMPARE(parseMessage(good.data(), 3, c), ParseStatus::TooShort);
        QCOMPARE(parseMessage(nullptr, 0, c), ParseStatus::TooShort);

        Bytes b = good;
        b[0] = 2; // version 2, CRC fixed so the version check is what fails
        reseal(b);
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadVersion);

        b = good;
        b[10] ^= 0x01; // one bit flipped in vy
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadCrc);
        b = good;
        b.back() ^= 0x80; // CRC byte itself
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadCrc);

        Telemetry t;
        QCOMPARE(parseMessage(good.data(), good.size(), t), ParseStatus::WrongType);

        b = good;
        b.insert(b.end() - 2, 0x00); // one extra body byte
        reseal(b);
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadLength);
        b = good;
        b.erase(b.end() - 3); // one body byte short
        reseal(b);
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadLength);
    }

    void commandFieldErrors_data()
    {
        QTest::addColumn<int>("offset");
        QTest::addColumn<int>("value");
        QTest::newRow("team 2") << 2 << 2;
        QTest::newRow("robot 16") << 3 << 16;
        QTest::newRow("mode 2") << 6 << 2;
        QTest::newRow("reserved flag 0x04") << 7 << 0x04;
        QTest::newRow("reserved flag 0x80") << 7 << 0x83;
    }
    void commandFieldErrors()
    {
        QFETCH(int, offset);
        QFETCH(int, value);
        Bytes b = serialize(sampleCommand());
        b[static_cast<size_t>(offset)] = static_cast<uint8_t>(value);
        reseal(b);
        RadioCommand c;
        c.sequence = 42;
        QCOMPARE(parseMessage(b.data(), b.size(), c), ParseStatus::BadField);
        QCOMPARE(c.sequence, uint16_t(42)); // output untouched on failure
    }

    void stepRequestFieldErrors_data()
    {
        QTest::addColumn<int>("wheel");
        QTest::addColumn<int>("duty");
        QTest::addColumn<int>("samples");
        QTest::addColumn<bool>("ok");
        QTest::newRow("nominal") << 0 << 600 << 1000 << true;
        QTest::newRow("reverse") << 3 << -600 << 1 << true;
        QTest::newRow("wheel 4") << 4 << 100 << 10 << false;
        QTest::newRow("duty 601") << 0 << 601 << 10 << false;
        QTest::newRow("duty -601") << 0 << -601 << 10 << false;
        QTest::newRow("0 samples") << 0 << 100 << 0 << false;
        QTest::newRow("1001 samples") << 0 << 100 << 1001 << false;
    }
    void stepRequestFieldErrors()
    {
        QFETCH(int, wheel);
        QFETCH(int, duty);
        QFETCH(int, samples);
        QFETCH(bool, ok);
        StepTestRequest r;
        r.wheel = static_cast<uint8_t>(wheel);
        r.dutySteps = static_cast<int16_t>(duty);
        r.sampleCount = static_cast<uint16_t>(samples);
        const Bytes b = serialize(r);
        StepTestRequest back;
        QCOMPARE(parseMessage(b.data(), b.size(), back), ok ? ParseStatus::Ok : ParseStatus::BadField);
    }

    void serializeIntoSmallBuffer()
    {
        uint8_t small[27];
        QCOMPARE(serializeMessage(sampleCommand(), small, sizeof small), size_t(0));
        uint8_t exact[28];
        QCOMPARE(serializeMessage(sampleCommand(), exact, sizeof exact), size_t(28));
    }

    void statusNames()
    {
        QCOMPARE(QString(parseStatusName(ParseStatus::BadCrc)), QString("bad CRC"));
    }
};

QTEST_APPLESS_MAIN(TestWireFormat)
#include "tst_wire_format.moc"
