#pragma once

#include "net/NetConfig.h"

#include <QByteArray>
#include <QString>

namespace ssl::net {

// The network configuration file (strict JSON: unknown keys, wrong types and
// out-of-range values are errors naming the dotted path):
//
//   { "format": "ssl-station network", "version": 1,
//     "vision":  { "address": "224.5.23.2:10006@eth0", "max_datagram_bytes": 16384 },
//     "referee": { "address": "224.5.23.1:10003" },
//     "grsim":   { "address": "127.0.0.1:20011", "team": "blue" },      // "blue", "yellow" or "both"
//     "radio":   { "port": "/dev/ttyUSB0", "baud": 115200, "telemetry_period_s": 0.01 },
//     "publish": { "address": "224.5.23.2:10006", "ttl": 1 } }
//
// Every section is optional; inside a section only "address" / "port" is required.
class NetConfigFile
{
public:
    struct Result
    {
        std::optional<NetConfig> config;
        QString error; // "file: vision.address: …" when config is empty
    };
    static Result load(const QString &path);
    static Result parse(const QByteArray &text, const QString &sourceName);
};

} // namespace ssl::net
