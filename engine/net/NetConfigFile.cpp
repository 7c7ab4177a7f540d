#include "net/NetConfigFile.h"

#include "core/StrictJsonFile.h"

namespace ssl::net {

namespace {
const QString kFormat = QStringLiteral("ssl-station network");
constexpr int kVersion = 1;

bool endpoint(StrictJson &in, const QJsonObject &section, const QString &path, UdpEndpoint &out)
{
    const QString text = in.string(section, path, QStringLiteral("address"));
    if (!in.ok())
        return false;
    QString why;
    if (!UdpEndpoint::parse(text, out, &why)) {
        in.fail(path + QStringLiteral(".address"), why);
        return false;
    }
    return true;
}
} // namespace

NetConfigFile::Result NetConfigFile::load(const QString &path)
{
    return StrictJsonFile::load<Result>(path, &NetConfigFile::parse);
}

NetConfigFile::Result NetConfigFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson in(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(in, text, root, kFormat, kVersion,
                                {"format", "version", "vision", "referee", "grsim", "radio", "publish"}))
        return {std::nullopt, in.error()};
    NetConfig c;
    auto has = [&](const char *key) { return in.ok() && root.contains(QLatin1String(key)); };

    if (has("vision")) {
        const QJsonObject s = in.object(root, {}, "vision");
        in.allowOnly(s, "vision", {"address", "max_datagram_bytes", "max_camera_id"});
        SslVisionReceiver::Options o;
        endpoint(in, s, "vision", o.endpoint);
        if (s.contains("max_datagram_bytes"))
            o.maxDatagramBytes = in.integer(s, "vision", "max_datagram_bytes", 64, 65507);
        if (s.contains("max_camera_id"))
            o.maxCameraId = in.integer(s, "vision", "max_camera_id", 0, 255);
        c.vision = o;
    }
    if (has("referee")) {
        const QJsonObject s = in.object(root, {}, "referee");
        in.allowOnly(s, "referee", {"address", "max_datagram_bytes"});
        RefereeReceiver::Options o;
        endpoint(in, s, "referee", o.endpoint);
        if (s.contains("max_datagram_bytes"))
            o.maxDatagramBytes = in.integer(s, "referee", "max_datagram_bytes", 64, 65507);
        c.referee = o;
    }
    if (has("grsim")) {
        const QJsonObject s = in.object(root, {}, "grsim");
        in.allowOnly(s, "grsim", {"address", "team"});
        GrSimSink::Options o;
        endpoint(in, s, "grsim", o.target);
        if (s.contains("team")) {
            const QString team = in.string(s, "grsim", "team");
            if (team == QLatin1String("blue"))
                o.team = Team::Blue;
            else if (team == QLatin1String("yellow"))
                o.team = Team::Yellow;
            else if (team != QLatin1String("both") && in.ok())
                in.fail("grsim.team", QStringLiteral("must be \"blue\", \"yellow\" or \"both\""));
        }
        c.grsim = o;
    }
    if (has("radio")) {
        const QJsonObject s = in.object(root, {}, "radio");
        in.allowOnly(s, "radio", {"port", "baud", "telemetry_period_s", "reconnect_min_s", "reconnect_max_s"});
        XBeeSerialLink::Options o;
        o.portName = in.string(s, "radio", "port");
        if (in.ok() && o.portName.isEmpty())
            in.fail("radio.port", QStringLiteral("must not be empty"));
        if (s.contains("baud"))
            o.baud = in.integer(s, "radio", "baud", 1200, 4000000);
        if (s.contains("telemetry_period_s"))
            o.telemetryPeriod_s = in.number(s, "radio", "telemetry_period_s", 0.0, 10.0, true);
        if (s.contains("reconnect_min_s"))
            o.reconnectMin_s = in.number(s, "radio", "reconnect_min_s", 0.0, 60.0, true);
        if (s.contains("reconnect_max_s"))
            o.reconnectMax_s = in.number(s, "radio", "reconnect_max_s", 0.0, 600.0, true);
        if (in.ok() && o.reconnectMax_s < o.reconnectMin_s)
            in.fail("radio.reconnect_max_s", QStringLiteral("must be ≥ reconnect_min_s"));
        c.radio = o;
    }
    if (has("publish")) {
        const QJsonObject s = in.object(root, {}, "publish");
        in.allowOnly(s, "publish", {"address", "ttl"});
        SslVisionPublisher::Options o;
        endpoint(in, s, "publish", o.target);
        if (s.contains("ttl"))
            o.multicastTtl = in.integer(s, "publish", "ttl", 1, 255);
        c.publish = o;
    }
    if (!in.ok())
        return {std::nullopt, in.error()};
    return {c, {}};
}

} // namespace ssl::net
