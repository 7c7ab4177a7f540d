#include "firmware/core/RadioLink.h"

#include "firmware/protocol/XBeeReceivePacket.h"
#include "firmware/protocol/XBeeTransmitStatus.h"

namespace ssl::fw {

RadioLink::RadioLink(hal::SerialPort& port, RadioLinkListener& listener)
    : m_port(port), m_listener(listener)
{
}

void RadioLink::poll(uint32_t nowMs)
{
    uint8_t chunk[64];
    size_t total = 0;
    while (total < kMaxBytesPerPoll) {
        const size_t n = m_port.read(chunk, sizeof chunk);
        if (n == 0) {
            break;
        }
        m_lastByteMs = nowMs;
        m_parser.feed(chunk, n, *this);
        total += n;
    }
    if (total == 0 && !m_parser.idle() && nowMs - m_lastByteMs >= kInterByteTimeoutMs) {
        m_parser.flush(*this);
    }
}

bool RadioLink::sendPayload(const uint8_t* payload, size_t length)
{
    XBeeTransmitRequest request;
    request.frameId = m_nextFrameId;
    m_nextFrameId = static_cast<uint8_t>(m_nextFrameId == 255 ? 1 : m_nextFrameId + 1);
    request.destination64 = kXBeeCoordinator64;
    request.destination16 = kXBeeUnknown16;
    request.rfData = payload;
    request.rfLength = length;
    uint8_t frame[kXBeeMaxFrameData + kXBeeFrameOverhead];
    const size_t n = encodeTransmitRequest(request, frame, sizeof frame);
    if (n == 0 || m_port.write(frame, n) != n) {
        ++m_txDropped;
        return false;
    }
    return true;
}

void RadioLink::onFrame(const uint8_t* frameData, size_t length)
{
    XBeeReceivePacket packet;
    if (decodeReceivePacket(frameData, length, packet)) {
        dispatch(packet.rfData, packet.rfLength);
        return;
    }
    XBeeTransmitStatus status;
    if (decodeTransmitStatus(frameData, length, status)) {
        if (status.deliveryStatus != XBeeTransmitStatus::kDeliverySuccess) {
            ++m_txStatusFailures;
        }
        return;
    }
    ++m_ignoredFrames; // other API frame types (AT responses, modem status ...)
}

void RadioLink::reject(ParseStatus status)
{
    ++m_messageErrors;
    m_lastError = status;
}

void RadioLink::dispatch(const uint8_t* rf, size_t length)
{
    MessageView view;
    ParseStatus status = decodeMessage(rf, length, view);
    if (status != ParseStatus::Ok) {
        reject(status);
        return;
    }
    switch (static_cast<MessageType>(view.type)) {
    case MessageType::RobotCommand: {
        RadioCommand command;
        status = parseMessageBody(view, command);
        if (status == ParseStatus::Ok) {
            m_listener.onRadioCommand(command);
        }
        break;
    }
    case MessageType::SetGains: {
        SetGains gains;
        status = parseMessageBody(view, gains);
        if (status == ParseStatus::Ok) {
            m_listener.onSetGains(gains);
        }
        break;
    }
    case MessageType::StepTestRequest: {
        StepTestRequest request;
        status = parseMessageBody(view, request);
        if (status == ParseStatus::Ok) {
            m_listener.onStepTestRequest(request);
        }
        break;
    }
    case MessageType::StepTestResend: {
        StepTestResend request;
        status = parseMessageBody(view, request);
        if (status == ParseStatus::Ok) {
            m_listener.onStepTestResend(request);
        }
        break;
    }
    default:
        status = ParseStatus::WrongType; // robot->station types or unknown
        break;
    }
    if (status != ParseStatus::Ok) {
        reject(status);
    }
}

} // namespace ssl::fw
