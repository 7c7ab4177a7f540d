#pragma once
// The message envelope carried as RF data inside an XBee API frame:
//
//   offset 0      u8   protocol version (kProtocolVersion)
//   offset 1      u8   message type (MessageType)
//   offset 2..n-3      body, little-endian fields (see each message header)
//   offset n-2    u16  CRC-16/CCITT-FALSE over bytes [0, n-2), little-endian
//
// Every message type has serializeMessage()/parseMessage() built from its
// writeBody()/readBody(); no struct is ever copied onto the wire as memory.
#include "firmware/protocol/ByteReader.h"
#include "firmware/protocol/ByteWriter.h"
#include "firmware/protocol/Crc16.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

constexpr uint8_t kProtocolVersion = 1;
constexpr size_t kEnvelopeHeaderSize = 2; // version + type
constexpr size_t kEnvelopeCrcSize = 2;
constexpr size_t kEnvelopeOverhead = kEnvelopeHeaderSize + kEnvelopeCrcSize;
// Largest RF payload a ZigBee XBee sends in one unicast without APS
// encryption (Digi: NP = 84). Every message fits into one.
constexpr size_t kMaxRfPayload = 84;

enum class MessageType : uint8_t {
    // station -> robot
    RobotCommand = 0x01,
    SetGains = 0x02,
    StepTestRequest = 0x03,
    StepTestResend = 0x04,
    // robot -> station
    Telemetry = 0x81,
    StepTestChunk = 0x82,
};

enum class ParseStatus : uint8_t {
    Ok = 0,
    TooShort,    // fewer bytes than the envelope needs
    BadVersion,  // version byte is not kProtocolVersion
    BadCrc,      // CRC-16 mismatch
    WrongType,   // a valid message, but not the type asked for
    BadLength,   // body length does not match the type
    BadField,    // a field value is out of its documented range
};

constexpr const char* parseStatusName(ParseStatus s)
{
    switch (s) {
    case ParseStatus::Ok: return "ok";
    case ParseStatus::TooShort: return "too short";
    case ParseStatus::BadVersion: return "bad version";
    case ParseStatus::BadCrc: return "bad CRC";
    case ParseStatus::WrongType: return "wrong type";
    case ParseStatus::BadLength: return "bad length";
    case ParseStatus::BadField: return "bad field";
    }
    return "?";
}

struct MessageView
{
    uint8_t type = 0; // raw; may be a type this build does not know
    const uint8_t* body = nullptr;
    size_t bodyLength = 0;
};

// Checks length, version and CRC. Does not interpret the body.
constexpr ParseStatus decodeMessage(const uint8_t* data, size_t length, MessageView& out)
{
    if (data == nullptr || length < kEnvelopeOverhead) {
        return ParseStatus::TooShort;
    }
    if (data[0] != kProtocolVersion) {
        return ParseStatus::BadVersion;
    }
    const size_t crcOffset = length - kEnvelopeCrcSize;
    const uint16_t received = static_cast<uint16_t>(
        data[crcOffset] | (data[crcOffset + 1] << 8));
    if (crc16CcittFalse(data, crcOffset) != received) {
        return ParseStatus::BadCrc;
    }
    out.type = data[1];
    out.body = data + kEnvelopeHeaderSize;
    out.bodyLength = crcOffset - kEnvelopeHeaderSize;
    return ParseStatus::Ok;
}

// Message types provide: static constexpr MessageType kType; kMinBodySize,
// kMaxBodySize; void writeBody(ByteWriter&) const;
// static ParseStatus readBody(ByteReader&, T&) (reader covers exactly the body).

// Returns the number of bytes written to out, 0 if cap is too small.
template <class T>
constexpr size_t serializeMessage(const T& message, uint8_t* out, size_t cap)
{
    ByteWriter w(out, cap);
    w.u8(kProtocolVersion);
    w.u8(static_cast<uint8_t>(T::kType));
    message.writeBody(w);
    if (!w.ok() || cap - w.size() < kEnvelopeCrcSize) {
        return 0;
    }
    w.u16(crc16CcittFalse(out, w.size()));
    return w.ok() ? w.size() : 0;
}

template <class T>
constexpr ParseStatus parseMessageBody(const MessageView& view, T& out)
{
    if (view.type != static_cast<uint8_t>(T::kType)) {
        return ParseStatus::WrongType;
    }
    if (view.bodyLength < T::kMinBodySize || view.bodyLength > T::kMaxBodySize) {
        return ParseStatus::BadLength;
    }
    ByteReader r(view.body, view.bodyLength);
    const ParseStatus status = T::readBody(r, out);
    if (status != ParseStatus::Ok) {
        return status;
    }
    if (!r.ok() || r.remaining() != 0) {
        return ParseStatus::BadLength;
    }
    return ParseStatus::Ok;
}

template <class T>
constexpr ParseStatus parseMessage(const uint8_t* data, size_t length, T& out)
{
    MessageView view;
    const ParseStatus status = decodeMessage(data, length, view);
    if (status != ParseStatus::Ok) {
        return status;
    }
    return parseMessageBody(view, out);
}

} // namespace ssl::fw
