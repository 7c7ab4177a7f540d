#include "net/RefereeReceiver.h"

#include "net/NetLogging.h"
#include "net/RefereeConversion.h"

namespace ssl::net {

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
    if (m_latest && s.packetTime_s < m_latest->packetTime_s) {
        ++m_stats.stale;
        return false;
    }
    ++m_stats.accepted;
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
