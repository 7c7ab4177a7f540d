#include "ListenCommand.h"

#include "ClockReport.h"

#include "net/RefereeReceiver.h"
#include "net/SslVisionReceiver.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <map>

namespace ssl::app {

using namespace ssl::net;

namespace {
QJsonObject statsJson(const InputStats &s)
{
    QJsonObject o;
    o["datagrams"] = static_cast<qint64>(s.datagrams);
    o["accepted"] = static_cast<qint64>(s.accepted);
    o["malformed"] = static_cast<qint64>(s.malformed);
    o["oversized"] = static_cast<qint64>(s.oversized);
    o["stale"] = static_cast<qint64>(s.stale);
    o["wrong"] = static_cast<qint64>(s.wrong);
    return o;
}
} // namespace

int ListenCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Listen to SSL-Vision and the game controller and report what arrives.\n"
        "Addresses: ADDR:PORT[@IFACE] (multicast joins the group on IFACE)."));
    p.addHelpOption();
    p.addOptions({
        {"vision", "SSL-Vision address (default 224.5.23.2:10006; grSim: 224.5.23.2:10020, or where its\n"
                   "\"Vision multicast address\" setting points, e.g. 127.0.0.1:10020).", "ADDR:PORT",
         UdpEndpoint::sslVision().toString()},
        {"source", "The same as --vision, in run's spelling: ssl-vision[:ADDR:PORT].", "ssl-vision[:ADDR:PORT]"},
        {"referee", "Game controller address (default 224.5.23.1:10003).", "ADDR:PORT",
         UdpEndpoint::referee().toString()},
        {"no-vision", "Do not listen for vision."},
        {"no-referee", "Do not listen for the referee."},
        {"duration", "Seconds to listen (default 3).", "S", "3"},
        {"json", "Print one JSON object instead of text."},
    });
    if (!p.parse(args)) {
        err << "ssl-station listen: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out << p.helpText();
        return 0;
    }
    bool ok = false;
    const double duration = p.value(QStringLiteral("duration")).toDouble(&ok);
    if (!ok || !(duration > 0.0) || duration > 86400.0) {
        err << "ssl-station listen: --duration must be a positive number of seconds\n";
        return 2;
    }
    const bool wantVision = !p.isSet(QStringLiteral("no-vision"));
    bool wantReferee = !p.isSet(QStringLiteral("no-referee"));
    if (!wantVision && !wantReferee) {
        err << "ssl-station listen: nothing to listen to\n";
        return 2;
    }
    QString error;
    SslVisionReceiver::Options vo;
    RefereeReceiver::Options ro;
    // run's source spec works here too (users copy it from the run line).
    QString visionSpec = p.value(QStringLiteral("vision"));
    if (p.isSet(QStringLiteral("source"))) {
        const QString source = p.value(QStringLiteral("source"));
        if (p.isSet(QStringLiteral("vision"))) {
            err << "ssl-station listen: give --vision or --source, not both\n";
            return 2;
        }
        if (source == QLatin1String("ssl-vision"))
            visionSpec = UdpEndpoint::sslVision().toString();
        else if (source.startsWith(QLatin1String("ssl-vision:")))
            visionSpec = source.mid(static_cast<int>(qstrlen("ssl-vision:")));
        else {
            err << "ssl-station listen: --source must be ssl-vision[:ADDR:PORT], not \"" << source << "\"\n";
            return 2;
        }
    }
    if ((wantVision && !UdpEndpoint::parse(visionSpec, vo.endpoint, &error)) ||
        (wantReferee && !UdpEndpoint::parse(p.value(QStringLiteral("referee")), ro.endpoint, &error))) {
        err << "ssl-station listen: " << error << "\n";
        return 2;
    }
    if (!QCoreApplication::instance()) {
        err << "ssl-station listen: needs an application object\n";
        return 1;
    }
    SslVisionReceiver vision(vo);
    RefereeReceiver referee(ro);
    if (wantVision && !vision.open(&error)) {
        err << "ssl-station listen: vision: " << error << "\n";
        return 1;
    }
    if (wantReferee && !referee.open(&error)) {
        // The default group needs a multicast route (none on a laptop off
        // the network, or next to a grSim on 127.0.0.1): say so, keep vision.
        if (p.isSet(QStringLiteral("referee")) || !wantVision) {
            err << "ssl-station listen: referee: " << error << "\n";
            return 1;
        }
        err << QStringLiteral("ssl-station listen: referee: %1 \u2014 listening to vision only (--no-referee to skip)\n").arg(error);
        wantReferee = false;
    }
    std::map<int, int> framesPerCamera;
    int robots = 0, balls = 0;
    QEventLoop loop;
    QObject::connect(&vision, &SslVisionReceiver::detectionsAvailable, &loop, [&] {
        for (const DetectionFrame &f : vision.takeDetections()) {
            ++framesPerCamera[f.cameraId];
            robots += static_cast<int>(f.robots.size());
            balls += static_cast<int>(f.balls.size());
        }
    });
    QTimer::singleShot(static_cast<int>(duration * 1000.0), &loop, &QEventLoop::quit);
    loop.exec();
    for (const DetectionFrame &f : vision.takeDetections())
        ++framesPerCamera[f.cameraId];
    referee.poll();

    int frames = 0;
    for (const auto &[cam, n] : framesPerCamera)
        frames += n;
    const auto &last = referee.latest();
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o;
        o["duration_s"] = duration;
        if (wantVision) {
            QJsonObject v;
            v["address"] = vo.endpoint.toString();
            v["frames"] = frames;
            QJsonObject cams;
            for (const auto &[cam, n] : framesPerCamera)
                cams[QString::number(cam)] = n;
            v["frames_per_camera"] = cams;
            v["robot_detections"] = robots;
            v["ball_detections"] = balls;
            if (auto g = vision.geometry()) {
                v["field_length_m"] = g->length_m;
                v["field_width_m"] = g->width_m;
            }
            v["stats"] = statsJson(vision.stats());
            v["clock"] = ClockReport::json(vision.clocks());
            o["vision"] = v;
        }
        if (wantReferee) {
            QJsonObject r;
            r["address"] = ro.endpoint.toString();
            r["stats"] = statsJson(referee.stats());
            if (referee.clock().locked)
                r["clock"] = ClockReport::json(referee.clock());
            if (last) {
                r["command"] = RefereeState::commandName(last->command);
                r["stage"] = RefereeState::stageName(last->stage);
                r["score_yellow"] = last->yellow.score;
                r["score_blue"] = last->blue.score;
            }
            o["referee"] = r;
        }
        out << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return 0;
    }
    if (wantVision) {
        out << "vision " << vo.endpoint.toString() << ": " << frames << " frames in " << duration << " s ("
            << QString::number(frames / duration, 'f', 1) << " Hz)";
        for (const auto &[cam, n] : framesPerCamera)
            out << ", camera " << cam << ": " << n;
        out << "\n";
        if (auto g = vision.geometry())
            out << QStringLiteral("  geometry: field %1 \u00d7 %2 m\n").arg(g->length_m).arg(g->width_m);
        // Each camera's clock against ours: what latency and prediction use.
        for (const auto &[cam, c] : vision.clocks())
            out << QStringLiteral("  camera %1 clock: %2\n").arg(cam).arg(ClockReport::text(c));
        const InputStats &s = vision.stats();
        out << "  rejected: " << s.malformed << " malformed, " << s.oversized << " oversized, " << s.stale
            << " stale, " << s.wrong << " unusable\n";
    }
    if (wantReferee) {
        out << "referee " << ro.endpoint.toString() << ": " << referee.stats().accepted << " messages";
        if (last)
            out << ", last " << RefereeState::commandName(last->command) << " in " << RefereeState::stageName(last->stage)
                << ", score " << last->yellow.score << ":" << last->blue.score;
        out << "\n";
        if (referee.clock().locked)
            out << QStringLiteral("  game controller clock: %1\n").arg(ClockReport::text(referee.clock()));
    }
    return 0;
}

} // namespace ssl::app
