#include "sim/SimProtocolServer.h"

#include "core/Angle.h"
#include "net/SslVisionConversion.h"
#include "net/SslVisionPublisher.h"

#include "ssl_simulation_config.pb.h"
#include "ssl_simulation_custom_erforce_realism.pb.h"

#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

#include "firmware/core/RobotGeometry.h"

#include <QLoggingCategory>
#include <QNetworkDatagram>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

Q_LOGGING_CATEGORY(lcSimServer, "ssl.sim.server")

namespace ssl::sim {

namespace {
constexpr double kEps_s = 1e-9;
constexpr int kMaxDatagramBytes = 65507;
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kStraightKickMaxAngle_deg = 1.0; // below: a straight kick
constexpr double kChipAngle_deg = 45.0;           // our robots chip at 45° only
constexpr double kChipAngleTolerance_deg = 5.0;
// Fields the simulated world can be (config.geometry): smaller than the
// thesis's table or larger than twice division A is a mistake, not a field.
constexpr double kMinFieldSide_m = 1.0;
constexpr double kMaxFieldLength_m = 30.0;
constexpr double kMaxFieldWidth_m = 20.0;
constexpr double kMaxBoundary_m = 2.0;
// Robot specs we can simulate (config.robot_specs).
constexpr double kMinRobotRadius_m = 0.05, kMaxRobotRadius_m = 0.2;
constexpr double kMinRobotHeight_m = 0.05, kMaxRobotHeight_m = 0.5;
constexpr double kMinRobotMass_kg = 0.1, kMaxRobotMass_kg = 100.0;
constexpr double kMaxRobotSpeed_mps = 20.0, kMaxRobotAcceleration_mps2 = 50.0;
constexpr double kMaxKickSpeed_mps = 20.0;
constexpr double kNsPerS = 1e9;
// ER-Force's realism message (no package: its Any type is the bare name).
const std::string kErForceRealism = "RealismConfigErForce";

double unixSeconds()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

// Wheel rim speed [m/s] per motor shaft rpm of the firmware's geometry.
double rimSpeedPerMotorRpm()
{
    const fw::RobotGeometry g;
    return 2.0 * M_PI * static_cast<double>(g.wheelRadiusM) / (60.0 * static_cast<double>(g.gearRatio));
}

template <class Message>
bool hasUnknownFields(const Message &m)
{
    return !m.unknown_fields().empty();
}
// Parses without protobuf's own log line per bad datagram (missing required
// fields included): the caller counts and answers it.
template <class Message>
bool parses(Message &m, const QByteArray &bytes)
{
    return m.ParsePartialFromArray(bytes.constData(), bytes.size()) && m.IsInitialized();
}
} // namespace

SimProtocolServer::SimProtocolServer(const Scenario &scenario, const Options &options, QObject *parent)
    : QObject(parent)
    , m_scenario(scenario)
    , m_options(options)
    , m_session(std::make_unique<SimulationSession>(scenario, [] {
        SimulationSession::Options o;
        o.commandLinks = false; // the server's own links, per RobotControl
        return o;
    }()))
    , m_detector(scenario.field, scenario.vision, scenario.visionRealism, scenario.seed)
    , m_visionTarget(options.vision)
    , m_rng(scenario.seed ^ 0x73696d70ull)
{
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SimProtocolServer::onTick);
}

SimProtocolServer::~SimProtocolServer()
{
    stop();
}

bool SimProtocolServer::bindSocket(QUdpSocket &socket, quint16 port, const char *what, QString *error)
{
    if (socket.bind(m_options.bind, port))
        return true;
    if (error)
        *error = QStringLiteral("sim server: cannot bind the %1 port %2:%3: %4")
                     .arg(QLatin1String(what), m_options.bind.toString())
                     .arg(port)
                     .arg(socket.errorString());
    return false;
}

bool SimProtocolServer::start(QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (m_started)
        return true;
    const QHostAddress &to = m_visionTarget.address;
    if (to.isNull() || to == QHostAddress::Any || to == QHostAddress::AnyIPv4 || m_visionTarget.port == 0)
        return fail(QStringLiteral("sim server: no vision target (--vision ADDR:PORT, e.g. 127.0.0.1:10020)"));
    if (!(m_options.frameRate_hz >= 1.0 && m_options.frameRate_hz <= 1000.0))
        return fail(QStringLiteral("sim server: frame rate must be 1–1000 Hz"));
    if (!(m_options.geometryPeriod_s > 0.0) || !(m_options.tick_s > 0.0 && m_options.tick_s <= 0.1) ||
        !(m_options.maxCatchUp_s >= m_options.tick_s))
        return fail(QStringLiteral("sim server: geometry period, tick (≤ 0.1 s) and catch-up (≥ tick) must be positive"));
    for (const Scenario::CommandLink *l : {&m_scenario.blueLink, &m_scenario.yellowLink})
        if (!(l->delay_s >= 0.0) || !(l->jitter_s >= 0.0) || !(l->loss >= 0.0 && l->loss <= 1.0))
            return fail(QStringLiteral("sim server: command delay and jitter must be ≥ 0, loss in [0, 1]"));
    if (!bindSocket(m_control, m_options.controlPort, "control", error) ||
        !bindSocket(m_blue, m_options.bluePort, "blue", error) ||
        !bindSocket(m_yellow, m_options.yellowPort, "yellow", error)) {
        m_control.close();
        m_blue.close();
        m_yellow.close();
        return false;
    }
    setVisionPort(m_visionTarget.port);
    m_unixEpoch_s = unixSeconds() - m_session->time();
    m_wall.start();
    m_lastWall_ns = 0;
    m_debt_s = 0.0;
    m_started = true;
    if (m_options.wallClock)
        m_timer.start(std::max(1, static_cast<int>(std::lround(m_options.tick_s * 1e3))));
    const QString text = QStringLiteral("serving %1: vision to %2 (%3 camera%4), control %5:%6, blue %7, yellow %8")
                             .arg(m_scenario.name, m_visionTarget.toString())
                             .arg(m_detector.cameraCount())
                             .arg(m_detector.cameraCount() == 1 ? QString() : QStringLiteral("s"))
                             .arg(m_options.bind.toString())
                             .arg(controlPort())
                             .arg(bluePort())
                             .arg(yellowPort());
    qCInfo(lcSimServer).noquote() << text;
    return true;
}

void SimProtocolServer::stop()
{
    m_started = false;
    m_timer.stop();
    m_control.close();
    m_blue.close();
    m_yellow.close();
    m_frames.clear();
    m_pending[0].clear();
    m_pending[1].clear();
}

void SimProtocolServer::setVisionPort(quint16 port)
{
    m_visionTarget.port = port;
    net::SslVisionPublisher::Options po;
    po.target = m_visionTarget;
    po.multicastTtl = m_options.multicastTtl;
    m_publisher = std::make_unique<net::SslVisionPublisher>(po);
    m_nextGeometry_s = m_session->time(); // the new listener gets the geometry first
}

void SimProtocolServer::onTick()
{
    const qint64 now = m_wall.nsecsElapsed();
    const double elapsed = static_cast<double>(now - m_lastWall_ns) * 1e-9;
    m_lastWall_ns = now;
    pump(elapsed);
}

void SimProtocolServer::addError(std::vector<sslsim::SimulatorError> &errors, const QString &code, const QString &text)
{
    sslsim::SimulatorError e;
    e.set_code(code.toStdString());
    e.set_message(text.toStdString());
    errors.push_back(std::move(e));
    ++m_stats.errorsSent;
    if (m_errorCodes[code]++ == 0) { // once per code, not at the command rate
        qCWarning(lcSimServer).noquote() << code << text;
        Q_EMIT message(QStringLiteral("%1: %2").arg(code, text));
    }
}

void SimProtocolServer::readAll()
{
    handleSimulatorCommands();
    handleRobotControl(Team::Blue, m_blue);
    handleRobotControl(Team::Yellow, m_yellow);
}

void SimProtocolServer::handleRobotControl(Team team, QUdpSocket &socket)
{
    const int t = team == Team::Yellow ? 1 : 0;
    const Scenario::CommandLink &link = team == Team::Yellow ? m_scenario.yellowLink : m_scenario.blueLink;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    static const double rimPerRpm = rimSpeedPerMotorRpm();
    while (socket.hasPendingDatagrams()) {
        const QNetworkDatagram d = socket.receiveDatagram(kMaxDatagramBytes);
        const QByteArray bytes = d.data();
        std::vector<sslsim::SimulatorError> errors;
        sslsim::RobotControlResponse response;
        sslsim::RobotControl control;
        std::vector<RobotCommand> commands;
        if (!parses(control, bytes)) {
            ++m_stats.malformed;
            addError(errors, QStringLiteral("MALFORMED_ROBOT_CONTROL"),
                     QStringLiteral("%1 port: %2 bytes that are not a RobotControl").arg(teamName(team)).arg(bytes.size()));
        } else {
            if (hasUnknownFields(control))
                addError(errors, QStringLiteral("UNKNOWN_FIELD"),
                         QStringLiteral("%1 port: RobotControl with fields this simulator does not know (ignored)").arg(teamName(team)));
            for (const sslsim::RobotCommand &rc : control.robot_commands()) {
                const RobotId id{team, static_cast<int>(std::min<std::uint32_t>(rc.id(), 1000))};
                SimRobot *robot = rc.id() <= 15 ? world().robot(id) : nullptr;
                if (!robot) {
                    addError(errors, QStringLiteral("UNKNOWN_ROBOT"),
                             QStringLiteral("no %1 robot %2 on the field").arg(teamName(team)).arg(rc.id()));
                    continue;
                }
                RobotCommand c = RobotCommand::stop(id);
                if (rc.has_move_command()) {
                    const sslsim::RobotMoveCommand &m = rc.move_command();
                    if (m.has_local_velocity()) {
                        c.vx_mps = m.local_velocity().forward();
                        c.vy_mps = m.local_velocity().left();
                        c.omega_radps = m.local_velocity().angular();
                    } else if (m.has_global_velocity()) {
                        const Eigen::Vector2d v = toRobotFrame(
                            Eigen::Vector2d(m.global_velocity().x(), m.global_velocity().y()), robot->orientation());
                        c.vx_mps = v.x();
                        c.vy_mps = v.y();
                        c.omega_radps = m.global_velocity().angular();
                    } else if (m.has_wheel_velocity()) {
                        // Rim speeds along the thesis's Ψn (wheel 0 front left … 3 front right).
                        const sslsim::MoveWheelVelocity &w = m.wheel_velocity();
                        c.wheelRpm = std::array<double, 4>{w.front_left() / rimPerRpm, w.back_left() / rimPerRpm,
                                                           w.back_right() / rimPerRpm, w.front_right() / rimPerRpm};
                    }
                }
                const double kick = rc.has_kick_speed() ? static_cast<double>(rc.kick_speed()) : 0.0;
                const double angle = rc.kick_angle();
                if (std::isfinite(kick) && kick > 0.0) {
                    c.kickSpeed_mps = kick;
                    if (angle > kStraightKickMaxAngle_deg) {
                        c.chip = true;
                        if (std::abs(angle - kChipAngle_deg) > kChipAngleTolerance_deg)
                            addError(errors, QStringLiteral("UNSUPPORTED_KICK_ANGLE"),
                                     QStringLiteral("kick angle %1° taken as a 45° chip (the only angle the robots chip at)").arg(angle));
                    }
                }
                if (rc.has_dribbler_speed() && std::isfinite(rc.dribbler_speed()))
                    c.dribbler_rpm = std::max(0.0, static_cast<double>(rc.dribbler_speed()));
                if (!std::isfinite(c.vx_mps + c.vy_mps + c.omega_radps)) {
                    addError(errors, QStringLiteral("INVALID_VELOCITY"),
                             QStringLiteral("%1 robot %2: velocity is not finite (robot stopped)").arg(teamName(team)).arg(rc.id()));
                    c = RobotCommand::stop(id);
                }
                commands.push_back(c);
                sslsim::RobotFeedback *fb = response.add_feedback();
                fb->set_id(rc.id());
                fb->set_dribbler_ball_contact(world().hasBall() && robot->ballAtDribbler(world().ball()));
            }
            ++m_stats.robotControls[t];
            // The team's command link: lost, or delivered after delay ± jitter.
            const double lossDraw = unit(m_rng), jitterDraw = unit(m_rng);
            if (lossDraw < link.loss) {
                ++m_stats.robotControlsLost[t];
            } else if (!commands.empty()) {
                const double delay = std::max(0.0, link.delay_s + link.jitter_s * (2.0 * jitterDraw - 1.0));
                // A link does not reorder: never before the one queued ahead.
                double at = time() + delay;
                if (!m_pending[t].empty())
                    at = std::max(at, m_pending[t].back().deliverAt_s);
                m_pending[t].push_back({at, std::move(commands)});
            }
        }
        for (sslsim::SimulatorError &e : errors)
            *response.add_errors() = std::move(e);
        const std::string out = response.SerializeAsString();
        if (socket.writeDatagram(out.data(), static_cast<qint64>(out.size()), d.senderAddress(),
                                 static_cast<quint16>(d.senderPort())) == static_cast<qint64>(out.size()))
            ++m_stats.responsesSent;
    }
}

void SimProtocolServer::handleSimulatorCommands()
{
    while (m_control.hasPendingDatagrams()) {
        const QNetworkDatagram d = m_control.receiveDatagram(kMaxDatagramBytes);
        const QByteArray bytes = d.data();
        std::vector<sslsim::SimulatorError> errors;
        sslsim::SimulatorCommand command;
        if (!parses(command, bytes)) {
            ++m_stats.malformed;
            addError(errors, QStringLiteral("MALFORMED_SIMULATOR_COMMAND"),
                     QStringLiteral("control port: %1 bytes that are not a SimulatorCommand").arg(bytes.size()));
        } else {
            ++m_stats.simulatorCommands;
            if (hasUnknownFields(command) || (command.has_control() && hasUnknownFields(command.control())))
                addError(errors, QStringLiteral("UNKNOWN_FIELD"),
                         QStringLiteral("SimulatorCommand with fields this simulator does not know (ignored)"));
            const sslsim::SimulatorControl &c = command.control();
            if (c.has_teleport_ball()) {
                const sslsim::TeleportBall &b = c.teleport_ball();
                if (b.by_force()) {
                    addError(errors, QStringLiteral("UNSUPPORTED_BY_FORCE"), QStringLiteral("TeleportBall.by_force is not supported"));
                } else {
                    const BallTruth now = world().hasBall() ? world().ball().truth() : BallTruth{};
                    const Eigen::Vector3d p(b.has_x() ? b.x() : now.position_m.x(), b.has_y() ? b.y() : now.position_m.y(),
                                            b.has_z() ? b.z() : now.position_m.z());
                    const Eigen::Vector3d v(b.has_vx() ? b.vx() : now.velocity_mps.x(), b.has_vy() ? b.vy() : now.velocity_mps.y(),
                                            b.has_vz() ? b.vz() : now.velocity_mps.z());
                    if (!p.allFinite() || !v.allFinite() || std::abs(p.x()) > m_scenario.field.wallX() ||
                        std::abs(p.y()) > m_scenario.field.wallY())
                        addError(errors, QStringLiteral("INVALID_TELEPORT"), QStringLiteral("ball position outside the field walls or not finite"));
                    else
                        world().placeBall(p, v);
                }
            }
            for (const sslsim::TeleportRobot &t : c.teleport_robot()) {
                const sslsim::RobotId &rid = t.id();
                if (!rid.has_team() || rid.team() == sslsim::UNKNOWN || !rid.has_id() || rid.id() > 15) {
                    addError(errors, QStringLiteral("INVALID_ROBOT_ID"), QStringLiteral("TeleportRobot needs a team and an id 0–15"));
                    continue;
                }
                const RobotId id{rid.team() == sslsim::YELLOW ? Team::Yellow : Team::Blue, static_cast<int>(rid.id())};
                if (t.by_force()) {
                    addError(errors, QStringLiteral("UNSUPPORTED_BY_FORCE"), QStringLiteral("TeleportRobot.by_force is not supported"));
                    continue;
                }
                if (t.has_present() && !t.present()) {
                    world().removeRobot(id);
                    continue;
                }
                SimRobot *r = world().robot(id);
                const Eigen::Vector2d p(t.has_x() ? t.x() : (r ? r->position().x() : 0.0),
                                        t.has_y() ? t.y() : (r ? r->position().y() : 0.0));
                const double o = t.has_orientation() ? t.orientation() : (r ? r->orientation() : 0.0);
                const Eigen::Vector2d v(t.v_x(), t.v_y());
                if (!p.allFinite() || !std::isfinite(o) || !v.allFinite() || !std::isfinite(t.v_angular()) ||
                    std::abs(p.x()) > m_scenario.field.wallX() || std::abs(p.y()) > m_scenario.field.wallY()) {
                    addError(errors, QStringLiteral("INVALID_TELEPORT"),
                             QStringLiteral("%1 robot %2: position outside the field walls or not finite").arg(teamName(id.team)).arg(id.id));
                    continue;
                }
                if (!r) {
                    if (!t.present()) {
                        addError(errors, QStringLiteral("UNKNOWN_ROBOT"),
                                 QStringLiteral("no %1 robot %2 (present = true adds it)").arg(teamName(id.team)).arg(id.id));
                        continue;
                    }
                    try {
                        r = &world().addRobot(id, p, o);
                    } catch (const std::exception &e) {
                        addError(errors, QStringLiteral("CANNOT_ADD_ROBOT"), QString::fromUtf8(e.what()));
                        continue;
                    }
                }
                r->place(p, o, v, t.v_angular());
            }
            if (c.has_simulation_speed()) {
                const double s = c.simulation_speed();
                if (s == 0.0) {
                    m_paused = true;
                } else if (std::isfinite(s) && s > 0.0 && s <= kMaxSpeed) {
                    m_paused = false;
                    m_speed = s;
                } else {
                    addError(errors, QStringLiteral("INVALID_SPEED"),
                             QStringLiteral("simulation speed %1: 0 pauses, else (0, 100]").arg(s));
                }
            }
            if (command.has_config()) {
                const sslsim::SimulatorConfig &cfg = command.config();
                if (cfg.has_vision_port()) {
                    if (cfg.vision_port() >= 1 && cfg.vision_port() <= 65535)
                        setVisionPort(static_cast<quint16>(cfg.vision_port()));
                    else
                        addError(errors, QStringLiteral("INVALID_VISION_PORT"), QStringLiteral("vision_port must be 1–65535"));
                }
                handleConfig(cfg, errors);
            }
        }
        sslsim::SimulatorResponse response;
        for (sslsim::SimulatorError &e : errors)
            *response.add_errors() = std::move(e);
        const std::string out = response.SerializeAsString();
        if (m_control.writeDatagram(out.data(), static_cast<qint64>(out.size()), d.senderAddress(),
                                    static_cast<quint16>(d.senderPort())) == static_cast<qint64>(out.size()))
            ++m_stats.responsesSent;
    }
}

SimRealism SimProtocolServer::realism() const
{
    return SimRealism::of(m_scenario);
}

bool SimProtocolServer::setRealism(const SimRealism &realism, QString *error)
{
    QString why;
    if (!SimRealism::validate(realism, &why)) {
        if (error)
            *error = why;
        return false;
    }
    realism.applyTo(m_scenario);
    m_detector.setNoise(m_scenario.vision, m_scenario.visionRealism);
    m_session->setRealism(realism); // ball and robots
    return true;
}

void SimProtocolServer::handleConfig(const sslsim::SimulatorConfig &cfg, std::vector<sslsim::SimulatorError> &errors)
{
    if (cfg.has_geometry())
        applyGeometry(cfg.geometry(), errors);
    for (const sslsim::RobotSpecs &specs : cfg.robot_specs())
        applyRobotSpecs(specs, errors);
    if (cfg.has_realism_config())
        applyRealismConfig(cfg.realism_config(), errors);
}

void SimProtocolServer::applyGeometry(const SSL_GeometryData &geometry, std::vector<sslsim::SimulatorError> &errors)
{
    FieldGeometry g;
    QString why;
    if (!net::SslVisionConversion::fromProto(geometry, m_scenario.field, g, &why)) {
        addError(errors, QStringLiteral("INVALID_GEOMETRY"), QStringLiteral("config.geometry: %1 (field unchanged)").arg(why));
        return;
    }
    const auto bad = [&](const QString &what) {
        addError(errors, QStringLiteral("INVALID_GEOMETRY"), QStringLiteral("config.geometry: %1 (field unchanged)").arg(what));
    };
    if (!(g.length_m >= kMinFieldSide_m && g.length_m <= kMaxFieldLength_m) ||
        !(g.width_m >= kMinFieldSide_m && g.width_m <= kMaxFieldWidth_m))
        return bad(QStringLiteral("field %1 × %2 m outside %3–%4 × %3–%5 m")
                       .arg(g.length_m).arg(g.width_m).arg(kMinFieldSide_m).arg(kMaxFieldLength_m).arg(kMaxFieldWidth_m));
    if (!(g.boundaryWidth_m <= kMaxBoundary_m))
        return bad(QStringLiteral("boundary width %1 m over %2 m").arg(g.boundaryWidth_m).arg(kMaxBoundary_m));
    if (!(g.goalWidth_m < g.width_m) || !(g.goalDepth_m <= g.boundaryWidth_m + 1e-9))
        return bad(QStringLiteral("goal %1 m wide, %2 m deep does not fit a %3 m wide field with a %4 m boundary")
                       .arg(g.goalWidth_m).arg(g.goalDepth_m).arg(g.width_m).arg(g.boundaryWidth_m));
    if (!(g.defenseAreaWidth_m < g.width_m) || !(g.defenseAreaDepth_m < g.halfLength()))
        return bad(QStringLiteral("defense area %1 × %2 m does not fit the field").arg(g.defenseAreaDepth_m).arg(g.defenseAreaWidth_m));
    g.name = m_scenario.field.name;
    m_scenario.field = g;
    world().setField(g);
    m_detector = CameraSplitDetector(g, m_scenario.vision, m_scenario.visionRealism, m_scenario.seed ^ m_stats.simulatorCommands);
    m_nextGeometry_s = time(); // every listener hears of it with the next frame
}

void SimProtocolServer::applyRobotSpecs(const sslsim::RobotSpecs &specs, std::vector<sslsim::SimulatorError> &errors)
{
    const sslsim::RobotId &rid = specs.id();
    if (!rid.has_team() || rid.team() == sslsim::UNKNOWN || !rid.has_id() || rid.id() > 15) {
        addError(errors, QStringLiteral("INVALID_ROBOT_ID"), QStringLiteral("RobotSpecs needs a team and an id 0–15"));
        return;
    }
    const RobotId id{rid.team() == sslsim::YELLOW ? Team::Yellow : Team::Blue, static_cast<int>(rid.id())};
    const QString who = QStringLiteral("%1 robot %2").arg(teamName(id.team)).arg(id.id);
    RobotPhysicsParams body = world().bodyOf(id);
    QString invalid;
    const auto take = [&](bool has, float value, double lo, double hi, const char *field, double &into) {
        if (!has || !invalid.isEmpty())
            return;
        if (std::isfinite(value) && value >= lo && value <= hi)
            into = value;
        else
            invalid = QStringLiteral("%1 %2 outside [%3, %4]").arg(QLatin1String(field)).arg(value).arg(lo).arg(hi);
    };
    // radius and height have defaults in the protocol (0.09, 0.15): taken as sent.
    take(true, specs.radius(), kMinRobotRadius_m, kMaxRobotRadius_m, "radius", body.radius_m);
    take(true, specs.height(), kMinRobotHeight_m, kMaxRobotHeight_m, "height", body.height_m);
    take(specs.has_mass(), specs.mass(), kMinRobotMass_kg, kMaxRobotMass_kg, "mass", body.mass_kg);
    take(specs.has_max_linear_kick_speed(), specs.max_linear_kick_speed(), 0.0, kMaxKickSpeed_mps, "max_linear_kick_speed",
         body.maxKickSpeed_mps);
    take(specs.has_max_chip_kick_speed(), specs.max_chip_kick_speed(), 0.0, kMaxKickSpeed_mps, "max_chip_kick_speed",
         body.maxChipSpeed_mps);
    take(specs.has_center_to_dribbler(), specs.center_to_dribbler(), 0.0, kMaxRobotRadius_m, "center_to_dribbler",
         body.frontDistance_m);
    if (invalid.isEmpty() && !(body.frontDistance_m < body.radius_m))
        invalid = QStringLiteral("center_to_dribbler %1 m is not inside the radius %2 m").arg(body.frontDistance_m).arg(body.radius_m);
    QStringList unsupported;
    if (specs.has_limits()) {
        const sslsim::RobotLimits &l = specs.limits();
        take(l.has_vel_absolute_max(), l.vel_absolute_max(), 0.1, kMaxRobotSpeed_mps, "limits.vel_absolute_max", body.topSpeed_mps);
        if (l.has_acc_speedup_absolute_max() && invalid.isEmpty()) {
            // The tyres' friction limit is the acceleration: along x the four
            // give (μ g / 4) Σ|cos ψ| (RobotPhysicsParams), so μ for the asked one.
            const fw::RobotGeometry g;
            double sumCos = 0.0;
            for (float a : g.wheelAngleDeg)
                sumCos += std::abs(std::cos(static_cast<double>(a) * kDegToRad));
            double accel = 0.0;
            take(true, l.acc_speedup_absolute_max(), 0.1, kMaxRobotAcceleration_mps2, "limits.acc_speedup_absolute_max", accel);
            if (invalid.isEmpty())
                body.frictionCoefficient = 4.0 * accel / (9.81 * sumCos);
        }
        if (l.has_acc_brake_absolute_max())
            unsupported << QStringLiteral("limits.acc_brake_absolute_max (braking has the same tyre friction as speeding up)");
        if (l.has_acc_speedup_angular_max() || l.has_acc_brake_angular_max())
            unsupported << QStringLiteral("limits.acc_*_angular_max (the angular acceleration follows from the tyres and the inertia)");
        if (l.has_vel_angular_max())
            unsupported << QStringLiteral("limits.vel_angular_max (the angular top speed follows from the wheels' top speed)");
    }
    if (specs.has_wheel_angles())
        unsupported << QStringLiteral("wheel_angles (the firmware's wheel geometry, thesis Table 5.1, drives every robot)");
    if (specs.custom_size() > 0)
        unsupported << QStringLiteral("custom (no simulator-specific robot specs here)");
    if (!invalid.isEmpty()) {
        addError(errors, QStringLiteral("INVALID_ROBOT_SPEC"), QStringLiteral("%1: %2 (specs unchanged)").arg(who, invalid));
        return;
    }
    for (const QString &u : unsupported)
        addError(errors, QStringLiteral("UNSUPPORTED_ROBOT_SPEC"), QStringLiteral("%1: %2 ignored").arg(who, u));
    world().setRobotBody(id, body);
}

void SimProtocolServer::applyRealismConfig(const sslsim::RealismConfig &config, std::vector<sslsim::SimulatorError> &errors)
{
    for (const google::protobuf::Any &any : config.custom()) {
        const std::string &url = any.type_url();
        const std::string type = url.substr(url.rfind('/') + 1);
        if (type != kErForceRealism && type != "sslsim." + kErForceRealism) {
            addError(errors, QStringLiteral("UNSUPPORTED_REALISM"),
                     QStringLiteral("realism_config: unknown type \"%1\" (only %2)")
                         .arg(QString::fromStdString(url), QString::fromStdString(kErForceRealism)));
            continue;
        }
        RealismConfigErForce e;
        if (!e.ParseFromString(any.value())) {
            addError(errors, QStringLiteral("MALFORMED_REALISM"), QStringLiteral("realism_config: RealismConfigErForce does not parse"));
            continue;
        }
        SimRealism r = realism();
        QStringList unsupported;
        auto same = [](float a, float b) { return std::abs(a - b) < 1e-6f; };
        if (e.has_stddev_ball_p() && e.has_stddev_robot_p() && !same(e.stddev_ball_p(), e.stddev_robot_p()))
            unsupported << QStringLiteral("stddev_ball_p ≠ stddev_robot_p (one position σ for every object here; neither applied)");
        else if (e.has_stddev_robot_p() || e.has_stddev_ball_p())
            r.vision.position_m = e.has_stddev_robot_p() ? e.stddev_robot_p() : e.stddev_ball_p();
        if (e.has_stddev_robot_phi())
            r.vision.orientation_rad = e.stddev_robot_phi();
        if (e.has_missing_ball_detections() && e.has_missing_robot_detections() &&
            !same(e.missing_ball_detections(), e.missing_robot_detections()))
            unsupported << QStringLiteral("missing_ball_detections ≠ missing_robot_detections (one miss rate here; neither applied)");
        else if (e.has_missing_ball_detections() || e.has_missing_robot_detections())
            r.vision.missProbability = e.has_missing_robot_detections() ? e.missing_robot_detections() : e.missing_ball_detections();
        if (e.has_camera_overlap())
            r.visionRealism.overlap_m = e.camera_overlap();
        if (e.has_robot_command_loss())
            r.blueLink.loss = r.yellowLink.loss = e.robot_command_loss();
        if (e.has_vision_delay())
            r.vision.latency_s = static_cast<double>(e.vision_delay()) / kNsPerS;
        if (e.has_vision_processing_time() && std::abs(static_cast<double>(e.vision_processing_time()) / kNsPerS - r.vision.latency_s) > 1e-6)
            unsupported << QStringLiteral("vision_processing_time ≠ vision_delay (t_sent is the send time here)");
        if (e.has_simulate_dribbling() && !e.simulate_dribbling())
            r.dribblerMaxAcceleration_mps2 = std::numeric_limits<double>::infinity(); // glued
        if (e.has_stddev_ball_area() && e.stddev_ball_area() != 0.0f)
            unsupported << QStringLiteral("stddev_ball_area (no ball area in our detections)");
        if (e.has_enable_invisible_ball() && e.enable_invisible_ball())
            unsupported << QStringLiteral("enable_invisible_ball (occlusion by robots is not simulated)");
        if (e.has_dribbler_ball_detections() && e.dribbler_ball_detections() != 0.0f)
            unsupported << QStringLiteral("dribbler_ball_detections (false balls appear anywhere in view: --false-balls)");
        if (e.has_camera_position_error() && e.camera_position_error() != 0.0f)
            unsupported << QStringLiteral("camera_position_error (cameras are not calibrated here)");
        if (e.has_robot_response_loss() && e.robot_response_loss() != 0.0f)
            unsupported << QStringLiteral("robot_response_loss (every RobotControlResponse is sent)");
        if (e.has_object_position_offset() && e.object_position_offset() != 0.0f)
            unsupported << QStringLiteral("object_position_offset (no systematic offset modelled)");
        QString why;
        if (!setRealism(r, &why))
            addError(errors, QStringLiteral("INVALID_REALISM"), QStringLiteral("RealismConfigErForce: %1 (realism unchanged)").arg(why));
        for (const QString &u : unsupported)
            addError(errors, QStringLiteral("UNSUPPORTED_REALISM"), QStringLiteral("RealismConfigErForce.%1").arg(u));
    }
}

void SimProtocolServer::publishDue()
{
    while (m_publisher && !m_frames.empty() && m_frames.front().sentTime_s <= time() + kEps_s) {
        DetectionFrame f = std::move(m_frames.front());
        m_frames.pop_front();
        f.captureTime_s += m_unixEpoch_s;
        f.sentTime_s += m_unixEpoch_s;
        const bool withGeometry = time() + kEps_s >= m_nextGeometry_s;
        if (withGeometry)
            m_nextGeometry_s = time() + m_options.geometryPeriod_s;
        QString why;
        const bool ok = withGeometry ? m_publisher->publish(f, m_scenario.field, &why) : m_publisher->publish(f, &why);
        if (ok) {
            ++m_stats.framesPublished;
        } else if (m_stats.publishErrors++ == 0) {
            qCWarning(lcSimServer).noquote() << why;
            Q_EMIT message(why);
        }
    }
}

void SimProtocolServer::pump(double elapsed_s)
{
    if (!m_started)
        return;
    readAll();
    if (!m_paused && std::isfinite(elapsed_s) && elapsed_s > 0.0)
        m_debt_s += elapsed_s * m_speed;
    const double maxDebt = m_options.maxCatchUp_s * std::max(1.0, m_speed);
    if (m_debt_s > maxDebt) {
        m_stats.skipped_s += m_debt_s - maxDebt;
        m_debt_s = maxDebt;
    }
    const double dt = world().config().physicsStep_s;
    const double framePeriod = 1.0 / m_options.frameRate_hz;
    while (m_debt_s + kEps_s >= dt) {
        m_debt_s -= dt;
        for (int t = 0; t < 2; ++t) {
            while (!m_pending[t].empty() && m_pending[t].front().deliverAt_s <= time() + kEps_s) {
                m_stats.robotCommands[t] += m_pending[t].front().commands.size();
                m_session->sendCommands(m_pending[t].front().commands);
                m_pending[t].pop_front();
            }
        }
        if (time() + kEps_s >= m_nextFrame_s) {
            for (DetectionFrame &f : m_detector.detect(m_session->truth()))
                m_frames.push_back(std::move(f));
            std::stable_sort(m_frames.begin(), m_frames.end(),
                             [](const DetectionFrame &a, const DetectionFrame &b) { return a.sentTime_s < b.sentTime_s; });
            m_nextFrame_s += framePeriod;
        }
        m_session->advance(dt);
        publishDue();
    }
    // The session's own detections and the robots' telemetry have no one to go to.
    m_session->takeDetections();
    m_session->takeTelemetry();
}

} // namespace ssl::sim
