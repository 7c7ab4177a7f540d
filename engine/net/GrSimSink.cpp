#include "net/GrSimSink.h"

#include "core/Angle.h"
#include "net/NetLogging.h"

#include "grSim_Packet.pb.h"

#include <QDateTime>

#include <cmath>

namespace ssl::net {

namespace {
constexpr double kChipAngle_rad = kPi / 4.0; // grSim chips along kickspeedx/kickspeedz
constexpr double kDegPerRad = 180.0 / kPi;
} // namespace

GrSimSink::GrSimSink(const Options &options, Clock clock, QObject *parent)
    : QObject(parent)
    , m_options(options)
    , m_clock(std::move(clock))
{
    if (!m_clock)
        m_clock = [] { return static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0; };
    // Which convention: grSim reads veltangent/velnormal/velangular or wheel1…4 by the wheelsspeed flag.
    qCInfo(lcGrSim).noquote() << "grSim commands to" << m_options.target.toString() << "-" << teamText() << "-"
                              << convention()
                              << (m_options.wheelSpeeds ? "(wheel1…4, rad/s)" : "(veltangent, velnormal, velangular)");
}

GrSimSink::~GrSimSink() = default;

QString GrSimSink::sinkName() const
{
    return QStringLiteral("grSim %1, %2, %3").arg(m_options.target.toString(), teamText(), convention());
}

QString GrSimSink::teamText() const
{
    if (!m_options.team)
        return QStringLiteral("both teams");
    return QStringLiteral("%1 only").arg(teamName(*m_options.team));
}

QString GrSimSink::convention() const
{
    return m_options.wheelSpeeds ? QStringLiteral("wheel speeds") : QStringLiteral("local velocities");
}

grSim_Packet GrSimSink::commandPacket(Team team, const std::vector<RobotCommand> &commands, double timestamp_s,
                                      const WheelMapper &wheelSpeeds)
{
    grSim_Packet packet;
    grSim_Commands *c = packet.mutable_commands();
    c->set_timestamp(timestamp_s);
    c->set_isteamyellow(team == Team::Yellow);
    for (const RobotCommand &cmd : commands) {
        if (cmd.robot.team != team)
            continue;
        grSim_Robot_Command *r = c->add_robot_commands();
        r->set_id(static_cast<std::uint32_t>(std::max(0, cmd.robot.id)));
        const bool halt = cmd.halt;
        const double kick = halt ? 0.0 : std::max(0.0, cmd.kickSpeed_mps);
        r->set_kickspeedx(static_cast<float>(cmd.chip ? kick * std::cos(kChipAngle_rad) : kick));
        r->set_kickspeedz(static_cast<float>(cmd.chip ? kick * std::sin(kChipAngle_rad) : 0.0));
        r->set_veltangent(halt ? 0.0f : static_cast<float>(cmd.vx_mps));
        r->set_velnormal(halt ? 0.0f : static_cast<float>(cmd.vy_mps));
        r->set_velangular(halt ? 0.0f : static_cast<float>(cmd.omega_radps));
        r->set_spinner(!halt && cmd.dribbler_rpm > 0.0);
        r->set_wheelsspeed(static_cast<bool>(wheelSpeeds));
        if (wheelSpeeds) {
            const std::array<double, 4> w = halt ? std::array<double, 4>{} : wheelSpeeds(cmd);
            r->set_wheel1(static_cast<float>(w[0]));
            r->set_wheel2(static_cast<float>(w[1]));
            r->set_wheel3(static_cast<float>(w[2]));
            r->set_wheel4(static_cast<float>(w[3]));
        }
    }
    return packet;
}

void GrSimSink::sendCommands(const std::vector<RobotCommand> &commands)
{
    bool any[2] = {false, false};
    for (const RobotCommand &c : commands) {
        if (m_options.team && c.robot.team != *m_options.team) {
            ++m_wrongTeam;
            continue;
        }
        any[c.robot.team == Team::Yellow ? 1 : 0] = true;
    }
    const double now = m_clock();
    for (Team t : {Team::Blue, Team::Yellow})
        if (any[t == Team::Yellow ? 1 : 0])
            send(commandPacket(t, commands, now, m_options.wheelSpeeds));
}

bool GrSimSink::placeRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad, bool turnOn)
{
    grSim_Packet packet;
    grSim_RobotReplacement *r = packet.mutable_replacement()->add_robots();
    r->set_x(position_m.x());
    r->set_y(position_m.y());
    r->set_dir(orientation_rad * kDegPerRad);
    r->set_id(static_cast<std::uint32_t>(std::max(0, robot.id)));
    r->set_yellowteam(robot.team == Team::Yellow);
    r->set_turnon(turnOn);
    return send(packet);
}

bool GrSimSink::placeBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps)
{
    grSim_Packet packet;
    grSim_BallReplacement *b = packet.mutable_replacement()->mutable_ball();
    b->set_x(position_m.x());
    b->set_y(position_m.y());
    b->set_vx(velocity_mps.x());
    b->set_vy(velocity_mps.y());
    return send(packet);
}

bool GrSimSink::send(const grSim_Packet &packet)
{
    const std::string bytes = packet.SerializeAsString();
    const qint64 n = m_socket.writeDatagram(bytes.data(), static_cast<qint64>(bytes.size()), m_options.target.address,
                                            m_options.target.port);
    if (n != static_cast<qint64>(bytes.size())) {
        if (m_errors++ == 0)
            qCWarning(lcGrSim).noquote() << "grSim" << m_options.target.toString() << ":" << m_socket.errorString();
        return false;
    }
    ++m_sent;
    return true;
}

} // namespace ssl::net
