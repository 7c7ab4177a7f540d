#include "net/SimProtocolSink.h"

#include "net/NetLogging.h"

#include "firmware/core/RobotGeometry.h"

#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

#include <QNetworkDatagram>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ssl::net {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxReplyBytes = 65507;
// Our wheel index → the protocol's wheel (0 front left, 1 back left, 2 back right, 3 front right).
constexpr int kFrontLeft = 0, kBackLeft = 1, kBackRight = 2, kFrontRight = 3;

float f(double v)
{
    return static_cast<float>(v);
}
// Parses without protobuf's own log line per bad datagram (missing required
// fields included): the caller counts and answers it.
template <class Message>
bool parses(Message &m, const QByteArray &bytes)
{
    return m.ParsePartialFromArray(bytes.constData(), bytes.size()) && m.IsInitialized();
}
} // namespace

SimProtocolSink::SimProtocolSink(const Options &options, QObject *parent)
    : QObject(parent)
    , m_options(options)
{
    if (!(m_options.rimSpeedPerMotorRpm_mps > 0.0))
        m_options.rimSpeedPerMotorRpm_mps = defaultRimSpeedPerMotorRpm();
    // Replies come back to the port we send from: bind both sockets now.
    const QHostAddress local = m_options.address.isLoopback() ? QHostAddress(QHostAddress::LocalHost)
                                                              : QHostAddress(QHostAddress::AnyIPv4);
    for (QUdpSocket *s : {&m_robotSocket, &m_controlSocket})
        if (!s->bind(local, 0))
            qCWarning(lcSimProto).noquote() << "cannot bind a reply socket:" << s->errorString();
    qCInfo(lcSimProto).noquote() << "sending" << teamName(m_options.team) << "RobotControl to"
                                 << QStringLiteral("%1:%2").arg(m_options.address.toString()).arg(robotPort())
                                 << "(local velocities; wheel speeds for robots in wheel mode)";
}

SimProtocolSink::~SimProtocolSink() = default;

double SimProtocolSink::defaultRimSpeedPerMotorRpm()
{
    const fw::RobotGeometry g;
    return 2.0 * kPi * static_cast<double>(g.wheelRadiusM) / (60.0 * static_cast<double>(g.gearRatio));
}

bool SimProtocolSink::parseSpec(const QString &rest, Options &out, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    Options o = out;
    const int at = rest.lastIndexOf(QLatin1Char('@'));
    const QString address = at >= 0 ? rest.left(at) : rest;
    if (at >= 0) {
        // PORT or PORT,CONTROL_PORT.
        const QStringList ports = rest.mid(at + 1).split(QLatin1Char(','));
        bool ok = ports.size() <= 2;
        int values[2] = {0, 0};
        for (int i = 0; ok && i < ports.size(); ++i) {
            values[i] = ports[i].toInt(&ok);
            ok = ok && values[i] >= 1 && values[i] <= 65535;
        }
        if (!ok)
            return fail(QStringLiteral("sim-protocol: \"@%1\" must be @PORT or @PORT,CONTROL_PORT (1–65535)")
                            .arg(rest.mid(at + 1)));
        o.robotPort = static_cast<quint16>(values[0]);
        if (ports.size() == 2)
            o.controlPort = static_cast<quint16>(values[1]);
    }
    if (!address.isEmpty()) {
        const QHostAddress a(address);
        if (a.isNull() || a.protocol() != QAbstractSocket::IPv4Protocol || a.isMulticast() || a == QHostAddress::AnyIPv4)
            return fail(QStringLiteral("sim-protocol: \"%1\" is not a unicast IPv4 address "
                                       "(sim-protocol[:ADDR][@PORT], e.g. sim-protocol:127.0.0.1@10301)")
                            .arg(address));
        o.address = a;
    }
    out = o;
    return true;
}

quint16 SimProtocolSink::robotPort() const
{
    if (m_options.robotPort)
        return *m_options.robotPort;
    return m_options.team == Team::Blue ? kBluePort : kYellowPort;
}

QString SimProtocolSink::convention() const
{
    return m_wheelMode ? QStringLiteral("local velocities, wheel speeds for wheel-mode robots")
                       : QStringLiteral("local velocities");
}

QString SimProtocolSink::sinkName() const
{
    QString name = QStringLiteral("sim-protocol %1:%2, %3 only, %4")
                       .arg(m_options.address.toString())
                       .arg(robotPort())
                       .arg(teamName(m_options.team), convention());
    if (m_feedback.simulatorErrors > 0)
        name += QStringLiteral(", %1 simulator errors (last: %2)").arg(m_feedback.simulatorErrors).arg(m_feedback.lastError);
    return name;
}

sslsim::RobotControl SimProtocolSink::robotControl(Team team, const std::vector<RobotCommand> &commands,
                                                   double rimSpeedPerMotorRpm_mps)
{
    sslsim::RobotControl control;
    for (const RobotCommand &c : commands) {
        if (c.robot.team != team)
            continue;
        sslsim::RobotCommand *r = control.add_robot_commands();
        r->set_id(static_cast<std::uint32_t>(std::max(0, c.robot.id)));
        sslsim::RobotMoveCommand *move = r->mutable_move_command();
        if (c.wheelRpm) {
            sslsim::MoveWheelVelocity *w = move->mutable_wheel_velocity();
            const std::array<double, 4> rpm = c.halt ? std::array<double, 4>{} : *c.wheelRpm;
            w->set_front_left(f(rpm[kFrontLeft] * rimSpeedPerMotorRpm_mps));
            w->set_back_left(f(rpm[kBackLeft] * rimSpeedPerMotorRpm_mps));
            w->set_back_right(f(rpm[kBackRight] * rimSpeedPerMotorRpm_mps));
            w->set_front_right(f(rpm[kFrontRight] * rimSpeedPerMotorRpm_mps));
        } else {
            sslsim::MoveLocalVelocity *v = move->mutable_local_velocity();
            v->set_forward(c.halt ? 0.0f : f(c.vx_mps));
            v->set_left(c.halt ? 0.0f : f(c.vy_mps));
            v->set_angular(c.halt ? 0.0f : f(c.omega_radps));
        }
        const double kick = c.halt ? 0.0 : std::max(0.0, c.kickSpeed_mps);
        r->set_kick_speed(f(kick));
        r->set_kick_angle(kick > 0.0 && c.chip ? f(kChipAngle_deg) : 0.0f);
        r->set_dribbler_speed(c.halt ? 0.0f : f(std::max(0.0, c.dribbler_rpm)));
    }
    return control;
}

void SimProtocolSink::sendCommands(const std::vector<RobotCommand> &commands)
{
    bool any = false, wheels = false;
    for (const RobotCommand &c : commands) {
        if (c.robot.team != m_options.team) {
            ++m_wrongTeam;
            continue;
        }
        any = true;
        wheels = wheels || c.wheelRpm.has_value();
    }
    if (!any)
        return;
    m_wheelMode = wheels;
    send(m_robotSocket, robotControl(m_options.team, commands, m_options.rimSpeedPerMotorRpm_mps).SerializeAsString(),
         robotPort());
}

bool SimProtocolSink::send(QUdpSocket &socket, const std::string &bytes, quint16 port)
{
    const qint64 n = socket.writeDatagram(bytes.data(), static_cast<qint64>(bytes.size()), m_options.address, port);
    if (n != static_cast<qint64>(bytes.size())) {
        if (m_errors++ == 0)
            qCWarning(lcSimProto).noquote() << QStringLiteral("sim-protocol %1:%2:").arg(m_options.address.toString()).arg(port)
                                            << socket.errorString();
        return false;
    }
    ++m_sent;
    return true;
}

std::vector<RobotTelemetry> SimProtocolSink::takeTelemetry()
{
    poll();
    return {};
}

void SimProtocolSink::poll()
{
    readRobotReplies();
    readControlReplies();
}

void SimProtocolSink::countError(const QString &code, const QString &message)
{
    ++m_feedback.simulatorErrors;
    const QString text = message.isEmpty() ? code : QStringLiteral("%1: %2").arg(code, message);
    if (m_feedback.simulatorErrors == 1 || text != m_feedback.lastError)
        qCWarning(lcSimProto).noquote() << "simulator error" << text;
    m_feedback.lastError = text;
}

void SimProtocolSink::readRobotReplies()
{
    while (m_robotSocket.hasPendingDatagrams()) {
        const QNetworkDatagram d = m_robotSocket.receiveDatagram(kMaxReplyBytes);
        sslsim::RobotControlResponse response;
        const QByteArray bytes = d.data();
        if (!parses(response, bytes)) {
            ++m_feedback.malformedReplies;
            continue;
        }
        ++m_feedback.responses;
        for (const sslsim::SimulatorError &e : response.errors())
            countError(QString::fromStdString(e.code()), QString::fromStdString(e.message()));
        for (const sslsim::RobotFeedback &fb : response.feedback())
            if (fb.has_dribbler_ball_contact() && fb.id() <= 15)
                m_feedback.ballContact[RobotId{m_options.team, static_cast<int>(fb.id())}] = fb.dribbler_ball_contact();
    }
}

void SimProtocolSink::readControlReplies()
{
    while (m_controlSocket.hasPendingDatagrams()) {
        const QNetworkDatagram d = m_controlSocket.receiveDatagram(kMaxReplyBytes);
        sslsim::SimulatorResponse response;
        const QByteArray bytes = d.data();
        if (!parses(response, bytes)) {
            ++m_feedback.malformedReplies;
            continue;
        }
        ++m_feedback.responses;
        for (const sslsim::SimulatorError &e : response.errors())
            countError(QString::fromStdString(e.code()), QString::fromStdString(e.message()));
    }
}

bool SimProtocolSink::sendControl(const sslsim::SimulatorCommand &command)
{
    // grSim (checked against its source and a running one) answers a speed
    // with an empty SimulatorResponse and keeps running: say so once.
    if (command.control().has_simulation_speed() && !m_speedNoted) {
        m_speedNoted = true;
        qCInfo(lcSimProto).noquote()
            << QStringLiteral("simulation speed sent to %1:%2; grSim accepts it without an error but does not "
                              "pause or change speed (ER-Force's simulator and `ssl-station sim --serve` do)")
                   .arg(m_options.address.toString())
                   .arg(m_options.controlPort);
    }
    return send(m_controlSocket, command.SerializeAsString(), m_options.controlPort);
}

void SimProtocolSink::setSimulatorPaused(bool paused)
{
    sslsim::SimulatorCommand c;
    c.mutable_control()->set_simulation_speed(paused ? 0.0f : f(m_speed));
    if (sendControl(c))
        m_paused = paused;
}

void SimProtocolSink::setSimulatorSpeed(double factor)
{
    if (!(factor > 0.0 && factor <= kMaxSpeedFactor))
        throw std::invalid_argument("speed factor must be in (0, 100]");
    m_speed = factor;
    if (m_paused)
        return; // taken up on resume
    sslsim::SimulatorCommand c;
    c.mutable_control()->set_simulation_speed(f(factor));
    sendControl(c);
}

bool SimProtocolSink::placeSimulatedRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad)
{
    sslsim::SimulatorCommand c;
    sslsim::TeleportRobot *t = c.mutable_control()->add_teleport_robot();
    t->mutable_id()->set_id(static_cast<std::uint32_t>(std::max(0, robot.id)));
    t->mutable_id()->set_team(robot.team == Team::Yellow ? sslsim::YELLOW : sslsim::BLUE);
    t->set_x(f(position_m.x()));
    t->set_y(f(position_m.y()));
    t->set_orientation(f(orientation_rad));
    t->set_v_x(0.0f);
    t->set_v_y(0.0f);
    t->set_v_angular(0.0f);
    t->set_present(true);
    return sendControl(c);
}

bool SimProtocolSink::placeSimulatedBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps)
{
    sslsim::SimulatorCommand c;
    sslsim::TeleportBall *b = c.mutable_control()->mutable_teleport_ball();
    b->set_x(f(position_m.x()));
    b->set_y(f(position_m.y()));
    b->set_z(0.0f);
    b->set_vx(f(velocity_mps.x()));
    b->set_vy(f(velocity_mps.y()));
    b->set_vz(0.0f);
    return sendControl(c);
}

} // namespace ssl::net
