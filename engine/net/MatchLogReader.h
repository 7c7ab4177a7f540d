#pragma once

#include "net/MatchLogFormat.h"

#include <QString>

#include <vector>

namespace ssl::net {

// Reads a league-format log (ours or any league tool's), plain or gzip
// (.log.gz; zlib reads both transparently). Streaming: next() one record at
// a time. A file that ends inside a record (a recorder that was killed) ends
// with Status::Truncated and says how many bytes were left over; a record
// header that cannot be right (negative or huge size) is Status::Corrupt.
// Either way everything before it is good.
class MatchLogReader
{
public:
    enum class Status { Record, End, Truncated, Corrupt, Error };

    MatchLogReader();
    ~MatchLogReader();
    MatchLogReader(const MatchLogReader &) = delete;
    MatchLogReader &operator=(const MatchLogReader &) = delete;

    // Opens and checks the header ("SSL_LOG_FILE", version 1).
    bool open(const QString &path, QString *error = nullptr);
    void close();
    Status next(MatchLogRecord &record);

    const QString &message() const { return m_message; } // for Truncated/Corrupt/Error
    std::uint64_t records() const { return m_records; }
    std::int64_t offset() const { return m_offset; } // uncompressed bytes consumed (end of the last good record)

    // Whole file into memory.
    struct Contents
    {
        std::vector<MatchLogRecord> records;
        bool truncated = false; // ended inside a record
        bool corrupt = false;   // stopped at an impossible record header
        QString message;        // what was wrong at the end, if anything
    };
    static bool readAll(const QString &path, Contents &out, QString *error = nullptr);

private:
    qint64 readBytes(char *out, qint64 size);

    void *m_gz = nullptr; // gzFile
    QString m_path;
    QString m_message;
    std::uint64_t m_records = 0;
    std::int64_t m_offset = 0;
};

} // namespace ssl::net
