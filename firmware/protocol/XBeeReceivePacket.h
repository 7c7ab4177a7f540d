#pragma once
// XBee frame 0x90, Receive Packet (module -> host). Frame data:
//   0 u8 type 0x90 | 1 u64be source address | 9 u16be source network address |
//   11 u8 receive options | 12.. RF data
#include "firmware/protocol/ByteReader.h"
#include "firmware/protocol/XBeeFrame.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

struct XBeeReceivePacket
{
    static constexpr size_t kHeaderSize = 12;

    uint64_t source64 = kXBeeCoordinator64;
    uint16_t source16 = 0x0000;
    uint8_t options = 0x01; // 0x01 = packet acknowledged
    const uint8_t* rfData = nullptr;
    size_t rfLength = 0;
};

constexpr size_t encodeReceivePacket(const XBeeReceivePacket& f, uint8_t* out, size_t cap)
{
    const size_t dataLength = XBeeReceivePacket::kHeaderSize + f.rfLength;
    if (dataLength > kXBeeMaxFrameData || cap < dataLength + kXBeeFrameOverhead) {
        return 0;
    }
    ByteWriter w(out, cap);
    w.u8(kXBeeStartDelimiter);
    w.u16be(static_cast<uint16_t>(dataLength));
    w.u8(static_cast<uint8_t>(XBeeFrameType::ReceivePacket));
    w.u64be(f.source64);
    w.u16be(f.source16);
    w.u8(f.options);
    w.bytes(f.rfData, f.rfLength);
    w.u8(xbeeChecksum(out + 3, dataLength));
    return w.ok() ? w.size() : 0;
}

constexpr bool decodeReceivePacket(const uint8_t* frameData, size_t length, XBeeReceivePacket& out)
{
    if (length < XBeeReceivePacket::kHeaderSize
        || frameData[0] != static_cast<uint8_t>(XBeeFrameType::ReceivePacket)) {
        return false;
    }
    ByteReader r(frameData + 1, length - 1);
    out.source64 = r.u64be();
    out.source16 = r.u16be();
    out.options = r.u8();
    out.rfData = frameData + XBeeReceivePacket::kHeaderSize;
    out.rfLength = length - XBeeReceivePacket::kHeaderSize;
    return r.ok();
}

} // namespace ssl::fw
