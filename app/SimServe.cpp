#include "SimServe.h"

#include "InterruptGuard.h"

#include "net/UdpEndpoint.h"
#include "sim/CameraSplitDetector.h"
#include "sim/SimProtocolServer.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <cmath>
#include <functional>

namespace ssl::app {

namespace {
constexpr int kSignalPoll_ms = 100;
constexpr double kMaxDuration_s = 7.0 * 24 * 3600;

// One numeric flag: read, range-checked, scaled and stored; false with a message naming the flag.
bool number(const QCommandLineParser &p, const char *flag, double min, double max, double scale,
            const std::function<void(double)> &store, QString &error)
{
    if (!p.isSet(QLatin1String(flag)))
        return true;
    bool ok = false;
    const double v = p.value(QLatin1String(flag)).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < min || v > max) {
        error = QStringLiteral("--%1 must be a number in [%2, %3]").arg(QLatin1String(flag)).arg(min).arg(max);
        return false;
    }
    store(v * scale);
    return true;
}

bool port(const QCommandLineParser &p, const char *flag, quint16 &out, QString &error)
{
    bool ok = false;
    const int v = p.value(QLatin1String(flag)).toInt(&ok);
    if (!ok || v < 0 || v > 65535) {
        error = QStringLiteral("--%1 must be a port 0–65535 (0: any free port)").arg(QLatin1String(flag));
        return false;
    }
    out = static_cast<quint16>(v);
    return true;
}
} // namespace

QList<QCommandLineOption> SimServe::options()
{
    return {
        {"serve", "Serve the league's simulation protocol on the wall clock (grSim / ER-Force compatible):\n"
                  "SSL-Vision out, RobotControl per team in, SimulatorCommand in. Until Ctrl+C or --duration."},
        {"vision", "--serve: where SSL-Vision packets go (default 127.0.0.1:10020; a multicast group\n"
                   "such as 224.5.23.2:10020 for other machines).", "ADDR:PORT", "127.0.0.1:10020"},
        {"bind", "--serve: address the command ports listen on (default 127.0.0.1).", "ADDR", "127.0.0.1"},
        {"control-port", "--serve: SimulatorCommand port (default 10300).", "PORT", "10300"},
        {"blue-port", "--serve: blue RobotControl port (default 10301).", "PORT", "10301"},
        {"yellow-port", "--serve: yellow RobotControl port (default 10302).", "PORT", "10302"},
        {"cameras", "--serve: simulated cameras, 1, 2 (halves) or 4 (quadrants); one packet each (default: scenario, else 1).", "N"},
        {"camera-overlap-mm", "Realism: each camera sees this far past its part [mm] (default 300).", "MM"},
        {"vision-delay-ms", "Realism: capture → sent [ms] (default: scenario, 0).", "MS"},
        {"vision-jitter-ms", "Realism: ± uniform on the vision delay [ms] (default 0).", "MS"},
        {"position-noise-mm", "Realism: σ of detected positions, every camera [mm] (default: scenario, 2).", "MM"},
        {"camera-noise-mm", "Realism: σ per camera id, e.g. 2,6 [mm] (default: --position-noise-mm).", "LIST"},
        {"miss-rate", "Realism: probability an object is not detected in a frame [0–1] (default 0).", "P"},
        {"edge-miss-rate", "Realism: extra miss probability near a camera's image edge [0–1] (default 0).", "P"},
        {"edge-width-mm", "Realism: width of that edge band [mm] (default 300).", "MM"},
        {"false-balls", "Realism: false ball detections per camera per second (default 0).", "RATE"},
        {"blue-delay-ms", "Realism: blue RobotControl delay [ms] (default 0).", "MS"},
        {"yellow-delay-ms", "Realism: yellow RobotControl delay [ms] (default 0).", "MS"},
        {"command-jitter-ms", "Realism: ± uniform on both teams' command delay [ms] (default 0).", "MS"},
        {"blue-loss", "Realism: probability a blue RobotControl is lost [0–1] (default 0).", "P"},
        {"yellow-loss", "Realism: probability a yellow RobotControl is lost [0–1] (default 0).", "P"},
        {"ball-deceleration", "Realism: rolling ball deceleration [m/s²] (default 0.5).", "MPS2"},
        {"ball-sliding-deceleration", "Realism: deceleration of a kicked ball while it slides, μs g [m/s²]\n"
                                      "(default 3; 0: it rolls from the kick on).", "MPS2"},
        {"ball-floor-bounce", "Realism: ball restitution on the floor [0–1] (default 0.5).", "E"},
        {"ball-wall-bounce", "Realism: ball restitution on the walls [0–1] (default 0.6).", "E"},
        {"ball-goal-bounce", "Realism: ball restitution on the goals' (foam) walls [0–1] (default 0.2).", "E"},
        {"kick-noise", "Realism: σ of the kicked ball's speed [m/s] (default 0).", "MPS"},
        {"dribbler-max-accel", "Realism: dribbler strength, the largest acceleration a held ball follows\n"
                               "[m/s²] (default: unlimited).", "MPS2"},
    };
}

bool SimServe::applyRealism(const QCommandLineParser &p, sim::Scenario &s, QString &error)
{
    sim::VisionRealism &r = s.visionRealism;
    if (p.isSet("cameras")) {
        bool ok = false;
        r.cameras = p.value("cameras").toInt(&ok);
        if (!ok || (r.cameras != 1 && r.cameras != 2 && r.cameras != 4)) {
            error = QStringLiteral("--cameras must be 1, 2 or 4");
            return false;
        }
    }
    const bool ok =
        number(p, "camera-overlap-mm", 0, 5000, 1e-3, [&](double v) { r.overlap_m = v; }, error) &&
        number(p, "vision-delay-ms", 0, 10000, 1e-3, [&](double v) { s.vision.latency_s = v; }, error) &&
        number(p, "vision-jitter-ms", 0, 10000, 1e-3, [&](double v) { r.jitter_s = v; }, error) &&
        number(p, "position-noise-mm", 0, 1000, 1e-3, [&](double v) { s.vision.position_m = v; }, error) &&
        number(p, "miss-rate", 0, 1, 1, [&](double v) { s.vision.missProbability = v; }, error) &&
        number(p, "edge-miss-rate", 0, 1, 1, [&](double v) { r.edgeMissProbability = v; }, error) &&
        number(p, "edge-width-mm", 0, 5000, 1e-3, [&](double v) { r.edgeWidth_m = v; }, error) &&
        number(p, "false-balls", 0, 1000, 1, [&](double v) { r.falseBallRate_hz = v; }, error) &&
        number(p, "blue-delay-ms", 0, 10000, 1e-3, [&](double v) { s.blueLink.delay_s = v; }, error) &&
        number(p, "yellow-delay-ms", 0, 10000, 1e-3, [&](double v) { s.yellowLink.delay_s = v; }, error) &&
        number(p, "command-jitter-ms", 0, 10000, 1e-3, [&](double v) { s.blueLink.jitter_s = s.yellowLink.jitter_s = v; }, error) &&
        number(p, "blue-loss", 0, 1, 1, [&](double v) { s.blueLink.loss = v; }, error) &&
        number(p, "yellow-loss", 0, 1, 1, [&](double v) { s.yellowLink.loss = v; }, error) &&
        number(p, "ball-deceleration", 0, 20, 1, [&](double v) { s.ballPhysics.rollingDeceleration_mps2 = v; }, error) &&
        number(p, "ball-sliding-deceleration", 0, 50, 1, [&](double v) { s.ballPhysics.slidingDeceleration_mps2 = v; }, error) &&
        number(p, "ball-floor-bounce", 0, 1, 1, [&](double v) { s.ballPhysics.floorRestitution = v; }, error) &&
        number(p, "ball-wall-bounce", 0, 1, 1, [&](double v) { s.ballPhysics.wallRestitution = v; }, error) &&
        number(p, "ball-goal-bounce", 0, 1, 1, [&](double v) { s.ballPhysics.goalRestitution = v; }, error) &&
        number(p, "kick-noise", 0, 10, 1, [&](double v) { s.body.kickSpeedNoise_mps = v; }, error) &&
        number(p, "dribbler-max-accel", 0, 1000, 1, [&](double v) { s.body.dribblerMaxAcceleration_mps2 = v; }, error);
    if (!ok)
        return false;
    if (p.isSet("camera-noise-mm")) {
        r.cameraNoise_m.clear();
        for (const QString &part : p.value("camera-noise-mm").split(QLatin1Char(','))) {
            bool fine = false;
            const double v = part.trimmed().toDouble(&fine);
            if (!fine || !(v >= 0.0 && v <= 1000.0)) {
                error = QStringLiteral("--camera-noise-mm must be σ in mm per camera, e.g. 2,6");
                return false;
            }
            r.cameraNoise_m.push_back(v * 1e-3);
        }
    }
    return sim::CameraSplitDetector::validate(s.vision, r, &error);
}

int SimServe::run(const QCommandLineParser &p, const sim::Scenario &scenario, QTextStream &out, QTextStream &err)
{
    auto usage = [&](const QString &message) {
        err << "ssl-station sim --serve: " << message << "\n";
        return 2;
    };
    sim::SimProtocolServer::Options o;
    QString why;
    if (!net::UdpEndpoint::parse(p.value("vision"), o.vision, &why))
        return usage(QStringLiteral("--vision: %1").arg(why));
    o.bind = QHostAddress(p.value("bind"));
    if (o.bind.isNull())
        return usage(QStringLiteral("--bind: \"%1\" is not an address").arg(p.value("bind")));
    if (!port(p, "control-port", o.controlPort, why) || !port(p, "blue-port", o.bluePort, why) ||
        !port(p, "yellow-port", o.yellowPort, why))
        return usage(why);
    bool ok = false;
    o.frameRate_hz = p.value("fps").toDouble(&ok);
    const double duration = p.isSet("duration") ? p.value("duration").toDouble(&ok) : 0.0;
    if (!ok || !(duration >= 0.0 && duration <= kMaxDuration_s))
        return usage(QStringLiteral("--duration must be in [0, 604800] s (0: until Ctrl+C)"));
    if (!QCoreApplication::instance()) {
        err << "ssl-station sim --serve: needs an application object\n";
        return 1;
    }
    std::unique_ptr<sim::SimProtocolServer> server;
    try {
        server = std::make_unique<sim::SimProtocolServer>(scenario, o);
    } catch (const std::exception &e) {
        err << "ssl-station sim --serve: " << e.what() << "\n";
        return 1;
    }
    if (!server->start(&why)) {
        err << "ssl-station sim --serve: " << why << "\n";
        return 1;
    }
    const bool json = p.isSet("json");
    if (!json) {
        out << QStringLiteral("sim --serve: scenario %1, %2 robots, %3 camera(s)\n")
                   .arg(scenario.name)
                   .arg(scenario.robots.size())
                   .arg(server->detector().cameraCount());
        out << QStringLiteral("  vision:  SSL-Vision to %1 at %2 Hz (Unix-time stamps)\n").arg(o.vision.toString()).arg(o.frameRate_hz);
        out << QStringLiteral("  control: SimulatorCommand on %1:%2\n").arg(o.bind.toString()).arg(server->controlPort());
        out << QStringLiteral("  robots:  RobotControl blue on %1, yellow on %2\n").arg(server->bluePort()).arg(server->yellowPort());
        out << "drive blue from the station (another terminal):\n"
            << QStringLiteral("  ssl-station run --source ssl-vision:%1 --sink sim-protocol:%2@%3 --team blue --duration 30\n")
                   .arg(o.vision.toString(), o.bind.toString())
                   .arg(server->bluePort());
        out << (duration > 0.0 ? QStringLiteral("serving for %1 s\n").arg(duration) : QStringLiteral("serving until Ctrl+C\n"));
        out.flush();
    }
    QEventLoop loop;
    QObject::connect(server.get(), &sim::SimProtocolServer::message, &loop, [&](const QString &text) {
        err << "ssl-station sim --serve: " << text << "\n";
        err.flush();
    });
    InterruptGuard interrupts;
    QTimer signalPoll;
    QObject::connect(&signalPoll, &QTimer::timeout, &loop, [&] {
        if (InterruptGuard::interrupted())
            loop.quit();
    });
    signalPoll.start(kSignalPoll_ms);
    if (duration > 0.0)
        QTimer::singleShot(static_cast<int>(std::lround(duration * 1e3)), &loop, &QEventLoop::quit);
    loop.exec();
    server->stop();

    const auto &s = server->stats();
    QJsonObject errors;
    for (const auto &[code, n] : server->errorsByCode())
        errors.insert(code, double(n));
    const QJsonObject result{
        {"scenario", scenario.name},
        {"sim_time_s", server->time()},
        {"skipped_s", s.skipped_s},
        {"vision_packets", double(s.framesPublished)},
        {"publish_errors", double(s.publishErrors)},
        {"robot_control", QJsonObject{{"blue", double(s.robotControls[0])}, {"yellow", double(s.robotControls[1])}}},
        {"robot_control_lost", QJsonObject{{"blue", double(s.robotControlsLost[0])}, {"yellow", double(s.robotControlsLost[1])}}},
        {"simulator_commands", double(s.simulatorCommands)},
        {"responses", double(s.responsesSent)},
        {"malformed", double(s.malformed)},
        {"simulator_errors", double(s.errorsSent)},
        {"errors_by_code", errors}};
    if (json) {
        out << QJsonDocument(result).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << QStringLiteral("stopped after %1 s simulated: %2 vision packets, RobotControl blue %3 (lost %4), yellow %5 "
                          "(lost %6), %7 SimulatorCommands, %8 SimulatorErrors answered (%9 malformed)\n")
               .arg(server->time(), 0, 'f', 2)
               .arg(s.framesPublished)
               .arg(s.robotControls[0])
               .arg(s.robotControlsLost[0])
               .arg(s.robotControls[1])
               .arg(s.robotControlsLost[1])
               .arg(s.simulatorCommands)
               .arg(s.errorsSent)
               .arg(s.malformed);
    return 0;
}

} // namespace ssl::app
