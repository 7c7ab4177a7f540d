#include "net/RefereeReceiver.h"

#include "net/NetLogging.h"
#include "net/RefereeConversion.h"

#include <chrono>

namespace ssl::net {

namespace {
// A packet stamped this much before the newest is a restart, not a stale packet.
constexpr double kRestartJump_s = 1.0;
double unixSeconds()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
} // namespace

RefereeReceiver::RefereeReceiver(const Options &options, QObject *parent)
    : QObject(parent)
    , m_options(options)
{
    qRegisterMetaType<ssl::net::RefereeState>();
    connect(&m_input, &UdpInput::readyRead, this, &RefereeReceiver::poll);
}

RefereeReceiver::~RefereeReceiver() = default;

bool RefereeReceiver::open(QString *error)
{
    return m_input.open(m_options.endpoint, m_options.maxDatagramBytes, error);
}

void RefereeReceiver::close()
{
    m_input.close();
}

void RefereeReceiver::poll()
{
    m_input.drain([this](const QByteArray &d) { processDatagram(d); }, m_stats);
}

std::vector<RefereeState> RefereeReceiver::takeCommandChanges()
{
    poll();
    return std::exchange(m_changes, {});
}

bool RefereeReceiver::processDatagram(const QByteArray &datagram)
{
    if (datagram.size() > m_options.maxDatagramBytes) {
        ++m_stats.oversized;
        return false;
    }
    RefereeState s;
    if (!RefereeConversion::parse(datagram, s)) {
        ++m_stats.malformed;
        qCDebug(lcReferee) << "malformed referee packet," << datagram.size() << "bytes";
        return false;
    }
    // Older than the newest: stale — unless by more than a restart jump
    // (the game controller restarted, or its clock was stepped back).
    if (m_latest && s.packetTime_s < m_lastPacketStamp_s && m_lastPacketStamp_s - s.packetTime_s < kRestartJump_s) {
        ++m_stats.stale;
        return false;
    }
    ++m_stats.accepted;
    m_lastPacketStamp_s = s.packetTime_s;
    // The game controller's clock against ours; its stamps converted to ours.
    if (s.packetTime_s > 0.0) {
        const double received = m_options.clock ? m_options.clock() : unixSeconds();
        const SenderClock::Sample r = m_clock.observe(s.packetTime_s, received);
        if (r == SenderClock::Sample::Jump)
            qCWarning(lcReferee).noquote() << "the game controller's clock jumped: re-locked, offset"
                                           << SenderClock::formatOffset(m_clock.status().offset_s);
        if (s.commandTime_s > 0.0)
            s.commandTime_s = m_clock.lastToLocal(s.commandTime_s);
        s.packetTime_s = m_clock.lastToLocal(s.packetTime_s);
    }
    const bool changed = !m_latest || m_latest->commandCounter != s.commandCounter || m_latest->command != s.command;
    m_latest = s;
    Q_EMIT stateUpdated(s);
    if (changed) {
        qCInfo(lcReferee).noquote() << "referee:" << RefereeState::commandName(s.command);
        m_changes.push_back(s);
        Q_EMIT commandChanged(s);
        if (s.isHalt())
            Q_EMIT haltRequested();
        else if (s.isStop())
            Q_EMIT stopRequested();
    }
    return true;
}

} // namespace ssl::net
