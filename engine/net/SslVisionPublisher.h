#pragma once

#include "core/DetectionFrame.h"
#include "core/FieldGeometry.h"
#include "net/UdpEndpoint.h"

#include <QObject>
#include <QUdpSocket>

namespace ssl::net {

// Sends the station's own detections (and field geometry) as SSL_WrapperPacket
// datagrams, so other machines (a match machine, an autoref, another team's
// software) consume them as they would SSL-Vision. Target configurable:
// unicast, or a multicast group (TTL and outgoing interface settable).
class SslVisionPublisher : public QObject
{
    Q_OBJECT
public:
    struct Options
    {
        UdpEndpoint target = UdpEndpoint::sslVision();
        int multicastTtl = 1; // stay on the field's subnet
    };

    explicit SslVisionPublisher(const Options &options, QObject *parent = nullptr);
    ~SslVisionPublisher() override;

    const Options &options() const { return m_options; }
    // False (with a message) when the datagram could not be sent.
    bool publish(const DetectionFrame &frame, QString *error = nullptr);
    bool publishGeometry(const FieldGeometry &geometry, QString *error = nullptr);
    bool publish(const DetectionFrame &frame, const FieldGeometry &geometry, QString *error = nullptr);

    std::uint64_t sent() const { return m_sent; }
    std::uint64_t failed() const { return m_failed; }

    static QByteArray encode(const DetectionFrame *frame, const FieldGeometry *geometry);

private:
    bool send(const QByteArray &datagram, QString *error);

    Options m_options;
    QUdpSocket m_socket{this}; // a child: moveToThread() takes it along
    std::uint64_t m_sent = 0, m_failed = 0;
};

} // namespace ssl::net
