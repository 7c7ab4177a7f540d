#pragma once

#include "net/InputStats.h"
#include "net/UdpEndpoint.h"

#include <QByteArray>
#include <QObject>
#include <QUdpSocket>

#include <functional>

namespace ssl::net {

// A non-blocking UDP receive socket: unicast bind, or bind to the port and
// join a multicast group (on a chosen interface). drain() reads everything
// pending without waiting — callable from a poll as well as from readyRead,
// so the owner works with or without a running event loop. Lives in the
// thread that creates it (the engine thread).
class UdpInput : public QObject
{
    Q_OBJECT
public:
    using Handler = std::function<void(const QByteArray &datagram)>;

    explicit UdpInput(QObject *parent = nullptr);
    ~UdpInput() override;

    // Binds (and joins). False with a message naming the endpoint on failure;
    // an input that failed to open stays closed and harmless.
    bool open(const UdpEndpoint &endpoint, int maxDatagramBytes, QString *error = nullptr);
    void close();
    bool isOpen() const;
    bool joinedGroup() const { return m_joined; }
    quint16 localPort() const;
    const UdpEndpoint &endpoint() const { return m_endpoint; }

    // Reads every pending datagram; oversized ones are counted in stats and not handed on.
    void drain(const Handler &handler, InputStats &stats);

Q_SIGNALS:
    void readyRead();

private:
    QUdpSocket m_socket{this}; // a child: moveToThread() takes it along
    UdpEndpoint m_endpoint;
    int m_maxBytes = 65507;
    bool m_joined = false;
    QByteArray m_buffer;
};

} // namespace ssl::net
