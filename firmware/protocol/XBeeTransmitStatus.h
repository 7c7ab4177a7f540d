#pragma once
// XBee frame 0x8B, Transmit Status (module -> host, one per 0x10 with a
// non-zero frame id). Frame data, 7 bytes:
//   0 u8 type 0x8B | 1 u8 frame id | 2 u16be destination network address |
//   4 u8 transmit retry count | 5 u8 delivery status (0 = success) |
//   6 u8 discovery status
#include "firmware/protocol/ByteReader.h"
#include "firmware/protocol/XBeeFrame.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

struct XBeeTransmitStatus
{
    static constexpr size_t kFrameDataSize = 7;
    static constexpr uint8_t kDeliverySuccess = 0x00;

    uint8_t frameId = 0;
    uint16_t destination16 = kXBeeUnknown16;
    uint8_t retryCount = 0;
    uint8_t deliveryStatus = kDeliverySuccess;
    uint8_t discoveryStatus = 0;
};

constexpr size_t encodeTransmitStatus(const XBeeTransmitStatus& f, uint8_t* out, size_t cap)
{
    if (cap < XBeeTransmitStatus::kFrameDataSize + kXBeeFrameOverhead) {
        return 0;
    }
    ByteWriter w(out, cap);
    w.u8(kXBeeStartDelimiter);
    w.u16be(static_cast<uint16_t>(XBeeTransmitStatus::kFrameDataSize));
    w.u8(static_cast<uint8_t>(XBeeFrameType::TransmitStatus));
    w.u8(f.frameId);
    w.u16be(f.destination16);
    w.u8(f.retryCount);
    w.u8(f.deliveryStatus);
    w.u8(f.discoveryStatus);
    w.u8(xbeeChecksum(out + 3, XBeeTransmitStatus::kFrameDataSize));
    return w.ok() ? w.size() : 0;
}

constexpr bool decodeTransmitStatus(const uint8_t* frameData, size_t length, XBeeTransmitStatus& out)
{
    if (length != XBeeTransmitStatus::kFrameDataSize
        || frameData[0] != static_cast<uint8_t>(XBeeFrameType::TransmitStatus)) {
        return false;
    }
    ByteReader r(frameData + 1, length - 1);
    out.frameId = r.u8();
    out.destination16 = r.u16be();
    out.retryCount = r.u8();
    out.deliveryStatus = r.u8();
    out.discoveryStatus = r.u8();
    return r.ok();
}

} // namespace ssl::fw
