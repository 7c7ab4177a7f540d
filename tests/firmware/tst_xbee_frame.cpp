// XBee API frames against the worked examples of Digi's XBee/XBee-PRO
// ZigBee RF module manual (frame 0x10 "TxData0A", 0x90 "RxData", 0x8B).
#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"
#include "firmware/protocol/XBeeTransmitStatus.h"

#include <QtTest>

#include <cstring>
#include <vector>

using namespace ssl::fw;
using Bytes = std::vector<uint8_t>;

namespace {
const Bytes kDigiTransmitRequest = {0x7E, 0x00, 0x16, 0x10, 0x01, 0x00, 0x13, 0xA2, 0x00, 0x40, 0x0A, 0x01, 0x27,
                                    0xFF, 0xFE, 0x00, 0x00, 0x54, 0x78, 0x44, 0x61, 0x74, 0x61, 0x30, 0x41, 0x13};
const Bytes kDigiReceivePacket = {0x7E, 0x00, 0x12, 0x90, 0x00, 0x13, 0xA2, 0x00, 0x40, 0x52, 0x2B,
                                  0xAA, 0x7D, 0x84, 0x01, 0x52, 0x78, 0x44, 0x61, 0x74, 0x61, 0x0D};
const Bytes kDigiTransmitStatus = {0x7E, 0x00, 0x07, 0x8B, 0x01, 0x7D, 0x84, 0x00, 0x00, 0x01, 0x71};

const uint8_t* text(const char* s) { return reinterpret_cast<const uint8_t*>(s); }
} // namespace

class TestXBeeFrame : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void checksumRule()
    {
        // 0xFF - (sum of frame data & 0xFF): frame data 0x8B 01 7D 84 00 00 01 sums to
        // 0x18E -> 0x8E -> checksum 0x71 (the manual's value).
        const uint8_t data[] = {0x8B, 0x01, 0x7D, 0x84, 0x00, 0x00, 0x01};
        QCOMPARE(xbeeChecksum(data, sizeof data), uint8_t(0x71));
    }

    void encodeTransmitRequestMatchesManual()
    {
        XBeeTransmitRequest f;
        f.frameId = 0x01;
        f.destination64 = 0x0013A200400A0127ull;
        f.destination16 = 0xFFFE;
        f.broadcastRadius = 0;
        f.options = 0;
        f.rfData = text("TxData0A");
        f.rfLength = 8;
        Bytes out(64);
        out.resize(encodeTransmitRequest(f, out.data(), out.size()));
        QCOMPARE(out, kDigiTransmitRequest);
    }

    void decodeTransmitRequest()
    {
        XBeeTransmitRequest f;
        QVERIFY(ssl::fw::decodeTransmitRequest(kDigiTransmitRequest.data() + 3, 0x16, f));
        QCOMPARE(f.frameId, uint8_t(1));
        QCOMPARE(f.destination64, 0x0013A200400A0127ull);
        QCOMPARE(f.destination16, uint16_t(0xFFFE));
        QCOMPARE(f.rfLength, size_t(8));
        QVERIFY(std::memcmp(f.rfData, "TxData0A", 8) == 0);
        // wrong type / too short
        QVERIFY(!ssl::fw::decodeTransmitRequest(kDigiReceivePacket.data() + 3, 0x12, f));
        QVERIFY(!ssl::fw::decodeTransmitRequest(kDigiTransmitRequest.data() + 3, 13, f));
    }

    void receivePacketBothWays()
    {
        XBeeReceivePacket f;
        f.source64 = 0x0013A20040522BAAull;
        f.source16 = 0x7D84;
        f.options = 0x01;
        f.rfData = text("RxData");
        f.rfLength = 6;
        Bytes out(64);
        out.resize(encodeReceivePacket(f, out.data(), out.size()));
        QCOMPARE(out, kDigiReceivePacket);

        XBeeReceivePacket back;
        QVERIFY(decodeReceivePacket(kDigiReceivePacket.data() + 3, 0x12, back));
        QCOMPARE(back.source64, 0x0013A20040522BAAull);
        QCOMPARE(back.source16, uint16_t(0x7D84));
        QCOMPARE(back.options, uint8_t(0x01));
        QCOMPARE(back.rfLength, size_t(6));
        QVERIFY(std::memcmp(back.rfData, "RxData", 6) == 0);
        QVERIFY(!decodeReceivePacket(kDigiReceivePacket.data() + 3, 11, back));
        QVERIFY(!decodeReceivePacket(kDigiTransmitStatus.data() + 3, 7, back));
    }

    void transmitStatusBothWays()
    {
        XBeeTransmitStatus f;
        f.frameId = 1;
        f.destination16 = 0x7D84;
        f.retryCount = 0;
        f.deliveryStatus = 0;
        f.discoveryStatus = 1;
        Bytes out(16);
        out.resize(encodeTransmitStatus(f, out.data(), out.size()));
        QCOMPARE(out, kDigiTransmitStatus);
        XBeeTransmitStatus back;
        QVERIFY(decodeTransmitStatus(kDigiTransmitStatus.data() + 3, 7, back));
        QCOMPARE(back.destination16, uint16_t(0x7D84));
        QCOMPARE(back.discoveryStatus, uint8_t(1));
        QVERIFY(!decodeTransmitStatus(kDigiTransmitStatus.data() + 3, 6, back));
    }

    void encodeRejectsWhatDoesNotFit()
    {
        uint8_t rf[kXBeeMaxFrameData] = {};
        XBeeTransmitRequest f;
        f.rfData = rf;
        f.rfLength = kXBeeMaxFrameData - XBeeTransmitRequest::kHeaderSize; // exactly the maximum
        Bytes out(kXBeeMaxFrameData + kXBeeFrameOverhead);
        QCOMPARE(encodeTransmitRequest(f, out.data(), out.size()), kXBeeMaxFrameData + kXBeeFrameOverhead);
        f.rfLength += 1;
        QCOMPARE(encodeTransmitRequest(f, out.data(), out.size()), size_t(0));
        f.rfLength = 8;
        QCOMPARE(encodeTransmitRequest(f, out.data(), 8 + 14 + 3), size_t(0)); // cap one short
        QCOMPARE(encodeXBeeFrame(rf, 0, out.data(), out.size()), size_t(0));
        QCOMPARE(encodeXBeeFrame(rf, kXBeeMaxFrameData + 1, out.data(), out.size()), size_t(0));
    }
};

QTEST_APPLESS_MAIN(TestXBeeFrame)
#include "tst_xbee_frame.moc"
