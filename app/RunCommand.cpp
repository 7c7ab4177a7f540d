#include "RunCommand.h"

#include "core/Angle.h"
#include "ClockReport.h"

#include "loop/Engine.h"
#include "loop/LogReplaySource.h"
#include "loop/PortFactory.h"
#include "loop/SimulatedVisionSource.h"
#include "net/GrSimSink.h"
#include "net/SimProtocolSink.h"
#include "net/RefereeReceiver.h"
#include "net/SslVisionReceiver.h"
#include "net/XBeeSerialLink.h"
#include "vision/ThresholdsFile.h"
#include "loop/TrackingQualityMeter.h"
#include "sim/ScenarioFile.h"
#include "sim/SimulationSession.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>
#include <map>

namespace ssl::app {

namespace {

constexpr double kRadToDeg = 180.0 / kPi;
// "Reached": within these of the goal, and staying there to the end.
constexpr double kReachDistance_m = 0.02;
constexpr double kReachAngle_rad = 2.0 * kPi / 180.0;
// The thesis's measured capture → command latency (4.3).
constexpr double kThesisLatency_s = 0.150;

struct Goal
{
    RobotId robot;
    loop::Pose pose;
};

// "blue0:1,0.5;blue1:-1,0,90" → goals (x, y in m, optional heading in degrees).
bool parseGoals(const QString &text, std::vector<Goal> &out, QString &error)
{
    static const QRegularExpression item(QStringLiteral(
        R"(^\s*(blue|yellow)(\d{1,2})\s*:\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*(?:,\s*([-+0-9.eE]+)\s*)?$)"));
    for (const QString &part : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const auto m = item.match(part);
        bool okX = false, okY = false, okA = true;
        Goal g;
        if (m.hasMatch()) {
            g.robot = {m.captured(1) == QLatin1String("yellow") ? Team::Yellow : Team::Blue, m.captured(2).toInt()};
            g.pose.position_m = {m.captured(3).toDouble(&okX), m.captured(4).toDouble(&okY)};
            if (!m.captured(5).isEmpty())
                g.pose.orientation_rad = m.captured(5).toDouble(&okA) / kRadToDeg;
        }
        if (!m.hasMatch() || !okX || !okY || !okA || g.robot.id > 15 || !g.pose.position_m.allFinite() ||
            (g.pose.orientation_rad && !std::isfinite(*g.pose.orientation_rad))) {
            error = QStringLiteral("--goto: \"%1\" is not TEAMID:x,y[,heading_deg] (e.g. blue0:1,0.5,90)").arg(part.trimmed());
            return false;
        }
        out.push_back(g);
    }
    return true;
}

QJsonObject latencyJson(const loop::LatencySummary &s, double scale)
{
    return {{"p50", s.p50_s * scale}, {"p99", s.p99_s * scale}, {"max", s.max_s * scale}, {"samples", double(s.samples)}};
}

struct RobotRecord
{
    double pathLength_m = 0.0;
    double maxSpeed_mps = 0.0;
    double lastOutside_s = 0.0;
    bool everInside = false;
    Eigen::Vector2d last = Eigen::Vector2d::Zero();
    bool hasLast = false;
};

QJsonObject refereeJson(const net::RefereeState &r)
{
    return {{"stage", net::RefereeState::stageName(r.stage)},
            {"command", net::RefereeState::commandName(r.command)},
            {"command_counter", double(r.commandCounter)},
            {"score_yellow", r.yellow.score},
            {"score_blue", r.blue.score}};
}

QJsonObject inputJson(const net::InputStats &s)
{
    return {{"datagrams", double(s.datagrams)}, {"accepted", double(s.accepted)}, {"rejected", double(s.rejected())},
            {"dropped", double(s.dropped)}};
}

const char *modeName(loop::GameMode m)
{
    switch (m) {
    case loop::GameMode::Running: return "running";
    case loop::GameMode::Stopped: return "stopped";
    case loop::GameMode::Halted: return "halted";
    }
    return "?";
}

// A goal driven on a live source, as the station's tracker saw it (there is
// no ground truth there): the start, the closest approach, how far past the
// goal it went along the start → goal line, the fastest tracked speed and
// when it last entered the reach circle for good (wall seconds after start).
struct LiveGoalRecord
{
    std::optional<Eigen::Vector2d> start_m;
    double maxSpeed_mps = 0.0;
    double overshoot_m = 0.0;
    double lastOutside_s = 0.0;
    bool everInside = false;
    bool inside = false;

    void add(const Goal &g, const tracking::TrackedRobot &r, double t_s)
    {
        if (!start_m)
            start_m = r.position_m;
        maxSpeed_mps = std::max(maxSpeed_mps, r.velocity_mps.norm());
        const Eigen::Vector2d line = g.pose.position_m - *start_m;
        if (line.norm() > kReachDistance_m)
            overshoot_m = std::max(overshoot_m, (r.position_m - g.pose.position_m).dot(line.normalized()));
        const double heading = g.pose.orientation_rad
                                   ? std::abs(std::remainder(r.orientation_rad - *g.pose.orientation_rad, 2 * kPi))
                                   : 0.0;
        inside = (r.position_m - g.pose.position_m).norm() < kReachDistance_m && heading < kReachAngle_rad;
        if (!inside)
            lastOutside_s = t_s;
        everInside = everInside || inside;
    }
};

// A live or replayed source on the wall clock: no ground truth, so the
// report is what came in and what went out.
QJsonObject plannerJson(const loop::Engine &engine)
{
    const loop::PlannerSummary p = engine.plannerSummary();
    return {{"motion", loop::motionModeName(engine.config().motionMode)},
            {"time_us", QJsonObject{{"p50", p.p50_us}, {"p99", p.p99_us}, {"frame_p99", p.frameP99_us}}},
            {"states", QJsonObject{{"direct", double(p.direct)}, {"detour", double(p.detour)}, {"braking", double(p.braking)}}},
            {"goal_blocked", double(p.blocked)}};
}

// The match AI: which playbook, the play it ended in, and what the stages
// before the output cost per frame (world, strategy, motion, safety).
QJsonObject matchJson(const loop::Engine &engine)
{
    const auto snap = engine.snapshot();
    const loop::LatencySummary c = engine.beforeOutputSummary();
    return {{"playbook", loop::playbookName(engine.config().playbook)},
            {"play", snap ? ai::playName(snap->play) : QStringLiteral("-")},
            {"before_output_us", QJsonObject{{"p50", c.p50_s * 1e6}, {"p99", c.p99_s * 1e6}, {"max", c.max_s * 1e6},
                                              {"frames", double(c.samples)}}}};
}

QString matchText(const loop::Engine &engine)
{
    const auto snap = engine.snapshot();
    const loop::LatencySummary c = engine.beforeOutputSummary();
    return QStringLiteral("  match: playbook %1, play %2; world+strategy+motion+safety %3 us p50 / %4 us p99 per frame\n")
        .arg(loop::playbookName(engine.config().playbook), snap ? ai::playName(snap->play) : QStringLiteral("-"))
        .arg(c.p50_s * 1e6, 0, 'f', 1)
        .arg(c.p99_s * 1e6, 0, 'f', 1);
}

QString plannerText(const loop::Engine &engine)
{
    if (engine.config().motionMode == loop::MotionMode::Thesis)
        return QStringLiteral("  motion: thesis go-to-point with the collision guard\n");
    const loop::PlannerSummary p = engine.plannerSummary();
    return QStringLiteral("  motion: planned, %1 us p50 / %2 us p99 per robot replan, %3 us p99 per frame;"
                          " robot-frames direct %4, detour %5, braking %6, goal blocked %7\n")
        .arg(p.p50_us, 0, 'f', 1)
        .arg(p.p99_us, 0, 'f', 1)
        .arg(p.frameP99_us, 0, 'f', 1)
        .arg(p.direct)
        .arg(p.detour)
        .arg(p.braking)
        .arg(p.blocked);
}

int runLive(const QString &sourceSpec, const QString &sinkSpec, const loop::PortFactory::SourceOptions &options,
            const std::optional<QString> &refereeSpec, const std::vector<Goal> &goals, double duration, bool json,
            const loop::EngineConfig &config, QTextStream &out, QTextStream &err)
{
    QString error;
    const auto source = loop::PortFactory::createSource(sourceSpec, options, &error);
    if (!source) {
        err << "ssl-station run: " << error << "\n";
        return 2;
    }
    // The grSim sink filters by team too (it would otherwise freeze the
    // other team with our zero commands).
    const auto sink = loop::PortFactory::createSink(sinkSpec, nullptr, &error, config.ourTeam);
    if (!sink) {
        err << "ssl-station run: " << error << "\n";
        return 2;
    }
    std::shared_ptr<net::RefereeReceiver> referee;
    if (refereeSpec) {
        referee = loop::PortFactory::createReferee(*refereeSpec, &error);
        if (!referee) {
            err << "ssl-station run: " << error << "\n";
            return 2;
        }
    }
    loop::Engine engine(config);
    loop::PortFactory::attach(engine, *source);
    engine.setSink(sink->sink);
    engine.setReferee(referee);
    for (const Goal &g : goals)
        engine.setIntent(loop::GoToIntent{g.robot, g.pose});

    QElapsedTimer wall;
    wall.start();
    std::vector<LiveGoalRecord> goalRecords(goals.size());
    QObject::connect(&engine, &loop::Engine::snapshotReady, &engine, [&](const loop::WorldSnapshotPtr &s) {
        if (!s)
            return;
        const double t = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
        for (size_t i = 0; i < goals.size(); ++i)
            if (const loop::RobotStatus *st = s->robot(goals[i].robot); st && st->tracked)
                goalRecords[i].add(goals[i], *st->tracked, t);
    });
    QEventLoop loop;
    QTimer::singleShot(static_cast<int>(std::lround(duration * 1e3)), &loop, &QEventLoop::quit);
    engine.start();
    loop.exec();
    engine.stop();
    const double wallSeconds = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    const auto snap = engine.snapshot();

    QJsonArray robots;
    std::uint64_t commands = 0;
    if (snap) {
        for (const auto &r : snap->robots) {
            QJsonObject o{{"team", teamName(r.robot.team)}, {"id", r.robot.id}, {"commands_sent", double(r.commandsSent)},
                          {"telemetry_received", double(r.telemetryReceived)}, {"task", loop::taskName(r.task)},
                          {"role", ai::roleName(r.role)}, {"skill", ai::skillName(r.skill)}};
            commands += r.commandsSent;
            if (r.tracked) {
                o.insert("x_m", r.tracked->position_m.x());
                o.insert("y_m", r.tracked->position_m.y());
                o.insert("orientation_deg", r.tracked->orientation_rad * kRadToDeg);
            }
            if (std::isfinite(r.packetLoss))
                o.insert("packet_loss", r.packetLoss);
            for (size_t i = 0; i < goals.size(); ++i) {
                const Goal &g = goals[i];
                const LiveGoalRecord &rec = goalRecords[i];
                if (g.robot != r.robot)
                    continue;
                o.insert("goal", QJsonArray{g.pose.position_m.x(), g.pose.position_m.y()});
                if (r.tracked) {
                    o.insert("error_m", (r.tracked->position_m - g.pose.position_m).norm());
                    if (g.pose.orientation_rad)
                        o.insert("heading_error_deg",
                                 std::abs(std::remainder(r.tracked->orientation_rad - *g.pose.orientation_rad, 2 * kPi)) *
                                     kRadToDeg);
                }
                o.insert("overshoot_m", rec.overshoot_m);
                o.insert("max_speed_mps", rec.maxSpeed_mps);
                o.insert("arrived", r.arrived);
                o.insert("goal_blocked", r.goalBlocked);
                o.insert("time_to_reach_s", rec.everInside && rec.inside ? QJsonValue(rec.lastOutside_s) : QJsonValue(QJsonValue::Null));
            }
            robots.append(o);
        }
    }
    QJsonObject received{{"frames_used", double(snap ? snap->framesUsed : 0)},
                         {"frames_dropped", double(snap ? snap->framesDropped : 0)}};
    if (source->sslVision) {
        received.insert("ssl_vision", inputJson(source->sslVision->stats()));
        received.insert("geometry_updates", double(source->sslVision->geometryUpdates()));
    }
    if (source->log) {
        received.insert("log_position_s", source->log->time());
        received.insert("log_duration_s", source->log->player().duration_s());
        received.insert("log_frames", double(source->log->player().visionFrames()));
    }
    if (referee)
        received.insert("referee", inputJson(referee->stats()));
    QJsonObject sent{{"sink", sink->description}, {"commands", double(commands)}};
    if (sink->grSim) {
        sent.insert("packets", double(sink->grSim->packetsSent()));
        sent.insert("send_errors", double(sink->grSim->sendErrors()));
        sent.insert("other_team_dropped", double(sink->grSim->wrongTeam()));
        sent.insert("convention", sink->grSim->convention());
    }
    if (sink->simProtocol) {
        sink->simProtocol->poll();
        const SinkFeedback &fb = sink->simProtocol->replies();
        QJsonObject contact;
        for (const auto &[id, c] : fb.ballContact)
            contact.insert(QStringLiteral("%1%2").arg(teamName(id.team)).arg(id.id), c);
        sent.insert("packets", double(sink->simProtocol->packetsSent()));
        sent.insert("send_errors", double(sink->simProtocol->sendErrors()));
        sent.insert("other_team_dropped", double(sink->simProtocol->wrongTeam()));
        sent.insert("convention", sink->simProtocol->convention());
        sent.insert("responses", double(fb.responses));
        sent.insert("simulator_errors", double(fb.simulatorErrors));
        sent.insert("malformed_replies", double(fb.malformedReplies));
        sent.insert("last_error", fb.lastError);
        sent.insert("ball_contact", contact);
    }
    if (sink->radio) {
        sent.insert("bytes_written", double(sink->radio->bytesWritten()));
        sent.insert("commands_dropped", double(sink->radio->commandsDropped()));
    }
    QJsonObject result{{"source", sourceSpec},
                       {"source_description", source->description},
                       {"wall_s", wallSeconds},
                       {"mode", modeName(engine.mode())},
                       {"robots", robots},
                       {"received", received},
                       {"sent", sent},
                       {"latency_ms", snap ? latencyJson(snap->latency, 1e3) : QJsonObject{}},
                       {"loop_us", snap ? latencyJson(snap->loopTime, 1e6) : QJsonObject{}},
                       {"planner", plannerJson(engine)},
                       {"match", matchJson(engine)}};
    if (engine.referee())
        result.insert("referee_state", refereeJson(*engine.referee()));
    if (source->sslVision)
        result.insert("clock", ClockReport::json(source->sslVision->clocks()));
    engine.setReferee(nullptr);
    if (json) {
        out << QJsonDocument(result).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << QStringLiteral("%1: %2 s on the wall clock, mode %3\n").arg(source->description).arg(wallSeconds, 0, 'f', 2).arg(QLatin1String(modeName(engine.mode())));
    out << QStringLiteral("  received: %1 frames used, %2 dropped (late)\n")
               .arg(snap ? snap->framesUsed : 0)
               .arg(snap ? snap->framesDropped : 0);
    if (source->sslVision)
        for (const auto &[camera, c] : source->sslVision->clocks())
            out << QStringLiteral("  camera %1 clock: %2\n").arg(camera).arg(ClockReport::text(c));
    if (snap)
        out << QStringLiteral("  latency p50 %1 ms, p99 %2 ms\n")
                   .arg(snap->latency.p50_s * 1e3, 0, 'f', 2)
                   .arg(snap->latency.p99_s * 1e3, 0, 'f', 2);
    out << QStringLiteral("  sent: %1 commands to %2\n").arg(commands).arg(sink->description);
    out << plannerText(engine);
    out << matchText(engine);
    for (const auto &v : robots) {
        const QJsonObject o = v.toObject();
        out << QStringLiteral("  %1 %2: %3 commands").arg(o["team"].toString()).arg(o["id"].toInt()).arg(o["commands_sent"].toDouble());
        if (o.contains("x_m"))
            out << QStringLiteral(", tracked at (%1, %2) m").arg(o["x_m"].toDouble(), 0, 'f', 3).arg(o["y_m"].toDouble(), 0, 'f', 3);
        if (o.contains("error_m"))
            out << QStringLiteral(", %1 mm from goal, overshoot %2 mm, max %3 m/s, reached %4")
                       .arg(o["error_m"].toDouble() * 1e3, 0, 'f', 1)
                       .arg(o["overshoot_m"].toDouble() * 1e3, 0, 'f', 1)
                       .arg(o["max_speed_mps"].toDouble(), 0, 'f', 2)
                       .arg(o["time_to_reach_s"].isNull() ? QStringLiteral("never")
                                                          : QStringLiteral("at %1 s").arg(o["time_to_reach_s"].toDouble(), 0, 'f', 2));
        out << "\n";
    }
    if (engine.referee())
        out << QStringLiteral("  referee: %1, %2, yellow %3 : %4 blue\n")
                   .arg(net::RefereeState::stageName(engine.referee()->stage),
                        net::RefereeState::commandName(engine.referee()->command))
                   .arg(engine.referee()->yellow.score)
                   .arg(engine.referee()->blue.score);
    return 0;
}

} // namespace

int RunCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Run the match loop headless on virtual time: the simulator's detections (or camera\n"
        "frames), the tracker, go-to-point with the collision guard, the simulated radio and\n"
        "the robots' firmware. Goals: --goto \"blue0:1,0.5,90;blue1:-1,0\" (m, m, optional deg)."));
    p.addHelpOption();
    p.addOptions({
        {"scenario", "Scenario name or file (default: thesis-testbed).", "NAME|FILE", "thesis-testbed"},
        {"source", "sim (the simulator's detections; default), sim-frames (its rendered cameras through vision),\n"
                   "camera:SPEC (index, /dev/videoN, file, folder, pattern, URL; needs --calib),\n"
                   "ssl-vision[:ADDR:PORT] (default 224.5.23.2:10006) or log:FILE.", "SRC", "sim"},
        {"sink", "simulator (default with sim sources), none (default otherwise), grsim[:ADDR:PORT]\n"
                 "(default 127.0.0.1:20011), sim-protocol[:ADDR][@PORT[,CONTROL]] (the league's simulation protocol;\n"
                 "default 127.0.0.1, port 10301 blue / 10302 yellow by --team) or radio:PORT[@BAUD].", "SINK"},
        {"calib", "Camera calibration file (camera sources).", "FILE"},
        {"thresholds", "Colour thresholds file (camera sources; default: the built-in one).", "FILE"},
        {"referee", "Listen to the game controller on ADDR:PORT (e.g. 224.5.23.1:10003).", "ADDR:PORT"},
        {"team", "The team the station plays: blue or yellow (default: the scenario's, else blue).\n"
                 "Only its robots get commands; the other team is tracked and avoided.", "TEAM"},
        {"motion", "How goals are driven: planned (default: time-optimal trajectories around the\n"
                   "other robots, replanned every frame) or thesis (go-to-point + collision guard).",
         "planned|thesis", "planned"},
        {"playbook", "Who plays our robots: operator (default: only what --goto asks), station (the match AI)\n"
                     "or baseline (the simple opponent: chase the ball, kick at the goal).",
         "operator|station|baseline", "operator"},
        {"goto", "Goals, e.g. \"blue0:1,0.5,90;blue1:-1,0\" (our team's robots only).", "GOALS"},
        {"duration", "Simulated time, s (default 5).", "S", "5"},
        {"seed", "Override the scenario's seed.", "N"},
        {"vision-latency-ms", "Capture → detection delay of the simulated vision (e.g. 150 as in the thesis).", "MS"},
        {"online-update", "sim-frames and camera sources: slow online colour update every N frames (1-100000):\n"
                          "the classes and the overall brightness follow daylight, never onto the carpet.", "N"},
        {"auto-exposure", "sim-frames and camera sources: the station steers the camera's exposure so the carpet\n"
                          "stays as bright as when the thresholds were set and the markers below 255\n"
                          "(a camera whose backend cannot set it: a warning, and it runs on unchanged)."},
        {"json", "Print one JSON object instead of text."},
        {"vision-stamps", "ssl-vision sources: convert (default) the sender's t_capture to our clock with the\n"
                          "estimated per-camera offset, or trust them as our clock (a synchronised machine).",
         "convert|trust", "convert"},
    });
    if (!p.parse(args)) {
        err << "ssl-station run: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << "ssl-station run: " << message << "\n";
        return 2;
    };
    bool ok = false;
    const double duration = p.value("duration").toDouble(&ok);
    if (!ok || !(duration > 0.0) || duration > 3600.0)
        return usage(QStringLiteral("--duration must be in (0, 3600] s"));
    const QString source = p.value("source");
    std::vector<Goal> goals;
    QString error;
    if (p.isSet("goto") && !parseGoals(p.value("goto"), goals, error))
        return usage(error);
    std::optional<Team> team;
    if (p.isSet("team")) {
        team = parseTeam(p.value("team"));
        if (!team)
            return usage(QStringLiteral("--team must be blue or yellow, not \"%1\"").arg(p.value("team")));
    }
    const auto checkGoals = [&](Team ours) -> QString {
        for (const Goal &g : goals)
            if (g.robot.team != ours)
                return QStringLiteral("--goto: %1%2 is not ours (the station plays %3; --team %1 to play %1)")
                    .arg(teamName(g.robot.team))
                    .arg(g.robot.id)
                    .arg(teamName(ours));
        return {};
    };
    loop::EngineConfig config;
    if (const auto mode = loop::parseMotionMode(p.value("motion")))
        config.motionMode = *mode;
    else
        return usage(QStringLiteral("--motion must be planned or thesis, not \"%1\"").arg(p.value("motion")));
    if (const auto book = loop::parsePlaybook(p.value("playbook")))
        config.playbook = *book;
    else
        return usage(QStringLiteral("--playbook must be operator, station or baseline, not \"%1\"").arg(p.value("playbook")));
    const bool simulated = loop::PortFactory::isSimulatorSource(source);
    const QString sinkSpec = p.isSet("sink") ? p.value("sink") : simulated ? QStringLiteral("simulator") : QStringLiteral("none");
    const std::optional<QString> refereeSpec = p.isSet("referee") ? std::optional<QString>(p.value("referee")) : std::nullopt;
    const QString stamps = p.value("vision-stamps");
    if (stamps != QLatin1String("convert") && stamps != QLatin1String("trust"))
        return usage(QStringLiteral("--vision-stamps must be convert or trust, not \"%1\"").arg(stamps));
    int onlineEvery = 0;
    if (p.isSet("online-update")) {
        onlineEvery = p.value("online-update").toInt(&ok);
        if (!ok || onlineEvery < 1 || onlineEvery > 100000)
            return usage(QStringLiteral("--online-update must be a number of frames 1-100000, not \"%1\"").arg(p.value("online-update")));
        if (source == QLatin1String("sim") || source.startsWith(QLatin1String("ssl-vision")) || source.startsWith(QLatin1String("log:")))
            return usage(QStringLiteral("--online-update needs a source that runs our vision (sim-frames or camera:SPEC)"));
    }
    const bool autoExposure = p.isSet("auto-exposure");
    if (autoExposure
        && (source == QLatin1String("sim") || source.startsWith(QLatin1String("ssl-vision")) || source.startsWith(QLatin1String("log:"))))
        return usage(QStringLiteral("--auto-exposure needs a source that runs our vision (sim-frames or camera:SPEC)"));
    if (!simulated) {
        loop::PortFactory::SourceOptions options;
        options.onlineUpdateEvery_frames = onlineEvery;
        options.autoExposure = autoExposure;
        options.calibrationPath = p.value("calib");
        options.thresholdsPath = p.value("thresholds");
        options.trustVisionStamps = stamps == QLatin1String("trust");
        config.ourTeam = team.value_or(Team::Blue);
        if (const QString bad = checkGoals(config.ourTeam); !bad.isEmpty())
            return usage(bad);
        return runLive(source, sinkSpec, options, refereeSpec, goals, duration, p.isSet("json"), config, out, err);
    }
    if (sinkSpec != QLatin1String("simulator") && sinkSpec != QLatin1String("none"))
        return usage(QStringLiteral("--sink: with the simulator as the source, the sink is simulator or none"));
    if (refereeSpec)
        return usage(QStringLiteral("--referee needs a live source (the simulator runs on virtual time)"));

    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::resolve(p.value("scenario")));
    if (!load.scenario) {
        err << "ssl-station run: " << load.error << "\n";
        return 1;
    }
    sim::Scenario scenario = *load.scenario;
    if (p.isSet("seed")) {
        const qlonglong seed = p.value("seed").toLongLong(&ok);
        if (!ok || seed < 0)
            return usage(QStringLiteral("--seed must be a non-negative integer"));
        scenario.seed = static_cast<std::uint64_t>(seed);
    }
    if (p.isSet("vision-latency-ms")) {
        const double ms = p.value("vision-latency-ms").toDouble(&ok);
        if (!ok || !(ms >= 0.0 && ms <= 1000.0))
            return usage(QStringLiteral("--vision-latency-ms must be in [0, 1000]"));
        scenario.vision.latency_s = ms * 1e-3;
    }
    config.ourTeam = team.value_or(scenario.ourTeam.value_or(Team::Blue));
    config.ourSide = scenario.ourSide.value_or(config.ourSide);
    if (const QString bad = checkGoals(config.ourTeam); !bad.isEmpty())
        return usage(bad);
    for (const Goal &g : goals) {
        bool known = false;
        for (const auto &r : scenario.robots)
            known = known || r.id == g.robot;
        if (!known)
            return usage(QStringLiteral("--goto: the scenario has no %1 robot %2").arg(teamName(g.robot.team)).arg(g.robot.id));
    }

    sim::SimulationSession::Options options;
    if (source == QLatin1String("sim-frames"))
        options.output = sim::SimulationSession::Output::CameraFrames;
    // The thesis's cameras (1.2.2): 780 × 580 at 60 fps, one over each half.
    options.rig.width_px = 780;
    options.rig.height_px = 580;
    auto session = std::make_shared<sim::SimulationSession>(scenario, options);
    loop::Engine engine(config);
    engine.useSimulation(session);
    if (sinkSpec == QLatin1String("none"))
        engine.setSink(nullptr);
    if (source == QLatin1String("sim-frames")) {
        const vision::ThresholdsLoad th = vision::ThresholdsFile::load(vision::ThresholdsFile::defaultPath());
        if (!th.thresholds) {
            err << "ssl-station run: " << th.error << "\n";
            return 1;
        }
        vision::VisionConfig visionConfig;
        visionConfig.onlineColorUpdate = onlineEvery > 0;
        if (onlineEvery > 0)
            visionConfig.onlineUpdateEvery_frames = onlineEvery;
        visionConfig.autoExposure = autoExposure;
        engine.setSource(std::make_shared<loop::SimulatedVisionSource>(session, *th.thresholds, visionConfig));
    }
    for (const Goal &g : goals)
        engine.setIntent(loop::GoToIntent{g.robot, g.pose});

    loop::TrackingQualityMeter atThesisLatency, atMeasuredLatency;
    std::map<RobotId, RobotRecord> records;
    const double step = session->world().config().physicsStep_s;
    const auto wallCollisions0 = session->world().wallCollisions();
    QElapsedTimer wall;
    wall.start();
    std::uint64_t lastCycle = 0;
    while (session->time() < duration - 1e-9) {
        engine.runFor(step);
        const sim::WorldTruth truth = session->truth();
        atThesisLatency.addTruth(truth);
        atMeasuredLatency.addTruth(truth);
        for (const auto &r : truth.robots) {
            RobotRecord &rec = records[r.robot];
            if (rec.hasLast)
                rec.pathLength_m += (r.position_m - rec.last).norm();
            rec.last = r.position_m;
            rec.hasLast = true;
            rec.maxSpeed_mps = std::max(rec.maxSpeed_mps, r.velocity_mps.norm());
            for (const Goal &g : goals) {
                if (g.robot != r.robot)
                    continue;
                const double heading = g.pose.orientation_rad ? std::abs(std::remainder(r.orientation_rad - *g.pose.orientation_rad, 2 * kPi)) : 0.0;
                const bool inside = (r.position_m - g.pose.position_m).norm() < kReachDistance_m && heading < kReachAngle_rad;
                if (!inside)
                    rec.lastOutside_s = truth.time_s;
                rec.everInside = rec.everInside || inside;
            }
        }
        const auto snap = engine.snapshot();
        if (snap && snap->cycle != lastCycle) {
            lastCycle = snap->cycle;
            atThesisLatency.addEstimate(snap->detections, snap->tracked);
            atThesisLatency.addPrediction(engine.tracker().world(snap->tracked.time_s + kThesisLatency_s));
            atMeasuredLatency.addPrediction(snap->predicted);
        }
    }
    const double wallSeconds = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    const auto snap = engine.snapshot();
    const sim::WorldTruth truth = session->truth();

    QJsonArray robots;
    for (const auto &r : truth.robots) {
        const RobotRecord &rec = records[r.robot];
        QJsonObject o{{"team", teamName(r.robot.team)},
                      {"id", r.robot.id},
                      {"x_m", r.position_m.x()},
                      {"y_m", r.position_m.y()},
                      {"orientation_deg", r.orientation_rad * kRadToDeg},
                      {"path_length_m", rec.pathLength_m},
                      {"max_speed_mps", rec.maxSpeed_mps}};
        if (const loop::RobotStatus *st = snap ? snap->robot(r.robot) : nullptr; st && st->task == loop::TaskKind::Play) {
            o.insert("role", ai::roleName(st->role));
            o.insert("skill", ai::skillName(st->skill));
        }
        for (const Goal &g : goals) {
            if (g.robot != r.robot)
                continue;
            o.insert("goal", QJsonArray{g.pose.position_m.x(), g.pose.position_m.y()});
            o.insert("error_m", (r.position_m - g.pose.position_m).norm());
            if (g.pose.orientation_rad)
                o.insert("heading_error_deg", std::abs(std::remainder(r.orientation_rad - *g.pose.orientation_rad, 2 * kPi)) * kRadToDeg);
            const bool reached = rec.everInside && rec.lastOutside_s < truth.time_s - step / 2;
            o.insert("time_to_reach_s", reached ? QJsonValue(rec.lastOutside_s + step) : QJsonValue(QJsonValue::Null));
        }
        robots.append(o);
    }
    const auto thesis = atThesisLatency.figures();
    const auto measured = atMeasuredLatency.figures();
    QJsonObject tracking{{"raw_rmse_mm", thesis.rawRmse_m * 1e3},
                         {"tracked_rmse_mm", thesis.trackedRmse_m * 1e3},
                         {"predicted_150ms_rmse_mm", thesis.predictedRmse_m * 1e3},
                         {"predicted_at_horizon_rmse_mm", measured.predictedRmse_m * 1e3},
                         {"horizon_ms", snap ? snap->predictionHorizon_s * 1e3 : 0.0}};
    QJsonObject result{
        {"scenario", scenario.name},
        {"source", source},
        {"duration_s", truth.time_s},
        {"wall_s", wallSeconds},
        {"robots", robots},
        {"collisions", QJsonObject{{"robot_robot", double(session->world().robotCollisions())},
                                   {"robot_wall", double(session->world().wallCollisions() - wallCollisions0)}}},
        {"latency_ms", snap ? latencyJson(snap->latency, 1e3) : QJsonObject{}},
        {"loop_us", snap ? latencyJson(snap->loopTime, 1e6) : QJsonObject{}},
        {"frames", QJsonObject{{"used", double(snap ? snap->framesUsed : 0)}, {"dropped", double(snap ? snap->framesDropped : 0)}}},
        {"tracking", tracking},
        {"planner", plannerJson(engine)},
        {"match", matchJson(engine)},
    };
    if (p.isSet("json")) {
        out << QJsonDocument(result).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << QStringLiteral("%1: %2 s simulated in %3 s\n").arg(scenario.name).arg(truth.time_s, 0, 'f', 2).arg(wallSeconds, 0, 'f', 2);
    for (const auto &v : robots) {
        const QJsonObject o = v.toObject();
        out << QStringLiteral("  %1 %2 at (%3, %4) m, %5°, path %6 m, max %7 m/s")
                   .arg(o["team"].toString())
                   .arg(o["id"].toInt())
                   .arg(o["x_m"].toDouble(), 0, 'f', 3)
                   .arg(o["y_m"].toDouble(), 0, 'f', 3)
                   .arg(o["orientation_deg"].toDouble(), 0, 'f', 1)
                   .arg(o["path_length_m"].toDouble(), 0, 'f', 2)
                   .arg(o["max_speed_mps"].toDouble(), 0, 'f', 2);
        if (o.contains("goal"))
            out << QStringLiteral(", %1 mm from goal, reached %2")
                       .arg(o["error_m"].toDouble() * 1e3, 0, 'f', 1)
                       .arg(o["time_to_reach_s"].isNull() ? QStringLiteral("never") : QStringLiteral("at %1 s").arg(o["time_to_reach_s"].toDouble(), 0, 'f', 2));
        out << "\n";
    }
    out << QStringLiteral("  collisions: %1 robot-robot, %2 robot-wall\n")
               .arg(session->world().robotCollisions())
               .arg(session->world().wallCollisions() - wallCollisions0);
    if (snap)
        out << QStringLiteral("  latency p50 %1 ms, p99 %2 ms; loop p50 %3 us, p99 %4 us\n")
                   .arg(snap->latency.p50_s * 1e3, 0, 'f', 2)
                   .arg(snap->latency.p99_s * 1e3, 0, 'f', 2)
                   .arg(snap->loopTime.p50_s * 1e6, 0, 'f', 1)
                   .arg(snap->loopTime.p99_s * 1e6, 0, 'f', 1);
    out << plannerText(engine);
    out << matchText(engine);
    out << QStringLiteral("  tracking: raw %1 mm, tracked %2 mm, predicted 150 ms %3 mm, at horizon %4 mm (RMSE)\n")
               .arg(thesis.rawRmse_m * 1e3, 0, 'f', 2)
               .arg(thesis.trackedRmse_m * 1e3, 0, 'f', 2)
               .arg(thesis.predictedRmse_m * 1e3, 0, 'f', 2)
               .arg(measured.predictedRmse_m * 1e3, 0, 'f', 2);
    return 0;
}

} // namespace ssl::app
