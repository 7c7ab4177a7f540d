// Cost of the network and log paths at match rates. A full match with four
// cameras at 60 Hz is ~240 vision datagrams/s (~1 kB each with 22 robots).
//  1. Recording: MatchLogWriter (one write() per record, crash-safe) against
//     a baseline measured in the same run: the same bytes through a buffered
//     stdio FILE (64 kB buffer, not crash-safe: a SIGKILL loses the buffer).
//  2. Receiving: SslVisionReceiver::processDatagram (parse + validate +
//     mm→m conversion) per 22-robot frame.
//  3. Reading: MatchLogReader over the recorded file.
// Usage: bench_net_matchlog [--smoke]
#include "BenchTimer.h"

#include "net/MatchLogReader.h"
#include "net/MatchLogWriter.h"
#include "net/SslVisionPublisher.h"
#include "net/SslVisionReceiver.h"

#include "ssl_vision_wrapper.pb.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <QDir>
#include <QTemporaryDir>

#include <cstdio>
#include <cstring>
#include <string>

using namespace ssl;
using namespace ssl::net;

namespace {

DetectionFrame matchFrame(std::uint32_t k)
{
    DetectionFrame f;
    f.frameNumber = k;
    f.cameraId = static_cast<int>(k % 4);
    f.captureTime_s = 1000.0 + k / 240.0;
    f.sentTime_s = f.captureTime_s + 0.004;
    for (int team = 0; team < 2; ++team)
        for (int i = 0; i < 11; ++i) {
            RobotDetection r;
            r.robot = {team == 0 ? Team::Blue : Team::Yellow, i};
            r.position_m = {-4.0 + 0.7 * i, team == 0 ? -1.0 : 1.0};
            r.orientation_rad = 0.3 * i;
            r.pixel = {100.0 + i, 200.0 + team};
            f.robots.push_back(r);
        }
    BallDetection b;
    b.position_m = {0.1, 0.2};
    f.balls.push_back(b);
    return f;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QLoggingCategory::setFilterRules(QStringLiteral("ssl.*.info=false"));
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const int records = smoke ? 500 : 20000;
    const int reps = smoke ? 1 : 7;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.log"));

    std::vector<QByteArray> payloads;
    for (int k = 0; k < 240; ++k) {
        const DetectionFrame f = matchFrame(static_cast<std::uint32_t>(k));
        payloads.push_back(SslVisionPublisher::encode(&f, nullptr));
    }
    const size_t payloadBytes = static_cast<size_t>(payloads[0].size());

    const double ours = medianMs(reps, [&] {
        MatchLogWriter w;
        w.open(path);
        for (int i = 0; i < records; ++i)
            w.write(i * 4166666LL, MatchLogFormat::Vision2014, payloads[static_cast<size_t>(i) % payloads.size()]);
    });
    const std::string baselinePath = dir.filePath(QStringLiteral("baseline.log")).toStdString();
    const double baseline = medianMs(reps, [&] {
        std::FILE *f = std::fopen(baselinePath.c_str(), "wb");
        static char buffer[65536];
        std::setvbuf(f, buffer, _IOFBF, sizeof buffer);
        std::fwrite("SSL_LOG_FILE\0\0\0\1", 1, 16, f);
        for (int i = 0; i < records; ++i) {
            const QByteArray &p = payloads[static_cast<size_t>(i) % payloads.size()];
            char h[16] = {};
            const auto size = static_cast<std::uint32_t>(p.size());
            h[12] = static_cast<char>(size >> 24);
            h[13] = static_cast<char>(size >> 16);
            h[14] = static_cast<char>(size >> 8);
            h[15] = static_cast<char>(size);
            std::fwrite(h, 1, 16, f);
            std::fwrite(p.constData(), 1, static_cast<size_t>(p.size()), f);
        }
        std::fclose(f);
    });
    std::printf("recording %d vision records of %zu bytes:\n", records, payloadBytes);
    std::printf("  MatchLogWriter (write per record): %8.2f ms  = %6.2f us/record\n", ours, 1000.0 * ours / records);
    std::printf("  buffered stdio baseline          : %8.2f ms  = %6.2f us/record\n", baseline,
                1000.0 * baseline / records);
    std::printf("  ratio ours/baseline %.2f; at 240 records/s ours costs %.3f %% of one core\n", ours / baseline,
                100.0 * 240.0 * (ours / records) / 1000.0);

    // Every datagram with its own capture time, so none is "stale".
    std::vector<QByteArray> stream;
    for (int i = 0; i < records; ++i) {
        const DetectionFrame f = matchFrame(static_cast<std::uint32_t>(i));
        stream.push_back(SslVisionPublisher::encode(&f, nullptr));
    }
    std::uint64_t accepted = 0;
    const double receive = medianMs(reps, [&] {
        SslVisionReceiver::Options o;
        o.maxQueuedFrames = static_cast<size_t>(records);
        SslVisionReceiver rx(o);
        accepted = 0;
        size_t i = 0;
        for (const QByteArray &d : stream) {
            rx.processDatagram(d);
            if (++i % 4 == 0) // the engine takes them every cycle (4 cameras at 60 Hz)
                accepted += rx.takeDetections().size();
        }
        accepted += rx.takeDetections().size();
    });
    std::size_t robots = 0;
    const double parseOnly = medianMs(reps, [&] {
        for (const QByteArray &d : stream) {
            SSL_WrapperPacket p;
            p.ParseFromArray(d.constData(), d.size());
            robots += static_cast<std::size_t>(p.detection().robots_blue_size());
        }
    });
    std::printf("receiving 22-robot frames: %.2f us/frame (parse, validate, mm->m, queue; %llu accepted);\n"
                "  bare protobuf parse baseline %.2f us/frame; ratio %.2f\n",
                1000.0 * receive / records, static_cast<unsigned long long>(accepted), 1000.0 * parseOnly / records,
                receive / parseOnly);

    MatchLogReader::Contents c;
    const double read = medianMs(reps, [&] { MatchLogReader::readAll(path, c); });
    std::printf("reading the log back: %.2f ms for %zu records (%.2f us/record)\n", read, c.records.size(),
                1000.0 * read / static_cast<double>(std::max<size_t>(1, c.records.size())));
    return c.records.size() == static_cast<size_t>(records) ? 0 : 1;
}
