#pragma once

#include "core/RobotCommand.h"
#include "core/RobotTelemetry.h"
#include "core/ServiceLink.h"

#include "firmware/protocol/XBeeParser.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace ssl::net {

// The station's side of the XBee link as bytes: RobotCommands out as API
// transmit requests (one per robot, to its module's address, with a sequence
// number per robot), and the module's output back in as RobotTelemetry.
// Shared by the simulated radio and the real serial one. Malformed input is
// counted, never thrown.
class XBeeStationCodec
{
public:
    using AddressBook = std::function<std::uint64_t(RobotId)>;

    explicit XBeeStationCodec(AddressBook addresses);
    ~XBeeStationCodec();

    std::vector<std::uint8_t> encode(const RobotCommand &command);
    // A service message envelope (ServiceLink) as a transmit request to the robot's module.
    std::vector<std::uint8_t> encodeService(RobotId robot, const std::vector<std::uint8_t> &message) const;
    // Feeds module output; returns the telemetry it completed. Step-test
    // chunks it completes wait for takeStepChunks().
    std::vector<RobotTelemetry> decode(const std::uint8_t *data, size_t length, double now_s);
    std::vector<ReceivedStepChunk> takeStepChunks();

    std::uint64_t badFrames() const; // XBee checksum/length errors
    std::uint64_t badMessages() const; // envelope/CRC/body errors inside good frames

private:
    class Handler;
    AddressBook m_addresses;
    std::map<RobotId, std::uint16_t> m_sequence;
    fw::XBeeParser m_parser;
    std::unique_ptr<Handler> m_handler;
};

} // namespace ssl::net
