#include "net/UdpEndpoint.h"

namespace ssl::net {

QString UdpEndpoint::toString() const
{
    QString s = QStringLiteral("%1:%2").arg(address.isNull() ? QStringLiteral("0.0.0.0") : address.toString()).arg(port);
    if (!interfaceName.isEmpty())
        s += QLatin1Char('@') + interfaceName;
    return s;
}

bool UdpEndpoint::parse(const QString &text, UdpEndpoint &out, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = QStringLiteral("\"%1\": %2 (expected ADDR:PORT or ADDR:PORT@IFACE)").arg(text, why);
        return false;
    };
    QString rest = text.trimmed();
    UdpEndpoint e;
    const int at = rest.indexOf(QLatin1Char('@'));
    if (at >= 0) {
        e.interfaceName = rest.mid(at + 1);
        rest = rest.left(at);
        if (e.interfaceName.isEmpty())
            return fail(QStringLiteral("empty interface name"));
    }
    const int colon = rest.lastIndexOf(QLatin1Char(':'));
    if (colon < 0)
        return fail(QStringLiteral("no port"));
    bool ok = false;
    const uint port = rest.mid(colon + 1).toUInt(&ok);
    if (!ok || port == 0 || port > 65535)
        return fail(QStringLiteral("port must be 1–65535"));
    e.port = static_cast<quint16>(port);
    const QString host = rest.left(colon);
    e.address = host.isEmpty() ? QHostAddress(QHostAddress::AnyIPv4) : QHostAddress(host);
    if (e.address.isNull())
        return fail(QStringLiteral("\"%1\" is not an IP address").arg(host));
    out = e;
    return true;
}

} // namespace ssl::net
