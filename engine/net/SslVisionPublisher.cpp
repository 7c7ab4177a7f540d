#include "net/SslVisionPublisher.h"

#include "net/NetLogging.h"
#include "net/SslVisionConversion.h"

#include "ssl_vision_wrapper.pb.h"

#include <QNetworkInterface>

namespace ssl::net {

SslVisionPublisher::SslVisionPublisher(const Options &options, QObject *parent)
    : QObject(parent)
    , m_options(options)
{
    if (m_options.target.isMulticast()) {
        m_socket.bind(QHostAddress(QHostAddress::AnyIPv4), 0);
        m_socket.setSocketOption(QAbstractSocket::MulticastTtlOption, m_options.multicastTtl);
        if (!m_options.target.interfaceName.isEmpty()) {
            const QNetworkInterface iface = QNetworkInterface::interfaceFromName(m_options.target.interfaceName);
            if (iface.isValid())
                m_socket.setMulticastInterface(iface);
            else
                qCWarning(lcSslVision).noquote() << "publisher: no network interface" << m_options.target.interfaceName;
        }
    }
}

SslVisionPublisher::~SslVisionPublisher() = default;

QByteArray SslVisionPublisher::encode(const DetectionFrame *frame, const FieldGeometry *geometry)
{
    SSL_WrapperPacket packet;
    if (frame)
        SslVisionConversion::toProto(*frame, *packet.mutable_detection());
    if (geometry)
        SslVisionConversion::toProto(*geometry, *packet.mutable_geometry());
    const std::string bytes = packet.SerializeAsString();
    return QByteArray(bytes.data(), static_cast<int>(bytes.size()));
}

bool SslVisionPublisher::publish(const DetectionFrame &frame, QString *error)
{
    return send(encode(&frame, nullptr), error);
}

bool SslVisionPublisher::publishGeometry(const FieldGeometry &geometry, QString *error)
{
    return send(encode(nullptr, &geometry), error);
}

bool SslVisionPublisher::publish(const DetectionFrame &frame, const FieldGeometry &geometry, QString *error)
{
    return send(encode(&frame, &geometry), error);
}

bool SslVisionPublisher::send(const QByteArray &datagram, QString *error)
{
    const qint64 n = m_socket.writeDatagram(datagram, m_options.target.address, m_options.target.port);
    if (n != datagram.size()) {
        ++m_failed;
        const QString msg = QStringLiteral("SSL-Vision publish to %1: %2")
                                .arg(m_options.target.toString(), m_socket.errorString());
        qCDebug(lcSslVision).noquote() << msg;
        if (error)
            *error = msg;
        return false;
    }
    ++m_sent;
    return true;
}

} // namespace ssl::net
