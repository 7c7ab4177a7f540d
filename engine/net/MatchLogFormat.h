#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>

namespace ssl::net {

// The league's log file format (ssl-logtools, the game controller's
// recorder, ssl-vision's logger):
//
//   header   "SSL_LOG_FILE" (12 bytes, no terminator), int32 version = 1
//   record*  int64 receive time [ns since the Unix epoch], int32 type,
//            int32 size, size bytes of payload
//
// all integers big-endian. Readers skip types they do not know, so the
// station's own records (commands, telemetry) live in the same file.
class MatchLogFormat
{
public:
    static constexpr char kHeader[] = "SSL_LOG_FILE";
    static constexpr int kHeaderSize = 12;
    static constexpr std::int32_t kVersion = 1;
    static constexpr int kFileHeaderSize = kHeaderSize + 4;
    static constexpr int kRecordHeaderSize = 8 + 4 + 4;
    // Larger sizes are taken as corruption (a wrapper with geometry is a few kB).
    static constexpr std::int32_t kMaxPayload = 16 * 1024 * 1024;

    enum Type : std::int32_t {
        Blank = 0,
        Unknown = 1,
        Vision2010 = 2,     // SSL_WrapperPacket (legacy, same messages as 2014 for what we read)
        Referee2013 = 3,    // Referee
        Vision2014 = 4,     // SSL_WrapperPacket
        Tracker2020 = 5,    // TrackerWrapperPacket (kept, not decoded)
        Index2021 = 6,      // index at the end of a file (skipped)
        // ssl-station's own types, far above the league's range:
        StationCommand = 1001,   // one firmware RadioCommand message (firmware/protocol/RadioCommand.h,
                                 // with the Message.h envelope): what the station sent one robot
        StationTelemetry = 1002, // one firmware Telemetry message (firmware/protocol/Telemetry.h, with
                                 // envelope): what one robot reported
    };

    static QString typeName(std::int32_t type);
};

// One record as read or to be written.
struct MatchLogRecord
{
    std::int64_t receiveTime_ns = 0;
    std::int32_t type = MatchLogFormat::Blank;
    QByteArray payload;
};

} // namespace ssl::net
