#include "net/XBeeStationCodec.h"

#include "firmware/protocol/Message.h"
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <QtTest>

using namespace ssl;

namespace {

struct Captured final : fw::XBeeFrameHandler
{
    std::vector<fw::XBeeTransmitRequest> requests;
    std::vector<std::vector<uint8_t>> payloads;
    void onFrame(const uint8_t *data, size_t length) override
    {
        fw::XBeeTransmitRequest r;
        QVERIFY(fw::decodeTransmitRequest(data, length, r));
        payloads.emplace_back(r.rfData, r.rfData + r.rfLength);
        requests.push_back(r);
    }
};

std::vector<uint8_t> telemetryFrame(const fw::Telemetry &t)
{
    uint8_t rf[128];
    const size_t n = fw::serializeMessage(t, rf, sizeof rf);
    fw::XBeeReceivePacket p;
    p.source64 = 0x0013A20000000105ull;
    p.rfData = rf;
    p.rfLength = n;
    std::vector<uint8_t> out(200);
    out.resize(fw::encodeReceivePacket(p, out.data(), out.size()));
    return out;
}

} // namespace

class TestXBeeStationCodec : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void encodesCommandsInFirmwareUnits()
    {
        net::XBeeStationCodec codec([](RobotId id) { return 0x1000ull + static_cast<uint64_t>(id.id); });
        RobotCommand c;
        c.robot = {Team::Yellow, 5};
        c.vx_mps = 1.2345;   // → 1235 mm/s (rounded)
        c.vy_mps = -0.5;     // → −500 mm/s
        c.omega_radps = 3.0; // → 3000 mrad/s
        c.kickSpeed_mps = 4.0;
        c.chip = true;
        c.dribbler_rpm = 8000;
        Captured cap;
        fw::XBeeParser parser;
        auto bytes = codec.encode(c);
        parser.feed(bytes.data(), bytes.size(), cap);
        c.halt = true;
        bytes = codec.encode(c);
        parser.feed(bytes.data(), bytes.size(), cap);
        QCOMPARE(cap.requests.size(), size_t(2));
        QCOMPARE(cap.requests[0].destination64, 0x1005ull);
        fw::RadioCommand m;
        QCOMPARE(fw::parseMessage(cap.payloads[0].data(), cap.payloads[0].size(), m), fw::ParseStatus::Ok);
        QCOMPARE(m.address.team, fw::TeamColor::Yellow);
        QCOMPARE(int(m.address.robotId), 5);
        QCOMPARE(int(m.vxMmPerS), 1235);
        QCOMPARE(int(m.vyMmPerS), -500);
        QCOMPARE(int(m.omegaMradPerS), 3000);
        QCOMPARE(int(m.kickSpeedMmPerS), 4000);
        QCOMPARE(int(m.dribblerRpm), 8000);
        QVERIFY(m.flags & fw::kCommandFlagChipKick);
        QVERIFY(!(m.flags & fw::kCommandFlagHalt));
        fw::RadioCommand second;
        QCOMPARE(fw::parseMessage(cap.payloads[1].data(), cap.payloads[1].size(), second), fw::ParseStatus::Ok);
        QCOMPARE(int(second.sequence), int(m.sequence) + 1); // per-robot sequence
        QVERIFY(second.flags & fw::kCommandFlagHalt);
    }

    void decodesTelemetryAndCountsGarbage()
    {
        net::XBeeStationCodec codec([](RobotId) { return 0ull; });
        fw::Telemetry t;
        t.address.team = fw::TeamColor::Yellow;
        t.address.robotId = 5;
        t.status = fw::kStatusFailsafe;
        t.wheelSpeedDeciHz[2] = -1234;
        std::vector<uint8_t> stream{0x11, 0x22, 0x7E, 0x00, 0x02, 0x90, 0x00, 0x00}; // garbage and a bad frame
        const auto good = telemetryFrame(t);
        stream.insert(stream.end(), good.begin(), good.end());
        auto corrupt = good;
        corrupt[corrupt.size() - 4] ^= 0x40; // inside the message: its CRC fails
        corrupt.back() = static_cast<uint8_t>(corrupt.back() - 0x40); // keep the XBee checksum right
        stream.insert(stream.end(), corrupt.begin(), corrupt.end());
        // Fed in two pieces, split inside a frame.
        auto a = codec.decode(stream.data(), 20, 1.5);
        auto b = codec.decode(stream.data() + 20, stream.size() - 20, 1.6);
        a.insert(a.end(), b.begin(), b.end());
        QCOMPARE(a.size(), size_t(1));
        QCOMPARE(a[0].robot, (RobotId{Team::Yellow, 5}));
        QVERIFY(a[0].failsafe());
        QCOMPARE(int(a[0].report.wheelSpeedDeciHz[2]), -1234);
        QCOMPARE(a[0].receivedAt_s, 1.6);
        QVERIFY(codec.badFrames() >= 1);
        QCOMPARE(codec.badMessages(), std::uint64_t(1));
    }
};

QTEST_APPLESS_MAIN(TestXBeeStationCodec)
#include "tst_xbeestationcodec.moc"
