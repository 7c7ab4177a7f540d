#include "net/MatchLogReader.h"

#include "net/NetLogging.h"

#include <QFile>
#include <QtEndian>

#include <cstring>
#include <zlib.h>

namespace ssl::net {

MatchLogReader::MatchLogReader() = default;

MatchLogReader::~MatchLogReader()
{
    close();
}

void MatchLogReader::close()
{
    if (m_gz) {
        gzclose(static_cast<gzFile>(m_gz));
        m_gz = nullptr;
    }
}

qint64 MatchLogReader::readBytes(char *out, qint64 size)
{
    qint64 done = 0;
    while (done < size) {
        const unsigned chunk = static_cast<unsigned>(std::min<qint64>(size - done, 1 << 30));
        const int n = gzread(static_cast<gzFile>(m_gz), out + done, chunk);
        if (n <= 0)
            break; // end of data, or a damaged gzip stream (the caller reports what is missing)
        done += n;
    }
    return done;
}

bool MatchLogReader::open(const QString &path, QString *error)
{
    close();
    m_path = path;
    m_records = 0;
    m_offset = 0;
    m_message.clear();
    auto fail = [&](const QString &why) {
        m_message = QStringLiteral("%1: %2").arg(path, why);
        if (error)
            *error = m_message;
        close();
        return false;
    };
    const QByteArray native = QFile::encodeName(path);
    m_gz = gzopen(native.constData(), "rb");
    if (!m_gz)
        return fail(QFile::exists(path) ? QStringLiteral("cannot open") : QStringLiteral("no such file"));
    gzbuffer(static_cast<gzFile>(m_gz), 256 * 1024); // fewer read() calls than zlib's 8 kB default
    char header[MatchLogFormat::kFileHeaderSize];
    if (readBytes(header, sizeof header) != static_cast<qint64>(sizeof header) ||
        std::memcmp(header, MatchLogFormat::kHeader, MatchLogFormat::kHeaderSize) != 0)
        return fail(QStringLiteral("not an SSL log file (header \"SSL_LOG_FILE\" missing)"));
    const auto version = static_cast<std::int32_t>(qFromBigEndian<qint32>(header + MatchLogFormat::kHeaderSize));
    if (version != MatchLogFormat::kVersion)
        return fail(QStringLiteral("log format version %1 is not supported (only 1)").arg(version));
    m_offset = MatchLogFormat::kFileHeaderSize;
    return true;
}

MatchLogReader::Status MatchLogReader::next(MatchLogRecord &record)
{
    if (!m_gz)
        return Status::Error;
    char h[MatchLogFormat::kRecordHeaderSize];
    const qint64 got = readBytes(h, sizeof h);
    if (got == 0)
        return Status::End;
    if (got < static_cast<qint64>(sizeof h)) {
        m_message = QStringLiteral("%1: truncated after record %2 (%3 bytes of a record header at offset %4)")
                        .arg(m_path).arg(m_records).arg(got).arg(m_offset);
        return Status::Truncated;
    }
    const auto time = static_cast<std::int64_t>(qFromBigEndian<qint64>(h));
    const auto type = static_cast<std::int32_t>(qFromBigEndian<qint32>(h + 8));
    const auto size = static_cast<std::int32_t>(qFromBigEndian<qint32>(h + 12));
    if (size < 0 || size > MatchLogFormat::kMaxPayload) {
        m_message = QStringLiteral("%1: corrupt record %2 at offset %3 (size %4)")
                        .arg(m_path).arg(m_records + 1).arg(m_offset).arg(size);
        return Status::Corrupt;
    }
    record.payload.resize(size);
    const qint64 body = readBytes(record.payload.data(), size);
    if (body < size) {
        m_message = QStringLiteral("%1: truncated after record %2 (record at offset %3 has %4 of %5 payload bytes)")
                        .arg(m_path).arg(m_records).arg(m_offset).arg(body).arg(size);
        return Status::Truncated;
    }
    record.receiveTime_ns = time;
    record.type = type;
    ++m_records;
    m_offset += MatchLogFormat::kRecordHeaderSize + size;
    return Status::Record;
}

bool MatchLogReader::readAll(const QString &path, Contents &out, QString *error)
{
    out = Contents{};
    MatchLogReader reader;
    if (!reader.open(path, error))
        return false;
    MatchLogRecord r;
    for (;;) {
        const Status s = reader.next(r);
        if (s == Status::Record) {
            out.records.push_back(std::move(r));
            r = MatchLogRecord{};
            continue;
        }
        out.truncated = s == Status::Truncated;
        out.corrupt = s == Status::Corrupt;
        if (s != Status::End) {
            out.message = reader.message();
            qCWarning(lcMatchLog).noquote() << out.message;
        }
        return true;
    }
}

} // namespace ssl::net
