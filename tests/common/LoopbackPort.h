#pragma once
// A UDP port on 127.0.0.1 that nobody listens on now (bind to 0, read it,
// release it), for tests that point a receiver or a sender at loopback.
#include <QHostAddress>
#include <QUdpSocket>

inline quint16 freeLoopbackPort()
{
    QUdpSocket s;
    s.bind(QHostAddress(QHostAddress::LocalHost), 0);
    return s.localPort();
}
