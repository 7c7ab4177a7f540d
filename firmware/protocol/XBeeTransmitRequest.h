#pragma once
// XBee frame 0x10, Transmit Request (host -> its module). Frame data:
//   0 u8 type 0x10 | 1 u8 frame id (0 = no status wanted) |
//   2 u64be destination address | 10 u16be destination network address |
//   12 u8 broadcast radius | 13 u8 options | 14.. RF data
#include "firmware/protocol/ByteReader.h"
#include "firmware/protocol/XBeeFrame.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

struct XBeeTransmitRequest
{
    static constexpr size_t kHeaderSize = 14;

    uint8_t frameId = 1;
    uint64_t destination64 = kXBeeCoordinator64;
    uint16_t destination16 = kXBeeUnknown16;
    uint8_t broadcastRadius = 0;
    uint8_t options = 0;
    const uint8_t* rfData = nullptr; // points into the decoded buffer
    size_t rfLength = 0;
};

// Complete frame (with delimiter and checksum); 0 if it does not fit.
constexpr size_t encodeTransmitRequest(const XBeeTransmitRequest& f, uint8_t* out, size_t cap)
{
    const size_t dataLength = XBeeTransmitRequest::kHeaderSize + f.rfLength;
    if (dataLength > kXBeeMaxFrameData || cap < dataLength + kXBeeFrameOverhead) {
        return 0;
    }
    ByteWriter w(out, cap);
    w.u8(kXBeeStartDelimiter);
    w.u16be(static_cast<uint16_t>(dataLength));
    w.u8(static_cast<uint8_t>(XBeeFrameType::TransmitRequest));
    w.u8(f.frameId);
    w.u64be(f.destination64);
    w.u16be(f.destination16);
    w.u8(f.broadcastRadius);
    w.u8(f.options);
    w.bytes(f.rfData, f.rfLength);
    w.u8(xbeeChecksum(out + 3, dataLength));
    return w.ok() ? w.size() : 0;
}

// From frame data (as XBeeParser delivers it). false if type or length is wrong.
constexpr bool decodeTransmitRequest(const uint8_t* frameData, size_t length, XBeeTransmitRequest& out)
{
    if (length < XBeeTransmitRequest::kHeaderSize
        || frameData[0] != static_cast<uint8_t>(XBeeFrameType::TransmitRequest)) {
        return false;
    }
    ByteReader r(frameData + 1, length - 1);
    out.frameId = r.u8();
    out.destination64 = r.u64be();
    out.destination16 = r.u16be();
    out.broadcastRadius = r.u8();
    out.options = r.u8();
    out.rfData = frameData + XBeeTransmitRequest::kHeaderSize;
    out.rfLength = length - XBeeTransmitRequest::kHeaderSize;
    return r.ok();
}

} // namespace ssl::fw
