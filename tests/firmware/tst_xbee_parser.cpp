// XBeeParser: valid frames, every error path, resynchronisation after
// garbage and after false delimiters, bounded buffering.
#include "firmware/protocol/XBeeParser.h"

#include <QtTest>

#include <vector>

using namespace ssl::fw;
using Bytes = std::vector<uint8_t>;

namespace {

const Bytes kTxRequest = {0x7E, 0x00, 0x16, 0x10, 0x01, 0x00, 0x13, 0xA2, 0x00, 0x40, 0x0A, 0x01, 0x27,
                          0xFF, 0xFE, 0x00, 0x00, 0x54, 0x78, 0x44, 0x61, 0x74, 0x61, 0x30, 0x41, 0x13};
const Bytes kRxPacket = {0x7E, 0x00, 0x12, 0x90, 0x00, 0x13, 0xA2, 0x00, 0x40, 0x52, 0x2B,
                         0xAA, 0x7D, 0x84, 0x01, 0x52, 0x78, 0x44, 0x61, 0x74, 0x61, 0x0D};
const Bytes kTxStatus = {0x7E, 0x00, 0x07, 0x8B, 0x01, 0x7D, 0x84, 0x00, 0x00, 0x01, 0x71};

struct Recorder final : XBeeFrameHandler
{
    std::vector<Bytes> frames;
    std::vector<XBeeParseError> errors;
    void onFrame(const uint8_t* data, size_t length) override { frames.emplace_back(data, data + length); }
    void onError(XBeeParseError e) override { errors.push_back(e); }
};

Bytes frameData(const Bytes& frame) { return Bytes(frame.begin() + 3, frame.end() - 1); }

Bytes cat(std::initializer_list<Bytes> parts)
{
    Bytes out;
    for (const Bytes& p : parts) {
        out.insert(out.end(), p.begin(), p.end());
    }
    return out;
}

void feedAll(XBeeParser& p, const Bytes& b, Recorder& r)
{
    for (uint8_t byte : b) {
        p.feed(byte, r);
        QVERIFY(p.buffered() <= XBeeParser::kCapacity);
    }
}

} // namespace

class TestXBeeParser : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void singleFrameByteByByte()
    {
        XBeeParser p;
        Recorder r;
        for (size_t i = 0; i + 1 < kRxPacket.size(); ++i) {
            p.feed(kRxPacket[i], r);
            QVERIFY(r.frames.empty());
        }
        p.feed(kRxPacket.back(), r);
        QCOMPARE(r.frames.size(), size_t(1));
        QCOMPARE(r.frames[0], frameData(kRxPacket));
        QVERIFY(r.errors.empty());
        QVERIFY(p.idle());
        QCOMPARE(p.framesOk(), 1u);
    }

    void backToBack()
    {
        XBeeParser p;
        Recorder r;
        feedAll(p, cat({kTxRequest, kRxPacket, kTxStatus}), r);
        QCOMPARE(r.frames.size(), size_t(3));
        QCOMPARE(r.frames[0][0], uint8_t(0x10));
        QCOMPARE(r.frames[1][0], uint8_t(0x90));
        QCOMPARE(r.frames[2][0], uint8_t(0x8B));
        QCOMPARE(p.discardedBytes(), 0u);
    }

    void garbageBeforeAndBetween()
    {
        XBeeParser p;
        Recorder r;
        const Bytes garbage1 = {0x00, 0xFF, 0x13, 0x7D};
        const Bytes garbage2 = {0x55, 0xAA, 0x01};
        feedAll(p, cat({garbage1, kRxPacket, garbage2, kTxStatus}), r);
        QCOMPARE(r.frames.size(), size_t(2));
        QCOMPARE(p.discardedBytes(), 7u);
        QVERIFY(r.errors.empty());
    }

    void badChecksumThenGoodFrame()
    {
        XBeeParser p;
        Recorder r;
        Bytes bad = kRxPacket;
        bad.back() ^= 0x01;
        feedAll(p, cat({bad, kTxStatus}), r);
        QCOMPARE(r.frames.size(), size_t(1));
        QCOMPARE(r.frames[0], frameData(kTxStatus));
        QCOMPARE(r.errors.size(), size_t(1));
        QCOMPARE(r.errors[0], XBeeParseError::BadChecksum);
        QCOMPARE(p.checksumErrors(), 1u);
        // the failed frame's bytes after its delimiter were rescanned and skipped
        QCOMPARE(p.discardedBytes(), static_cast<uint32_t>(kRxPacket.size() - 1));
    }

    void corruptedDataByte()
    {
        XBeeParser p;
        Recorder r;
        Bytes bad = kTxRequest;
        bad[20] ^= 0x10;
        feedAll(p, bad, r);
        QVERIFY(r.frames.empty());
        QCOMPARE(p.checksumErrors(), 1u);
    }

    void lengthOutOfRange_data()
    {
        QTest::addColumn<int>("hi");
        QTest::addColumn<int>("lo");
        QTest::newRow("zero") << 0x00 << 0x00;
        QTest::newRow("max + 1") << 0x00 << int(kXBeeMaxFrameData + 1);
        QTest::newRow("0x0100") << 0x01 << 0x00;
        QTest::newRow("0xFFFF") << 0xFF << 0xFF;
    }
    void lengthOutOfRange()
    {
        QFETCH(int, hi);
        QFETCH(int, lo);
        XBeeParser p;
        Recorder r;
        feedAll(p, {0x7E, static_cast<uint8_t>(hi), static_cast<uint8_t>(lo)}, r);
        QCOMPARE(r.errors.size(), size_t(1));
        QCOMPARE(r.errors[0], XBeeParseError::LengthOutOfRange);
        QCOMPARE(p.lengthErrors(), 1u);
        QVERIFY(p.idle()); // nothing waits for a length the wire made up
        feedAll(p, kTxStatus, r);
        QCOMPARE(r.frames.size(), size_t(1));
    }

    void maximumLengthAccepted()
    {
        Bytes data(kXBeeMaxFrameData, 0x42);
        data[0] = 0x90;
        Bytes frame(kXBeeMaxFrameData + kXBeeFrameOverhead);
        frame.resize(encodeXBeeFrame(data.data(), data.size(), frame.data(), frame.size()));
        QCOMPARE(frame.size(), kXBeeMaxFrameData + 4);
        XBeeParser p;
        Recorder r;
        feedAll(p, frame, r);
        QCOMPARE(r.frames.size(), size_t(1));
        QCOMPARE(r.frames[0], data);
    }

    void delimiterInsideDataIsData()
    {
        // API mode 1 does not escape 0x7E; a frame carrying it is still one frame.
        const Bytes data = {0x90, 0x7E, 0x7E, 0x00, 0x03, 0x7E};
        Bytes frame(16);
        frame.resize(encodeXBeeFrame(data.data(), data.size(), frame.data(), frame.size()));
        XBeeParser p;
        Recorder r;
        feedAll(p, frame, r);
        QCOMPARE(r.frames.size(), size_t(1));
        QCOMPARE(r.frames[0], data);
        QVERIFY(r.errors.empty());
    }

    void falseDelimiterInGarbageDoesNotSwallowFrame()
    {
        // "7E 00 0A" in garbage announces 10 bytes; the real frame that follows
        // is read as that frame's data, its checksum fails, and the rescan from
        // the byte after the false 0x7E finds the real frame.
        XBeeParser p;
        Recorder r;
        feedAll(p, cat({{0x7E, 0x00, 0x0A, 0x01}, kRxPacket}), r);
        QCOMPARE(r.errors.size(), size_t(1));
        QCOMPARE(r.errors[0], XBeeParseError::BadChecksum);
        QCOMPARE(r.frames.size(), size_t(1));
        QCOMPARE(r.frames[0], frameData(kRxPacket));
        QCOMPARE(p.discardedBytes(), 3u); // 00 0A 01
    }

    void truncatedFrameFollowedByFrame()
    {
        // The first frame lost its tail on the wire; the next frame arrives at once.
        XBeeParser p;
        Recorder r;
        const Bytes head(kTxRequest.begin(), kTxRequest.begin() + 10);
        feedAll(p, cat({head, kRxPacket, kTxStatus}), r);
        // kTxRequest announced 22 bytes: it ends inside kRxPacket, fails, and
        // the rescan recovers both following frames.
        QCOMPARE(r.frames.size(), size_t(2));
        QCOMPARE(r.frames[0], frameData(kRxPacket));
        QCOMPARE(r.frames[1], frameData(kTxStatus));
        QCOMPARE(p.frameErrors(), 1u);
    }

    void abortAfterIdle()
    {
        XBeeParser p;
        Recorder r;
        const Bytes head(kRxPacket.begin(), kRxPacket.begin() + 8);
        feedAll(p, head, r);
        QVERIFY(!p.idle());
        p.abortFrame(r);
        QCOMPARE(r.errors.size(), size_t(1));
        QCOMPARE(r.errors[0], XBeeParseError::Truncated);
        QCOMPARE(p.truncatedFrames(), 1u);
        QVERIFY(p.idle());
        p.abortFrame(r); // nothing buffered: no error
        QCOMPARE(r.errors.size(), size_t(1));
        feedAll(p, kTxStatus, r);
        QCOMPARE(r.frames.size(), size_t(1));
    }

    void flushRescansNestedCandidates()
    {
        // Two partial frames; flush drops both and leaves the parser idle.
        XBeeParser p;
        Recorder r;
        feedAll(p, {0x7E, 0x00, 0x20, 0x11, 0x7E, 0x00, 0x05, 0x22}, r);
        p.flush(r);
        QVERIFY(p.idle());
        QCOMPARE(p.truncatedFrames(), 2u);
    }

    void randomNoiseIsBoundedAndFramesSurvive()
    {
        // Deterministic noise (LCG), including many 0x7E, interleaved with
        // valid frames. Memory stays bounded and the great majority of frames
        // are recovered (a false candidate only loses a frame if its random
        // checksum happens to match, ~1/256 per candidate).
        XBeeParser p;
        Recorder r;
        uint32_t state = 12345;
        auto next = [&state]() {
            state = state * 1664525u + 1013904223u;
            return static_cast<uint8_t>(state >> 24);
        };
        const int frames = 500;
        for (int i = 0; i < frames; ++i) {
            const int noise = next() % 40;
            for (int k = 0; k < noise; ++k) {
                uint8_t b = next();
                if (b < 16) {
                    b = 0x7E;
                }
                p.feed(b, r);
                QVERIFY(p.buffered() <= XBeeParser::kCapacity);
            }
            feedAll(p, kTxStatus, r);
        }
        p.flush(r);
        int found = 0;
        for (const Bytes& f : r.frames) {
            found += f == frameData(kTxStatus) ? 1 : 0;
        }
        QVERIFY2(found >= frames * 95 / 100, qPrintable(QString::number(found)));
    }
};

QTEST_APPLESS_MAIN(TestXBeeParser)
#include "tst_xbee_parser.moc"
