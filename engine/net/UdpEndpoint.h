#pragma once

#include <QHostAddress>
#include <QString>

namespace ssl::net {

// Where a UDP input listens or an output sends: an address (a multicast
// group, a unicast address, or 0.0.0.0 for "any" on receive), a port, and for
// multicast the network interface to join on / send from (empty: the
// system's default).
struct UdpEndpoint
{
    QHostAddress address;
    quint16 port = 0;
    QString interfaceName;

    bool isMulticast() const { return address.isMulticast(); }
    QString toString() const;

    // "ADDR:PORT" or "ADDR:PORT@IFACE", e.g. "224.5.23.2:10006@eth0",
    // "127.0.0.1:10020". A bare ":PORT" means any address. Returns false with a
    // message naming the text for anything else.
    static bool parse(const QString &text, UdpEndpoint &out, QString *error = nullptr);

    // League defaults (configurable everywhere; tests use 127.0.0.1).
    static UdpEndpoint sslVision() { return {QHostAddress(QStringLiteral("224.5.23.2")), 10006, {}}; }
    static UdpEndpoint grSimVision() { return {QHostAddress(QStringLiteral("224.5.23.3")), 10020, {}}; }
    static UdpEndpoint referee() { return {QHostAddress(QStringLiteral("224.5.23.1")), 10003, {}}; }
    static UdpEndpoint grSimCommands() { return {QHostAddress(QHostAddress::LocalHost), 20011, {}}; }
};

} // namespace ssl::net
