#include "net/MatchLogFormat.h"

namespace ssl::net {

QString MatchLogFormat::typeName(std::int32_t type)
{
    switch (type) {
    case Blank: return QStringLiteral("blank");
    case Unknown: return QStringLiteral("unknown");
    case Vision2010: return QStringLiteral("vision2010");
    case Referee2013: return QStringLiteral("referee2013");
    case Vision2014: return QStringLiteral("vision2014");
    case Tracker2020: return QStringLiteral("tracker2020");
    case Index2021: return QStringLiteral("index2021");
    case StationCommand: return QStringLiteral("station-command");
    case StationTelemetry: return QStringLiteral("station-telemetry");
    default: return QStringLiteral("type%1").arg(type);
    }
}

} // namespace ssl::net
