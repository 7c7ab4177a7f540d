#include "net/MatchLogWriter.h"

#include "net/NetLogging.h"
#include "net/RefereeConversion.h"
#include "net/SslVisionPublisher.h"
#include "net/StationRadioFrames.h"

#include "firmware/protocol/Message.h"

#include <QtEndian>
#include <QDateTime>
#include <QFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace ssl::net {

namespace {
void putBE32(char *p, std::int32_t v) { qToBigEndian(static_cast<qint32>(v), p); }
void putBE64(char *p, std::int64_t v) { qToBigEndian(static_cast<qint64>(v), p); }
} // namespace

MatchLogWriter::MatchLogWriter() = default;

MatchLogWriter::~MatchLogWriter()
{
    close();
}

std::int64_t MatchLogWriter::nowNs()
{
    return QDateTime::currentMSecsSinceEpoch() * 1000000LL;
}

bool MatchLogWriter::open(const QString &path, QString *error)
{
    close();
    m_path = path;
    m_records = m_bytes = 0;
    const QByteArray native = QFile::encodeName(path);
    m_fd = ::open(native.constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        m_error = QStringLiteral("match log %1: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        if (error)
            *error = m_error;
        return false;
    }
    char header[MatchLogFormat::kFileHeaderSize];
    std::memcpy(header, MatchLogFormat::kHeader, MatchLogFormat::kHeaderSize);
    putBE32(header + MatchLogFormat::kHeaderSize, MatchLogFormat::kVersion);
    if (!writeAll(header, sizeof header)) {
        if (error)
            *error = m_error;
        close();
        return false;
    }
    qCInfo(lcMatchLog).noquote() << "recording to" << path;
    return true;
}

void MatchLogWriter::close()
{
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
}

bool MatchLogWriter::writeAll(const char *data, size_t size)
{
    while (size > 0) {
        const ssize_t n = ::write(m_fd, data, size);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            m_error = QStringLiteral("match log %1: %2").arg(m_path, QString::fromLocal8Bit(std::strerror(errno)));
            return false;
        }
        data += n;
        size -= static_cast<size_t>(n);
        m_bytes += static_cast<std::uint64_t>(n);
    }
    return true;
}

bool MatchLogWriter::write(std::int64_t receiveTime_ns, std::int32_t type, const QByteArray &payload)
{
    if (m_fd < 0) {
        m_error = QStringLiteral("match log: not open");
        return false;
    }
    if (payload.size() > MatchLogFormat::kMaxPayload) {
        m_error = QStringLiteral("match log %1: a %2-byte record is larger than the format allows").arg(m_path).arg(payload.size());
        return false;
    }
    // Header and payload in one buffer and one write(): the kernel has either
    // all of it or (if killed inside write) a prefix the reader detects.
    m_buffer.resize(MatchLogFormat::kRecordHeaderSize + payload.size());
    char *p = m_buffer.data();
    putBE64(p, receiveTime_ns);
    putBE32(p + 8, type);
    putBE32(p + 12, static_cast<std::int32_t>(payload.size()));
    std::memcpy(p + MatchLogFormat::kRecordHeaderSize, payload.constData(), static_cast<size_t>(payload.size()));
    if (!writeAll(m_buffer.constData(), static_cast<size_t>(m_buffer.size())))
        return false;
    ++m_records;
    return true;
}

bool MatchLogWriter::writeVision(std::int64_t time_ns, const DetectionFrame *frame, const FieldGeometry *geometry)
{
    return write(time_ns, MatchLogFormat::Vision2014, SslVisionPublisher::encode(frame, geometry));
}

bool MatchLogWriter::writeReferee(std::int64_t time_ns, const RefereeState &state)
{
    return write(time_ns, MatchLogFormat::Referee2013, RefereeConversion::serialize(state));
}

bool MatchLogWriter::writeCommand(std::int64_t time_ns, const RobotCommand &command, std::uint16_t sequence)
{
    std::uint8_t rf[fw::kMaxRfPayload];
    const size_t n = fw::serializeMessage(StationRadioFrames::radioCommand(command, sequence), rf, sizeof rf);
    return write(time_ns, MatchLogFormat::StationCommand,
                 QByteArray(reinterpret_cast<const char *>(rf), static_cast<int>(n)));
}

bool MatchLogWriter::writeTelemetry(std::int64_t time_ns, const RobotTelemetry &telemetry)
{
    std::uint8_t rf[fw::kMaxRfPayload];
    const size_t n = fw::serializeMessage(telemetry.report, rf, sizeof rf);
    return write(time_ns, MatchLogFormat::StationTelemetry,
                 QByteArray(reinterpret_cast<const char *>(rf), static_cast<int>(n)));
}

bool MatchLogWriter::sync()
{
    return m_fd >= 0 && ::fsync(m_fd) == 0;
}

} // namespace ssl::net
