#include "net/XBeeStationCodec.h"

#include "net/StationRadioFrames.h"

#include "firmware/protocol/Message.h"
#include "firmware/protocol/XBeeReceivePacket.h"

#include <algorithm>
#include <utility>
#include <cmath>

namespace ssl::net {

class XBeeStationCodec::Handler final : public fw::XBeeFrameHandler
{
public:
    void onFrame(const std::uint8_t *frameData, size_t length) override
    {
        fw::XBeeReceivePacket packet;
        if (!fw::decodeReceivePacket(frameData, length, packet))
            return; // transmit status and other frame types: not telemetry
        fw::Telemetry t;
        const fw::ParseStatus status = fw::parseMessage(packet.rfData, packet.rfLength, t);
        if (status == fw::ParseStatus::WrongType) {
            fw::StepTestChunk c;
            if (fw::parseMessage(packet.rfData, packet.rfLength, c) != fw::ParseStatus::Ok) {
                ++badMessages;
                return;
            }
            constexpr size_t kMaxChunksQueued = 4096; // nobody takes them: keep the newest
            if (chunks.size() >= kMaxChunksQueued)
                chunks.erase(chunks.begin());
            chunks.push_back({{c.address.team == fw::TeamColor::Yellow ? Team::Yellow : Team::Blue, c.address.robotId},
                              now,
                              c});
            return;
        }
        if (status != fw::ParseStatus::Ok) {
            ++badMessages;
            return;
        }
        RobotTelemetry r;
        r.robot = {t.address.team == fw::TeamColor::Yellow ? Team::Yellow : Team::Blue, t.address.robotId};
        r.receivedAt_s = now;
        r.report = t;
        out.push_back(r);
    }
    void onError(fw::XBeeParseError) override { ++badFrames; }

    std::vector<RobotTelemetry> out;
    std::vector<ReceivedStepChunk> chunks;
    double now = 0.0;
    std::uint64_t badFrames = 0, badMessages = 0;
};

XBeeStationCodec::XBeeStationCodec(AddressBook addresses)
    : m_addresses(std::move(addresses))
    , m_handler(std::make_unique<Handler>())
{
}

XBeeStationCodec::~XBeeStationCodec() = default;

std::vector<std::uint8_t> XBeeStationCodec::encode(const RobotCommand &c)
{
    std::uint16_t &seq = m_sequence[c.robot];
    const fw::RadioCommand m = StationRadioFrames::radioCommand(c, seq++);
    return StationRadioFrames::transmitRequest(m, m_addresses(c.robot));
}

std::vector<RobotTelemetry> XBeeStationCodec::decode(const std::uint8_t *data, size_t length, double now_s)
{
    m_handler->now = now_s;
    m_handler->out.clear();
    m_parser.feed(data, length, *m_handler);
    return std::move(m_handler->out);
}

std::vector<std::uint8_t> XBeeStationCodec::encodeService(RobotId robot, const std::vector<std::uint8_t> &message) const
{
    return StationRadioFrames::transmitRequest(message, m_addresses(robot));
}

std::vector<ReceivedStepChunk> XBeeStationCodec::takeStepChunks()
{
    return std::exchange(m_handler->chunks, {});
}

std::uint64_t XBeeStationCodec::badFrames() const
{
    return m_handler->badFrames;
}

std::uint64_t XBeeStationCodec::badMessages() const
{
    return m_handler->badMessages;
}

} // namespace ssl::net
