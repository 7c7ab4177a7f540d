#include "net/UdpInput.h"

#include "net/NetLogging.h"

#include <QNetworkInterface>

namespace ssl::net {

UdpInput::UdpInput(QObject *parent)
    : QObject(parent)
{
    connect(&m_socket, &QUdpSocket::readyRead, this, &UdpInput::readyRead);
}

UdpInput::~UdpInput() = default;

bool UdpInput::open(const UdpEndpoint &endpoint, int maxDatagramBytes, QString *error)
{
    close();
    m_endpoint = endpoint;
    m_maxBytes = std::max(1, maxDatagramBytes);
    auto fail = [&](const QString &why) {
        const QString msg = QStringLiteral("UDP %1: %2").arg(endpoint.toString(), why);
        qCWarning(lcUdp).noquote() << msg;
        if (error)
            *error = msg;
        m_socket.close();
        return false;
    };
    if (endpoint.isMulticast()) {
        // Bind the port on any IPv4 address, shared with other listeners on the
        // same machine (several programs consume the same vision group).
        if (!m_socket.bind(QHostAddress(QHostAddress::AnyIPv4), endpoint.port,
                           QUdpSocket::ShareAddress | QUdpSocket::ReuseAddressHint))
            return fail(m_socket.errorString());
        bool joined = false;
        if (!endpoint.interfaceName.isEmpty()) {
            const QNetworkInterface iface = QNetworkInterface::interfaceFromName(endpoint.interfaceName);
            if (!iface.isValid())
                return fail(QStringLiteral("no network interface \"%1\"").arg(endpoint.interfaceName));
            joined = m_socket.joinMulticastGroup(endpoint.address, iface);
        } else {
            joined = m_socket.joinMulticastGroup(endpoint.address);
        }
        if (!joined)
            return fail(QStringLiteral("cannot join multicast group: %1").arg(m_socket.errorString()));
        m_joined = true;
    } else {
        const QHostAddress bindTo = endpoint.address.isNull() ? QHostAddress(QHostAddress::AnyIPv4) : endpoint.address;
        if (!m_socket.bind(bindTo, endpoint.port, QUdpSocket::ShareAddress | QUdpSocket::ReuseAddressHint))
            return fail(m_socket.errorString());
    }
    qCInfo(lcUdp).noquote() << "listening on" << endpoint.toString() << "(local port" << m_socket.localPort() << ")";
    return true;
}

void UdpInput::close()
{
    if (m_socket.state() != QAbstractSocket::UnconnectedState) {
        if (m_joined)
            m_socket.leaveMulticastGroup(m_endpoint.address);
        m_socket.close();
    }
    m_joined = false;
}

bool UdpInput::isOpen() const
{
    return m_socket.state() == QAbstractSocket::BoundState;
}

quint16 UdpInput::localPort() const
{
    return m_socket.localPort();
}

void UdpInput::drain(const Handler &handler, InputStats &stats)
{
    if (!isOpen())
        return;
    while (m_socket.hasPendingDatagrams()) {
        const qint64 size = m_socket.pendingDatagramSize();
        ++stats.datagrams;
        if (size < 0) { // the datagram vanished (error on the socket): read and forget
            m_socket.readDatagram(nullptr, 0);
            ++stats.malformed;
            continue;
        }
        if (size > m_maxBytes) {
            m_socket.readDatagram(nullptr, 0); // discards it
            ++stats.oversized;
            continue;
        }
        m_buffer.resize(static_cast<int>(size));
        const qint64 n = m_socket.readDatagram(m_buffer.data(), size);
        if (n < 0) {
            ++stats.malformed;
            continue;
        }
        m_buffer.resize(static_cast<int>(n));
        handler(m_buffer);
    }
}

} // namespace ssl::net
