#pragma once
// The robot side of the radio: UART bytes -> XBeeParser -> 0x90 receive
// packets -> message envelope -> typed messages for the listener, and typed
// messages -> envelope -> 0x10 transmit requests to the coordinator.
// Everything rejected on the way is counted, nothing stops the link.
#include "firmware/core/RadioLinkListener.h"
#include "firmware/hal/SerialPort.h"
#include "firmware/protocol/Message.h"
#include "firmware/protocol/XBeeParser.h"
#include "firmware/protocol/XBeeTransmitRequest.h"

#include <stddef.h>
#include <stdint.h>

namespace ssl::fw {

class RadioLink final : private XBeeFrameHandler
{
public:
    static constexpr size_t kMaxBytesPerPoll = 256;
    // A frame of 102 bytes takes 9 ms at 115200 baud; idle this long
    // mid-frame means the rest is not coming.
    static constexpr uint32_t kInterByteTimeoutMs = 10;

    RadioLink(hal::SerialPort& port, RadioLinkListener& listener);

    // Reads what arrived (bounded per call) and dispatches complete messages.
    void poll(uint32_t nowMs);

    template <class T>
    bool send(const T& message)
    {
        uint8_t payload[kMaxRfPayload];
        const size_t n = serializeMessage(message, payload, sizeof payload);
        return n != 0 && sendPayload(payload, n);
    }
    bool sendPayload(const uint8_t* payload, size_t length);

    const XBeeParser& parser() const { return m_parser; }
    uint32_t messageErrors() const { return m_messageErrors; }
    uint32_t ignoredFrames() const { return m_ignoredFrames; }
    uint32_t txStatusFailures() const { return m_txStatusFailures; }
    uint32_t txDropped() const { return m_txDropped; }
    ParseStatus lastError() const { return m_lastError; }

private:
    void onFrame(const uint8_t* frameData, size_t length) override;
    void dispatch(const uint8_t* rf, size_t length);
    void reject(ParseStatus status);

    hal::SerialPort& m_port;
    RadioLinkListener& m_listener;
    XBeeParser m_parser;
    uint32_t m_lastByteMs = 0;
    uint8_t m_nextFrameId = 1;
    uint32_t m_messageErrors = 0;
    uint32_t m_ignoredFrames = 0;
    uint32_t m_txStatusFailures = 0;
    uint32_t m_txDropped = 0;
    ParseStatus m_lastError = ParseStatus::Ok;
};

} // namespace ssl::fw
