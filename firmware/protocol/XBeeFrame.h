#pragma once
// XBee/ZigBee API frames (API mode 1, AP=1: no escaping) as the modules
// speak them on their UART:
//
//   0x7E | length (u16, big-endian) | frame data[length] | checksum
//
// frame data starts with the frame type; checksum = 0xFF - (sum of the frame
// data bytes & 0xFF), so sum(frame data) + checksum == 0xFF (mod 256).
#include "firmware/protocol/ByteWriter.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

constexpr uint8_t kXBeeStartDelimiter = 0x7E;
constexpr size_t kXBeeFrameOverhead = 4; // delimiter, 2 length bytes, checksum
// Longest frame data this firmware accepts; the longest it uses is a 0x10
// transmit request with a full 84-byte payload (14 + 84 = 98).
constexpr size_t kXBeeMaxFrameData = 128;

enum class XBeeFrameType : uint8_t {
    TransmitRequest = 0x10, // host -> module: send RF data
    TransmitStatus = 0x8B,  // module -> host: delivery report of a 0x10
    ReceivePacket = 0x90,   // module -> host: RF data received
};

constexpr uint64_t kXBeeCoordinator64 = 0x0000000000000000ull;
constexpr uint64_t kXBeeBroadcast64 = 0x000000000000FFFFull;
constexpr uint16_t kXBeeUnknown16 = 0xFFFE;

constexpr uint8_t xbeeChecksum(const uint8_t* frameData, size_t length)
{
    uint8_t sum = 0;
    for (size_t i = 0; i < length; ++i) {
        sum = static_cast<uint8_t>(sum + frameData[i]);
    }
    return static_cast<uint8_t>(0xFFu - sum);
}

// Wraps frame data into a complete frame. Returns bytes written, 0 if the
// frame data is empty, too long or does not fit into cap.
constexpr size_t encodeXBeeFrame(const uint8_t* frameData, size_t length,
                                      uint8_t* out, size_t cap)
{
    if (length == 0 || length > kXBeeMaxFrameData) {
        return 0;
    }
    ByteWriter w(out, cap);
    w.u8(kXBeeStartDelimiter);
    w.u16be(static_cast<uint16_t>(length));
    w.bytes(frameData, length);
    w.u8(xbeeChecksum(frameData, length));
    return w.ok() ? w.size() : 0;
}

} // namespace ssl::fw
