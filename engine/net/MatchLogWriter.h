#pragma once

#include "core/DetectionFrame.h"
#include "core/FieldGeometry.h"
#include "core/RobotCommand.h"
#include "core/RobotTelemetry.h"
#include "net/MatchLogFormat.h"
#include "net/RefereeState.h"

#include <QString>

#include <map>

namespace ssl::net {

// Records a match in the league's log format (MatchLogFormat). Crash-safe:
// every record goes to the kernel in one write() as it is logged (no
// user-space buffer), so a process killed at any moment — SIGKILL included —
// leaves a file that reads up to the last complete record; at most the
// record being written is cut, which MatchLogReader reports as a truncated
// tail. (Power loss is another matter: call sync() at intervals if needed.)
class MatchLogWriter
{
public:
    MatchLogWriter();
    ~MatchLogWriter();
    MatchLogWriter(const MatchLogWriter &) = delete;
    MatchLogWriter &operator=(const MatchLogWriter &) = delete;

    // Creates (truncates) the file and writes the header.
    bool open(const QString &path, QString *error = nullptr);
    void close();
    bool isOpen() const { return m_fd >= 0; }
    const QString &path() const { return m_path; }

    bool write(std::int64_t receiveTime_ns, std::int32_t type, const QByteArray &payload);
    bool write(const MatchLogRecord &r) { return write(r.receiveTime_ns, r.type, r.payload); }
    // Typed helpers (receive time in ns since the Unix epoch).
    bool writeVision(std::int64_t time_ns, const DetectionFrame *frame, const FieldGeometry *geometry = nullptr);
    bool writeReferee(std::int64_t time_ns, const RefereeState &state);
    bool writeCommand(std::int64_t time_ns, const RobotCommand &command, std::uint16_t sequence);
    bool writeTelemetry(std::int64_t time_ns, const RobotTelemetry &telemetry);
    bool sync(); // fsync: survive power loss up to here

    std::uint64_t records() const { return m_records; }
    std::uint64_t bytes() const { return m_bytes; }
    const QString &lastError() const { return m_error; }

    static std::int64_t nowNs(); // wall clock, ns since the Unix epoch

private:
    bool writeAll(const char *data, size_t size);

    int m_fd = -1;
    QString m_path;
    QString m_error;
    std::uint64_t m_records = 0, m_bytes = 0;
    QByteArray m_buffer;
};

} // namespace ssl::net
