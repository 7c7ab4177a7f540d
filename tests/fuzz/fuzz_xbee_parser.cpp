// libFuzzer target: the robot's whole receive path. Arbitrary bytes go
// through XBeeParser (byte at a time, with inter-byte timeouts the input
// chooses) and every delivered frame through all frame decoders, the message
// envelope and every message parser; RadioLink gets the same bytes through a
// fake UART. Properties checked besides "no crash / no sanitizer report":
//  - the parser never buffers more than one maximal frame,
//  - delivered frames have a length in 1..kXBeeMaxFrameData,
//  - any message that parses re-serialises to exactly the same bytes.
#include "firmware/core/RadioLink.h"
#include "firmware/protocol/RadioCommand.h"
#include "firmware/protocol/SetGains.h"
#include "firmware/protocol/StepTestChunk.h"
#include "firmware/protocol/StepTestRequest.h"
#include "firmware/protocol/StepTestResend.h"
#include "firmware/protocol/Telemetry.h"
#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"
#include "firmware/protocol/XBeeTransmitStatus.h"

#include <cstdlib>
#include <cstring>

using namespace ssl::fw;

namespace {

void check(bool ok)
{
    if (!ok) {
        std::abort();
    }
}

template <class T>
void roundTrip(const uint8_t* rf, size_t length)
{
    T message;
    if (parseMessage(rf, length, message) != ParseStatus::Ok) {
        return;
    }
    uint8_t again[kMaxRfPayload];
    const size_t n = serializeMessage(message, again, sizeof again);
    check(n == length && std::memcmp(again, rf, n) == 0);
}

void messages(const uint8_t* rf, size_t length)
{
    MessageView view;
    if (decodeMessage(rf, length, view) != ParseStatus::Ok) {
        return;
    }
    check(view.bodyLength + kEnvelopeOverhead == length);
    roundTrip<RadioCommand>(rf, length);
    roundTrip<SetGains>(rf, length);
    roundTrip<StepTestRequest>(rf, length);
    roundTrip<StepTestResend>(rf, length);
    roundTrip<Telemetry>(rf, length);
    roundTrip<StepTestChunk>(rf, length);
}

struct Frames final : XBeeFrameHandler
{
    void onFrame(const uint8_t* data, size_t length) override
    {
        check(length >= 1 && length <= kXBeeMaxFrameData);
        XBeeReceivePacket rx;
        if (decodeReceivePacket(data, length, rx)) {
            messages(rx.rfData, rx.rfLength);
        }
        XBeeTransmitRequest tx;
        if (decodeTransmitRequest(data, length, tx)) {
            messages(tx.rfData, tx.rfLength);
        }
        XBeeTransmitStatus status;
        decodeTransmitStatus(data, length, status);
        // also as a bare envelope (fuzzes message parsers directly)
        messages(data, length);
    }
};

struct FakeUart final : hal::SerialPort
{
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t pos = 0;
    size_t chunk = 1;
    size_t read(uint8_t* out, size_t max) override
    {
        size_t n = size - pos;
        n = n < max ? n : max;
        n = n < chunk ? n : chunk;
        std::memcpy(out, data + pos, n);
        pos += n;
        return n;
    }
    size_t write(const uint8_t*, size_t length) override { return length; }
};

struct Listener final : RadioLinkListener
{
    void onRadioCommand(const RadioCommand& c) override { check(c.address.robotId <= kMaxRobotId); }
    void onSetGains(const SetGains&) override {}
    void onStepTestRequest(const StepTestRequest& r) override { check(r.wheel <= 3 && r.sampleCount >= 1); }
    void onStepTestResend(const StepTestResend& r) override { check(r.count >= 1); }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0) {
        return 0;
    }
    // First byte: bit 0..3 = abort the open frame every (n + 8) bytes (0 = never).
    const unsigned abortEvery = data[0] & 0x0Fu;
    const uint8_t* bytes = data + 1;
    const size_t n = size - 1;

    XBeeParser parser;
    Frames frames;
    for (size_t i = 0; i < n; ++i) {
        parser.feed(bytes[i], frames);
        check(parser.buffered() <= XBeeParser::kCapacity);
        if (abortEvery != 0 && i % (abortEvery + 8) == 0) {
            parser.abortFrame(frames);
        }
    }
    parser.flush(frames);
    check(parser.idle());

    // The message parsers directly: the input sealed with a correct CRC-16
    // (random bytes almost never carry one, so this reaches the body checks).
    if (n >= 2 && n + kEnvelopeCrcSize <= kMaxRfPayload) {
        uint8_t sealed[kMaxRfPayload];
        std::memcpy(sealed, bytes, n);
        sealed[0] = kProtocolVersion;
        const uint16_t crc = crc16CcittFalse(sealed, n);
        sealed[n] = static_cast<uint8_t>(crc & 0xFFu);
        sealed[n + 1] = static_cast<uint8_t>(crc >> 8);
        messages(sealed, n + 2);
    }

    // The same bytes through the firmware's RadioLink, read in uneven chunks.
    FakeUart uart;
    uart.data = bytes;
    uart.size = n;
    uart.chunk = 1 + (data[0] >> 4);
    Listener listener;
    RadioLink link(uart, listener);
    uint32_t nowMs = 0;
    while (uart.pos < uart.size) {
        link.poll(nowMs);
        nowMs += 2;
    }
    link.poll(nowMs + RadioLink::kInterByteTimeoutMs); // idle: flushes a partial frame
    return 0;
}
