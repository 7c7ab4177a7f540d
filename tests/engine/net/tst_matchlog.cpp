#include "net/MatchLogFormat.h"
#include "net/MatchLogReader.h"
#include "net/MatchLogWriter.h"
#include "net/RefereeConversion.h"
#include "net/StationRadioFrames.h"

#include "firmware/protocol/Message.h"
#include "firmware/protocol/RadioCommand.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

using namespace ssl;
using namespace ssl::net;

namespace {

// A league-format file written by hand, byte for byte (big-endian ints).
QByteArray handBuiltLog()
{
    QByteArray b("SSL_LOG_FILE");
    b += QByteArray::fromHex("00000001"); // version 1
    // record 1: t = 0x0000000100000002 ns, type 3 (referee 2013), 2 bytes "ab"
    b += QByteArray::fromHex("0000000100000002" "00000003" "00000002") + "ab";
    // record 2: t = 1 ns later, type 99 (unknown to everyone), 0 bytes
    b += QByteArray::fromHex("0000000100000003" "00000063" "00000000");
    // record 3: t = 0x7fffffffffffffff, type 4 (vision 2014), 3 bytes 0a 01 08
    b += QByteArray::fromHex("7fffffffffffffff" "00000004" "00000003" "0a0108");
    return b;
}

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeGz(const QString &path, const QByteArray &bytes)
{
    gzFile g = gzopen(QFile::encodeName(path).constData(), "wb");
    if (!g)
        return false;
    const int n = gzwrite(g, bytes.constData(), static_cast<unsigned>(bytes.size()));
    gzclose(g);
    return n == bytes.size();
}

} // namespace

class TestMatchLog : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QString path(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }

private Q_SLOTS:
    void handBuiltFileDecodesByteForByte()
    {
        const QString p = path("hand.log");
        QVERIFY(writeFile(p, handBuiltLog()));
        MatchLogReader::Contents c;
        QString error;
        QVERIFY2(MatchLogReader::readAll(p, c, &error), qPrintable(error));
        QVERIFY(!c.truncated);
        QVERIFY(!c.corrupt);
        QCOMPARE(c.records.size(), size_t(3));
        QCOMPARE(c.records[0].receiveTime_ns, std::int64_t(4294967298LL)); // 2^32 + 2
        QCOMPARE(c.records[0].type, std::int32_t(MatchLogFormat::Referee2013));
        QCOMPARE(c.records[0].payload, QByteArray("ab"));
        QCOMPARE(c.records[1].receiveTime_ns, std::int64_t(4294967299LL));
        QCOMPARE(c.records[1].type, 99);
        QVERIFY(c.records[1].payload.isEmpty());
        QCOMPARE(c.records[2].receiveTime_ns, std::numeric_limits<std::int64_t>::max());
        QCOMPARE(c.records[2].type, 4);
        QCOMPARE(c.records[2].payload, QByteArray::fromHex("0a0108"));
    }

    void writerProducesTheSameBytes()
    {
        const QString p = path("written.log");
        MatchLogWriter w;
        QVERIFY(w.open(p));
        QVERIFY(w.write(4294967298LL, MatchLogFormat::Referee2013, QByteArray("ab")));
        QVERIFY(w.write(4294967299LL, 99, QByteArray()));
        QVERIFY(w.write(std::numeric_limits<std::int64_t>::max(), MatchLogFormat::Vision2014, QByteArray::fromHex("0a0108")));
        QCOMPARE(w.records(), std::uint64_t(3));
        w.close();
        QCOMPARE(readFile(p).toHex(), handBuiltLog().toHex());
    }

    void typedRecordsRoundTrip()
    {
        const QString p = path("typed.log");
        MatchLogWriter w;
        QVERIFY(w.open(p));
        DetectionFrame f;
        f.cameraId = 3;
        f.frameNumber = 11;
        BallDetection b;
        b.position_m = {1.0, 2.0};
        f.balls.push_back(b);
        QVERIFY(w.writeVision(1000, &f, nullptr));
        RefereeState s;
        s.command = RefereeState::Command::Stop;
        s.commandCounter = 9;
        QVERIFY(w.writeReferee(2000, s));
        RobotCommand c;
        c.robot = {Team::Yellow, 6};
        c.vx_mps = 0.25;
        c.halt = true;
        QVERIFY(w.writeCommand(3000, c, 77));
        RobotTelemetry t;
        t.robot = {Team::Blue, 2};
        t.report.address.robotId = 2;
        t.report.batteryMillivolts = 15800;
        QVERIFY(w.writeTelemetry(4000, t));
        w.close();

        MatchLogReader::Contents got;
        QVERIFY(MatchLogReader::readAll(p, got));
        QCOMPARE(got.records.size(), size_t(4));
        QCOMPARE(got.records[0].type, std::int32_t(MatchLogFormat::Vision2014));
        RefereeState back;
        QCOMPARE(got.records[1].type, std::int32_t(MatchLogFormat::Referee2013));
        QVERIFY(RefereeConversion::parse(got.records[1].payload, back));
        QCOMPARE(back.commandCounter, 9u);
        QVERIFY(back.isStop());
        QCOMPARE(got.records[2].type, std::int32_t(MatchLogFormat::StationCommand));
        fw::RadioCommand rc;
        QCOMPARE(fw::parseMessage(reinterpret_cast<const std::uint8_t *>(got.records[2].payload.constData()),
                                  static_cast<size_t>(got.records[2].payload.size()), rc),
                 fw::ParseStatus::Ok);
        QCOMPARE(int(rc.address.robotId), 6);
        QCOMPARE(int(rc.sequence), 77);
        QCOMPARE(int(rc.vxMmPerS), 250);
        QVERIFY(rc.flags & fw::kCommandFlagHalt);
        fw::Telemetry tel;
        QCOMPARE(got.records[3].type, std::int32_t(MatchLogFormat::StationTelemetry));
        QCOMPARE(fw::parseMessage(reinterpret_cast<const std::uint8_t *>(got.records[3].payload.constData()),
                                  static_cast<size_t>(got.records[3].payload.size()), tel),
                 fw::ParseStatus::Ok);
        QCOMPARE(int(tel.batteryMillivolts), 15800);
    }

    void truncatedAtEveryLengthReadsWhatIsComplete()
    {
        const QByteArray full = handBuiltLog();
        // Ends of records: 16 (header), 16+16+2 = 34, 34+16 = 50, 50+16+3 = 69.
        QCOMPARE(full.size(), 69);
        const QString p = path("cut.log");
        for (int len = 16; len < full.size(); ++len) {
            QVERIFY(writeFile(p, full.left(len)));
            MatchLogReader::Contents c;
            QVERIFY(MatchLogReader::readAll(p, c));
            const size_t complete = len >= 50 ? 2 : len >= 34 ? 1 : 0;
            const bool boundary = len == 16 || len == 34 || len == 50;
            QCOMPARE(c.records.size(), complete);
            QCOMPARE(c.truncated, !boundary);
            if (!boundary)
                QVERIFY2(c.message.contains(QStringLiteral("truncated")), qPrintable(c.message));
        }
        for (int len : {0, 5, 12, 15}) { // not even a header
            QVERIFY(writeFile(p, full.left(len)));
            MatchLogReader::Contents c;
            QString error;
            QVERIFY(!MatchLogReader::readAll(p, c, &error));
            QVERIFY2(error.contains(QStringLiteral("SSL_LOG_FILE")), qPrintable(error));
        }
    }

    void corruptAndForeignFilesAreReported()
    {
        const QString p = path("corrupt.log");
        QByteArray bad = handBuiltLog();
        bad[16 + 16 + 2 + 12] = '\xff'; // second record's size → negative
        QVERIFY(writeFile(p, bad));
        MatchLogReader::Contents c;
        QVERIFY(MatchLogReader::readAll(p, c));
        QVERIFY(c.corrupt);
        QCOMPARE(c.records.size(), size_t(1));
        QVERIFY2(c.message.contains(QStringLiteral("corrupt")), qPrintable(c.message));

        QByteArray v2 = handBuiltLog();
        v2[15] = 2;
        QVERIFY(writeFile(p, v2));
        QString error;
        QVERIFY(!MatchLogReader::readAll(p, c, &error));
        QVERIFY2(error.contains(QStringLiteral("version 2")), qPrintable(error));
        QVERIFY(!MatchLogReader::readAll(path("missing.log"), c, &error));
        QVERIFY2(error.contains(QStringLiteral("missing.log")), qPrintable(error));
    }

    void gzipLogsReadTheSame()
    {
        const QString p = path("match.log.gz");
        QVERIFY(writeGz(p, handBuiltLog()));
        QVERIFY(readFile(p).left(2) == QByteArray::fromHex("1f8b")); // really gzip
        MatchLogReader::Contents c;
        QVERIFY(MatchLogReader::readAll(p, c));
        QCOMPARE(c.records.size(), size_t(3));
        QCOMPARE(c.records[2].payload, QByteArray::fromHex("0a0108"));
        QVERIFY(!c.truncated);
        // A gzip file cut short: what decompresses is read, the rest reported.
        const QByteArray gz = readFile(p);
        QVERIFY(writeFile(p, gz.left(gz.size() - 12)));
        QVERIFY(MatchLogReader::readAll(p, c));
        QVERIFY(c.truncated || c.records.size() < 3);
    }

    void sigkillDuringRecordingLeavesAReadableFile()
    {
        const QString p = path("killed.log");
        int pipeFd[2];
        QCOMPARE(::pipe(pipeFd), 0);
        const pid_t child = ::fork();
        QVERIFY(child >= 0);
        if (child == 0) {
            // The recorder: 4 kB records as fast as it can, forever.
            ::close(pipeFd[0]);
            MatchLogWriter w;
            if (!w.open(p))
                ::_exit(3);
            QByteArray payload(4096, '\0');
            for (std::uint32_t i = 0;; ++i) {
                for (int k = 0; k < payload.size(); ++k)
                    payload[k] = static_cast<char>((i + static_cast<std::uint32_t>(k)) & 0xff);
                if (!w.write(static_cast<std::int64_t>(i) * 1000, MatchLogFormat::Vision2014, payload))
                    ::_exit(4);
                if (i == 200) {
                    const char c = 'x';
                    if (::write(pipeFd[1], &c, 1) != 1)
                        ::_exit(5);
                }
            }
        }
        ::close(pipeFd[1]);
        char c = 0;
        QCOMPARE(::read(pipeFd[0], &c, 1), ssize_t(1)); // ≥ 201 records are in
        ::close(pipeFd[0]);
        QCOMPARE(::kill(child, SIGKILL), 0);
        int status = 0;
        QCOMPARE(::waitpid(child, &status, 0), child);
        QVERIFY(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

        MatchLogReader::Contents got;
        QString error;
        QVERIFY2(MatchLogReader::readAll(p, got, &error), qPrintable(error));
        QVERIFY(!got.corrupt);
        QVERIFY(got.records.size() >= 201);
        qInfo("killed recorder: %zu complete records, tail %s", got.records.size(),
              got.truncated ? "truncated (reported)" : "clean");
        for (size_t i = 0; i < got.records.size(); ++i) {
            const MatchLogRecord &r = got.records[i];
            QCOMPARE(r.receiveTime_ns, static_cast<std::int64_t>(i) * 1000);
            QCOMPARE(r.payload.size(), 4096);
            QCOMPARE(static_cast<std::uint8_t>(r.payload[100]), static_cast<std::uint8_t>((i + 100) & 0xff));
            QCOMPARE(static_cast<std::uint8_t>(r.payload[4095]), static_cast<std::uint8_t>((i + 4095) & 0xff));
        }
        // Whatever was left after the last complete record is less than one record.
        const qint64 size = QFileInfo(p).size();
        const qint64 used = 16 + static_cast<qint64>(got.records.size()) * (16 + 4096);
        QVERIFY(size - used < 16 + 4096);
        QCOMPARE(got.truncated, size != used);
    }
};

QTEST_GUILESS_MAIN(TestMatchLog)
#include "tst_matchlog.moc"
