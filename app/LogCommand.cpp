#include "LogCommand.h"

#include "net/LogPlayer.h"
#include "net/MatchLogReader.h"
#include "net/MatchLogWriter.h"
#include "net/TrackedConversion.h"
#include "net/UdpInput.h"

#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <algorithm>
#include <csignal>
#include <map>
#include <memory>
#include <set>

namespace ssl::app {

using namespace ssl::net;

int LogCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    if (args.size() > 1 && args[1] == QLatin1String("record"))
        return record(QStringList{args[0] + QStringLiteral(" record")} + args.mid(2), out, err);
    return summarise(args, out, err);
}

int LogCommand::summarise(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Summarise a match log in the league's format (SSL_LOG_FILE; .log.gz too).\n"
        "Record one with: ssl-station log record --help"));
    p.addHelpOption();
    p.addOption({"json", "Print one JSON object instead of text."});
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The log file."));
    if (!p.parse(args)) {
        err << "ssl-station log: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out << p.helpText();
        return 0;
    }
    if (p.positionalArguments().size() != 1) {
        err << QStringLiteral("ssl-station log: give exactly one log FILE (or: ssl-station log record …)\n");
        return 2;
    }
    const QString path = p.positionalArguments().first();
    MatchLogReader::Contents c;
    QString error;
    if (!MatchLogReader::readAll(path, c, &error)) {
        err << "ssl-station log: " << error << "\n";
        return 1;
    }
    std::map<std::int32_t, int> counts;
    std::set<int> cameras;
    bool geometry = false;
    // Tracker (type 5) records: per source (name + uuid) the frames, and what they saw.
    struct TrackerSummary
    {
        int decoded = 0, undecodable = 0, framesWithBall = 0, maxBalls = 0;
        std::map<std::pair<std::string, std::string>, int> sources; // (name, uuid) → records
        std::set<RobotId> robots;
    } tracker;
    for (const MatchLogRecord &r : c.records) {
        ++counts[r.type];
        if (r.type == MatchLogFormat::Tracker2020) {
            TrackerWrapperPacket w;
            if (!TrackedConversion::parse(r.payload, w)) {
                ++tracker.undecodable;
                continue;
            }
            ++tracker.sources[{w.source_name(), w.uuid()}];
            if (!w.has_tracked_frame()) {
                ++tracker.decoded;
            } else {
                DetectionFrame f;
                if (TrackedConversion::toDetectionFrame(w.tracked_frame(), f)) {
                    ++tracker.decoded;
                    for (const RobotDetection &d : f.robots)
                        tracker.robots.insert(d.robot);
                    tracker.framesWithBall += f.balls.empty() ? 0 : 1;
                    tracker.maxBalls = std::max(tracker.maxBalls, int(f.balls.size()));
                } else {
                    ++tracker.undecodable;
                }
            }
        }
        if (r.type == MatchLogFormat::Vision2014 || r.type == MatchLogFormat::Vision2010) {
            SSL_WrapperPacket w;
            if (w.ParsePartialFromArray(r.payload.constData(), r.payload.size())) {
                if (w.has_detection())
                    cameras.insert(static_cast<int>(w.detection().camera_id()));
                geometry = geometry || w.has_geometry();
            }
        }
    }
    // Records are in the order they were written, not necessarily in time order.
    std::int64_t first = 0, last = 0;
    for (size_t i = 0; i < c.records.size(); ++i) {
        const std::int64_t t = c.records[i].receiveTime_ns;
        first = i == 0 ? t : std::min(first, t);
        last = i == 0 ? t : std::max(last, t);
    }
    const double duration = static_cast<double>(last - first) * 1e-9;
    LogPlayer player(c.records);

    const bool json = p.isSet(QStringLiteral("json"));
    if (json) {
        QJsonObject o;
        o["file"] = path;
        o["records"] = static_cast<qint64>(c.records.size());
        o["duration_s"] = duration;
        o["truncated"] = c.truncated;
        o["corrupt"] = c.corrupt;
        if (!c.message.isEmpty())
            o["message"] = c.message;
        QJsonObject types;
        for (const auto &[type, n] : counts)
            types[MatchLogFormat::typeName(type)] = n;
        o["types"] = types;
        QJsonArray cams;
        for (int cam : cameras)
            cams.append(cam);
        o["cameras"] = cams;
        o["geometry"] = geometry;
        o["vision_frames"] = static_cast<qint64>(player.visionFrames());
        if (counts.count(MatchLogFormat::Tracker2020)) {
            QJsonObject t;
            t["records"] = counts[MatchLogFormat::Tracker2020];
            t["decoded"] = tracker.decoded;
            t["undecodable"] = tracker.undecodable;
            QJsonArray sources;
            for (const auto &[key, n] : tracker.sources)
                sources.append(QJsonObject{{"source_name", QString::fromStdString(key.first)},
                                           {"uuid", QString::fromStdString(key.second)},
                                           {"records", n}});
            t["sources"] = sources;
            QJsonArray robots;
            for (const RobotId &id : tracker.robots)
                robots.append(QStringLiteral("%1 %2").arg(teamName(id.team)).arg(id.id));
            t["robots"] = robots;
            t["frames_with_ball"] = tracker.framesWithBall;
            t["max_balls"] = tracker.maxBalls;
            t["replayed"] = player.replaysTracker();
            o["tracker"] = t;
        }
        if (!player.trackerMessage().isEmpty())
            o["replay"] = player.trackerMessage();
        QJsonArray events;
        for (const auto &e : player.refereeEvents()) {
            QJsonObject ev;
            ev["time_s"] = e.time_s;
            ev["command"] = RefereeState::commandName(e.state.command);
            ev["stage"] = RefereeState::stageName(e.state.stage);
            ev["score_yellow"] = e.state.yellow.score;
            ev["score_blue"] = e.state.blue.score;
            events.append(ev);
        }
        o["referee_events"] = events;
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << path << ": " << c.records.size() << " records, " << QString::number(duration, 'f', 3) << " s\n";
    for (const auto &[type, n] : counts)
        out << "  " << QStringLiteral("%1").arg(MatchLogFormat::typeName(type), -20) << n << "\n";
    out << "  vision frames " << player.visionFrames() << " from " << cameras.size() << " camera(s)"
        << (geometry ? ", with geometry" : "") << "\n";
    if (counts.count(MatchLogFormat::Tracker2020)) {
        out << "  tracker records " << counts[MatchLogFormat::Tracker2020] << " (" << tracker.undecodable
            << " undecodable) from";
        for (const auto &[key, n] : tracker.sources)
            out << " " << QString::fromStdString(key.first.empty() ? key.second : key.first) << " (" << n << ")";
        out << "\n    robots seen " << tracker.robots.size() << ":";
        for (const RobotId &id : tracker.robots)
            out << " " << teamName(id.team) << id.id;
        out << "\n    frames with a ball " << tracker.framesWithBall << ", at most " << tracker.maxBalls
            << " ball(s) in one frame\n";
    }
    if (!player.trackerMessage().isEmpty())
        out << "  " << player.trackerMessage() << "\n";
    if (c.truncated || c.corrupt)
        out << "  " << (c.truncated ? "TRUNCATED: " : "CORRUPT: ") << c.message << "\n";
    out << "  referee events: " << player.refereeEvents().size() << "\n";
    for (const auto &e : player.refereeEvents())
        out << "    " << QString::number(e.time_s, 'f', 3) << " s  " << RefereeState::commandName(e.state.command)
            << "  (" << RefereeState::stageName(e.state.stage) << ", " << e.state.yellow.score << ":"
            << e.state.blue.score << ")\n";
    return 0;
}

namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }
} // namespace

int LogCommand::record(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Record SSL-Vision and referee datagrams as they arrive into a league-format log.\n"
        "Every record is written through at once: a killed recorder leaves a readable file.\n"
        "Addresses: ADDR:PORT[@IFACE], multicast or unicast (league: vision 224.5.23.2:10006,\n"
        "grSim vision :10020, referee 224.5.23.1:10003). Stops on Ctrl-C, --duration or --records."));
    p.addHelpOption();
    p.addOptions({
        {"vision", "Listen for SSL_WrapperPacket here (type 4 records).", "ADDR:PORT"},
        {"referee", "Listen for Referee messages here (type 3 records).", "ADDR:PORT"},
        {"output", "The log file to write (truncated if it exists).", "FILE"},
        {"duration", "Stop after this many seconds (default: until interrupted).", "S"},
        {"records", "Stop after this many records.", "N"},
        {"json", "Print the result as one JSON object."},
    });
    if (!p.parse(args)) {
        err << "ssl-station log record: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out << p.helpText();
        return 0;
    }
    if (!p.isSet(QStringLiteral("output")) || (!p.isSet(QStringLiteral("vision")) && !p.isSet(QStringLiteral("referee")))) {
        err << "ssl-station log record: need --output FILE and at least one of --vision, --referee\n";
        return 2;
    }
    double duration = -1.0;
    if (p.isSet(QStringLiteral("duration"))) {
        bool ok = false;
        duration = p.value(QStringLiteral("duration")).toDouble(&ok);
        if (!ok || !(duration > 0.0)) {
            err << "ssl-station log record: --duration must be a positive number of seconds\n";
            return 2;
        }
    }
    qint64 maxRecords = -1;
    if (p.isSet(QStringLiteral("records"))) {
        bool ok = false;
        maxRecords = p.value(QStringLiteral("records")).toLongLong(&ok);
        if (!ok || maxRecords <= 0) {
            err << "ssl-station log record: --records must be a positive integer\n";
            return 2;
        }
    }
    if (!QCoreApplication::instance()) {
        err << "ssl-station log record: needs an application object\n";
        return 1;
    }

    MatchLogWriter writer;
    QString error;
    QEventLoop loop;
    InputStats visionStats, refereeStats;
    std::map<std::int32_t, qint64> counts;
    auto logDatagram = [&](std::int32_t type) {
        return [&, type](const QByteArray &d) {
            if (maxRecords >= 0 && static_cast<qint64>(writer.records()) >= maxRecords)
                return;
            if (writer.write(MatchLogWriter::nowNs(), type, d))
                ++counts[type];
            if (maxRecords >= 0 && static_cast<qint64>(writer.records()) >= maxRecords)
                loop.quit();
        };
    };
    std::vector<std::unique_ptr<UdpInput>> inputs;
    struct Source
    {
        const char *option;
        std::int32_t type;
        InputStats *stats;
    };
    for (const Source &s : {Source{"vision", MatchLogFormat::Vision2014, &visionStats},
                            Source{"referee", MatchLogFormat::Referee2013, &refereeStats}}) {
        const QString opt = QString::fromLatin1(s.option);
        if (!p.isSet(opt))
            continue;
        UdpEndpoint e;
        if (!UdpEndpoint::parse(p.value(opt), e, &error)) {
            err << "ssl-station log record: --" << opt << " " << error << "\n";
            return 2;
        }
        auto in = std::make_unique<UdpInput>();
        if (!in->open(e, 65507, &error)) {
            err << "ssl-station log record: --" << opt << ": " << error << "\n";
            return 1;
        }
        UdpInput *raw = in.get();
        auto handler = logDatagram(s.type);
        InputStats *stats = s.stats;
        QObject::connect(raw, &UdpInput::readyRead, &loop, [raw, handler, stats] { raw->drain(handler, *stats); });
        inputs.push_back(std::move(in));
    }
    if (!writer.open(p.value(QStringLiteral("output")), &error)) {
        err << "ssl-station log record: " << error << "\n";
        return 1;
    }
    g_interrupted = 0;
    auto previousInt = std::signal(SIGINT, onInterrupt);
    auto previousTerm = std::signal(SIGTERM, onInterrupt);
    QTimer interruptPoll;
    QObject::connect(&interruptPoll, &QTimer::timeout, &loop, [&] {
        if (g_interrupted)
            loop.quit();
    });
    interruptPoll.start(100);
    QElapsedTimer clock;
    clock.start();
    if (duration > 0.0)
        QTimer::singleShot(static_cast<int>(duration * 1000.0), &loop, &QEventLoop::quit);
    if (maxRecords < 0 || static_cast<qint64>(writer.records()) < maxRecords)
        loop.exec();
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    writer.close();

    const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o;
        o["output"] = writer.path();
        o["records"] = static_cast<qint64>(writer.records());
        o["bytes"] = static_cast<qint64>(writer.bytes());
        o["seconds"] = elapsed;
        o["vision"] = counts[MatchLogFormat::Vision2014];
        o["referee"] = counts[MatchLogFormat::Referee2013];
        o["oversized_or_unreadable"] = static_cast<qint64>(visionStats.rejected() + refereeStats.rejected());
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
    } else {
        out << "recorded " << writer.records() << " records (" << counts[MatchLogFormat::Vision2014] << " vision, "
            << counts[MatchLogFormat::Referee2013] << " referee) in " << QString::number(elapsed, 'f', 1) << " s to "
            << writer.path() << "\n";
    }
    return 0;
}

} // namespace ssl::app
