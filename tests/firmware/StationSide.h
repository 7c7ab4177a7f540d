#pragma once
// Test helper: plays the robot's XBee module and the station. Wraps messages
// into 0x90 receive-packet frames (what the module hands the MCU) and
// decodes the 0x10 transmit requests the firmware writes.
#include "firmware/protocol/Message.h"
#include "firmware/protocol/StepTestChunk.h"
#include "firmware/protocol/Telemetry.h"
#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <cstdint>
#include <vector>

namespace fwtest {

using Bytes = std::vector<uint8_t>;

constexpr uint64_t kStationAddress64 = 0x0013A20040A1B2C3ull;

inline Bytes receiveFrame(const uint8_t* rf, size_t length)
{
    ssl::fw::XBeeReceivePacket packet;
    packet.source64 = kStationAddress64;
    packet.source16 = 0x0000;
    packet.rfData = rf;
    packet.rfLength = length;
    Bytes out(ssl::fw::kXBeeMaxFrameData + ssl::fw::kXBeeFrameOverhead);
    out.resize(ssl::fw::encodeReceivePacket(packet, out.data(), out.size()));
    return out;
}

template <class T>
Bytes payloadFor(const T& message)
{
    Bytes rf(ssl::fw::kMaxRfPayload);
    rf.resize(ssl::fw::serializeMessage(message, rf.data(), rf.size()));
    return rf;
}

template <class T>
Bytes frameFor(const T& message)
{
    const Bytes rf = payloadFor(message);
    return receiveFrame(rf.data(), rf.size());
}

// Breaks a frame's XBee checksum without creating a stray 0x7E delimiter.
inline void corruptChecksum(Bytes& frame)
{
    if (frame.empty()) {
        return;
    }
    const uint8_t old = frame[frame.size() - 1];
    const uint8_t flip = static_cast<uint8_t>((old ^ 0x5A) == 0x7E ? 0x5B : 0x5A);
    frame[frame.size() - 1] = static_cast<uint8_t>(old ^ flip);
}

// Collects what the robot sent.
class RobotOutput final : public ssl::fw::XBeeFrameHandler
{
public:
    void feed(const uint8_t* data, size_t length) { m_parser.feed(data, length, *this); }
    void feed(const Bytes& bytes) { feed(bytes.data(), bytes.size()); }

    std::vector<ssl::fw::Telemetry> telemetry;
    std::vector<ssl::fw::StepTestChunk> chunks;
    int badFrames = 0;       // XBee-level errors
    int badMessages = 0;     // envelope or body errors
    int otherFrameTypes = 0; // anything but 0x10

    void onFrame(const uint8_t* frameData, size_t length) override
    {
        ssl::fw::XBeeTransmitRequest request;
        if (!ssl::fw::decodeTransmitRequest(frameData, length, request)) {
            ++otherFrameTypes;
            return;
        }
        ssl::fw::MessageView view;
        if (ssl::fw::decodeMessage(request.rfData, request.rfLength, view) != ssl::fw::ParseStatus::Ok) {
            ++badMessages;
            return;
        }
        ssl::fw::Telemetry t;
        ssl::fw::StepTestChunk c;
        if (ssl::fw::parseMessageBody(view, t) == ssl::fw::ParseStatus::Ok) {
            telemetry.push_back(t);
        } else if (ssl::fw::parseMessageBody(view, c) == ssl::fw::ParseStatus::Ok) {
            chunks.push_back(c);
        } else {
            ++badMessages;
        }
    }
    void onError(ssl::fw::XBeeParseError) override { ++badFrames; }

private:
    ssl::fw::XBeeParser m_parser;
};

} // namespace fwtest
