#include "SimCommand.h"

#include "SimServe.h"

#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"
#include "sim/camera/PixelFormatConverter.h"

#include <opencv2/imgcodecs.hpp>

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>

namespace ssl::app {

using namespace ssl::sim;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// "blue0:1,0,0;yellow3:0,0.5,1" → commands (robot-frame vx, vy in m/s, ω in rad/s).
bool parseDrive(const QString &text, std::vector<RobotCommand> &out, QString &error)
{
    static const QRegularExpression item(QStringLiteral(
        R"(^\s*(blue|yellow)(\d{1,2})\s*:\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*$)"));
    for (const QString &part : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const auto m = item.match(part);
        bool okX = false, okY = false, okW = false;
        RobotCommand c;
        if (m.hasMatch()) {
            c.robot = {m.captured(1) == QLatin1String("yellow") ? Team::Yellow : Team::Blue, m.captured(2).toInt()};
            c.vx_mps = m.captured(3).toDouble(&okX);
            c.vy_mps = m.captured(4).toDouble(&okY);
            c.omega_radps = m.captured(5).toDouble(&okW);
        }
        if (!m.hasMatch() || !okX || !okY || !okW || c.robot.id > 15 || !std::isfinite(c.vx_mps + c.vy_mps + c.omega_radps)) {
            error = QStringLiteral("--drive: \"%1\" is not TEAMID:vx,vy,omega (e.g. blue0:1,0,0)").arg(part.trimmed());
            return false;
        }
        out.push_back(c);
    }
    return true;
}

} // namespace

int SimCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Run the built-in simulator: robots with their real firmware, the ball, the radio link,\n"
        "and noisy detections or rendered camera frames. Built-in scenarios: thesis-testbed,\n"
        "thesis-table-5-2, division-b-11v11; or a scenario JSON file. With --serve: a server of the\n"
        "league's simulation protocol on the wall clock (SSL-Vision out, RobotControl and SimulatorCommand in)."));
    p.addHelpOption();
    p.addOptions({
        {"scenario", "Scenario name or file (default: thesis-testbed).", "NAME|FILE", "thesis-testbed"},
        {"duration", "Simulated time, s (default 2).", "S", "2"},
        {"drive", "Constant robot-frame commands, e.g. \"blue0:1,0,0;blue1:0,0.5,2\" (m/s, m/s, rad/s).", "CMDS"},
        {"output", "detections, camera or both (default detections).", "KIND", "detections"},
        {"fps", "Frame rate of detections/camera frames (default 60).", "HZ", "60"},
        {"resolution", "Camera resolution WxH (default 780x580).", "WxH", "780x580"},
        {"format", "Camera pixel format: bgr, yuyv or bayer (default bgr).", "FMT", "bgr"},
        {"realism", "Turn on lighting, vignetting, noise, colour shift, blur and occlusion."},
        {"frames", "Write every camera frame as PNG into this folder.", "DIR"},
        {"seed", "Override the scenario's seed.", "N"},
        {"json", "Print one JSON object instead of text."},
    });
    p.addOptions(SimServe::options());
    if (!p.parse(args)) {
        err << "ssl-station sim: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << "ssl-station sim: " << message << "\n";
        return 2;
    };
    bool ok = false;
    const double duration = p.value("duration").toDouble(&ok);
    if (!ok || !(duration > 0.0) || duration > 3600.0)
        return usage(QStringLiteral("--duration must be in (0, 3600] s"));
    const double fps = p.value("fps").toDouble(&ok);
    if (!ok || !(fps >= 1.0 && fps <= 1000.0))
        return usage(QStringLiteral("--fps must be in [1, 1000]"));
    SimulationSession::Options options;
    options.frameRate_hz = fps;
    const QString kind = p.value("output");
    if (kind == QLatin1String("detections"))
        options.output = SimulationSession::Output::Detections;
    else if (kind == QLatin1String("camera"))
        options.output = SimulationSession::Output::CameraFrames;
    else if (kind == QLatin1String("both"))
        options.output = SimulationSession::Output::Both;
    else
        return usage(QStringLiteral("--output must be detections, camera or both"));
    const auto res = QRegularExpression(QStringLiteral(R"(^(\d{1,5})x(\d{1,5})$)")).match(p.value("resolution"));
    if (!res.hasMatch())
        return usage(QStringLiteral("--resolution must look like 780x580"));
    options.rig.width_px = res.captured(1).toInt();
    options.rig.height_px = res.captured(2).toInt();
    const QString format = p.value("format");
    if (format == QLatin1String("bgr"))
        options.camera.format = PixelFormat::Bgr;
    else if (format == QLatin1String("yuyv"))
        options.camera.format = PixelFormat::Yuyv;
    else if (format == QLatin1String("bayer"))
        options.camera.format = PixelFormat::BayerBg;
    else
        return usage(QStringLiteral("--format must be bgr, yuyv or bayer"));
    if (p.isSet("realism"))
        options.camera.realism = CameraRealism::typical(1);
    std::vector<RobotCommand> drive;
    QString error;
    if (p.isSet("drive") && !parseDrive(p.value("drive"), drive, error))
        return usage(error);
    QString framesDir;
    if (p.isSet("frames")) {
        if (options.output == SimulationSession::Output::Detections)
            return usage(QStringLiteral("--frames needs --output camera or both"));
        framesDir = p.value("frames");
        if (!QDir().mkpath(framesDir)) {
            err << "ssl-station sim: cannot create " << framesDir << "\n";
            return 1;
        }
    }

    const ScenarioLoad load = ScenarioFile::load(ScenarioFile::resolve(p.value("scenario")));
    if (!load.scenario) {
        err << "ssl-station sim: " << load.error << "\n";
        return 1;
    }
    Scenario scenario = *load.scenario;
    if (p.isSet("seed")) {
        const qlonglong seed = p.value("seed").toLongLong(&ok);
        if (!ok || seed < 0)
            return usage(QStringLiteral("--seed must be a non-negative integer"));
        scenario.seed = static_cast<std::uint64_t>(seed);
    }
    if (!SimServe::applyRealism(p, scenario, error))
        return usage(error);
    if (p.isSet("serve"))
        return SimServe::run(p, scenario, out, err);
    for (const RobotCommand &c : drive) {
        bool known = false;
        for (const auto &r : scenario.robots)
            known = known || r.id == c.robot;
        if (!known)
            return usage(QStringLiteral("--drive: the scenario has no %1 robot %2").arg(teamName(c.robot.team)).arg(c.robot.id));
    }

    std::unique_ptr<SimulationSession> session;
    try {
        session = std::make_unique<SimulationSession>(scenario, options);
    } catch (const std::exception &e) {
        err << "ssl-station sim: " << e.what() << "\n";
        return 1;
    }
    QElapsedTimer wall;
    wall.start();
    std::size_t detectionFrames = 0, cameraFrames = 0, telemetry = 0, written = 0;
    const double slice = 1.0 / fps; // commands at the frame rate, as the match loop sends them
    const auto slices = static_cast<long long>(std::ceil(duration / slice - 1e-9));
    for (long long k = 0; k < slices; ++k) {
        if (!drive.empty())
            session->sendCommands(drive);
        // Advance to the slice's end time (not by slice lengths, which would round down and drift).
        session->advance(std::min(duration, static_cast<double>(k + 1) * slice) - session->time());
        detectionFrames += session->takeDetections().size();
        telemetry += session->takeTelemetry().size();
        for (const CameraFrame &f : session->takeCameraFrames()) {
            ++cameraFrames;
            if (framesDir.isEmpty())
                continue;
            const QString file = QDir(framesDir).filePath(
                QStringLiteral("cam%1_%2.png").arg(f.cameraId).arg(f.frameNumber, 6, 10, QLatin1Char('0')));
            // Stored as the camera delivered it would not be viewable; PNGs are BGR.
            if (!cv::imwrite(file.toStdString(), PixelFormatConverter::toBgr(f.image, f.format))) {
                err << "ssl-station sim: cannot write " << file << "\n";
                return 1;
            }
            ++written;
        }
    }
    const double wallSeconds = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    const WorldTruth truth = session->truth();

    QJsonArray robots;
    for (const RobotTruth &r : truth.robots)
        robots.append(QJsonObject{{"team", teamName(r.robot.team)},
                                  {"id", r.robot.id},
                                  {"x_m", r.position_m.x()},
                                  {"y_m", r.position_m.y()},
                                  {"orientation_deg", r.orientation_rad * kRadToDeg},
                                  {"speed_mps", r.velocity_mps.norm()}});
    QJsonObject json{{"scenario", scenario.name},
                     {"sim_time_s", session->time()},
                     {"wall_time_s", wallSeconds},
                     {"realtime_factor", wallSeconds > 0 ? session->time() / wallSeconds : 0.0},
                     {"detection_frames", static_cast<qint64>(detectionFrames)},
                     {"camera_frames", static_cast<qint64>(cameraFrames)},
                     {"frames_written", static_cast<qint64>(written)},
                     {"telemetry_reports", static_cast<qint64>(telemetry)},
                     {"radio", QJsonObject{{"packets", static_cast<qint64>(session->world().radio().sent())},
                                           {"lost", static_cast<qint64>(session->world().radio().lost())}}},
                     {"collisions", QJsonObject{{"robot_robot", static_cast<qint64>(session->world().robotCollisions())},
                                                {"robot_wall", static_cast<qint64>(session->world().wallCollisions())}}},
                     {"robots", robots}};
    if (truth.ball)
        json["ball"] = QJsonObject{{"x_m", truth.ball->position_m.x()},
                                   {"y_m", truth.ball->position_m.y()},
                                   {"z_m", truth.ball->position_m.z()}};
    if (p.isSet("json")) {
        out << QJsonDocument(json).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << "Scenario " << scenario.name << ": " << session->time() << " s simulated in " << wallSeconds << " s ("
        << json["realtime_factor"].toDouble() << "x real time)\n";
    out << detectionFrames << " detection frames, " << cameraFrames << " camera frames";
    if (written)
        out << " (" << written << " written to " << framesDir << ")";
    out << ", " << telemetry << " telemetry reports\n";
    for (const RobotTruth &r : truth.robots)
        out << QStringLiteral("  %1 %2: (%3, %4) m, %5°, %6 m/s\n")
                   .arg(teamName(r.robot.team), -6)
                   .arg(r.robot.id, 2)
                   .arg(r.position_m.x(), 0, 'f', 3)
                   .arg(r.position_m.y(), 0, 'f', 3)
                   .arg(r.orientation_rad * kRadToDeg, 0, 'f', 1)
                   .arg(r.velocity_mps.norm(), 0, 'f', 2);
    if (truth.ball)
        out << QStringLiteral("  ball: (%1, %2) m\n").arg(truth.ball->position_m.x(), 0, 'f', 3).arg(truth.ball->position_m.y(), 0, 'f', 3);
    return 0;
}

} // namespace ssl::app
