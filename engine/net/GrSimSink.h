#pragma once

#include "core/CommandSink.h"
#include "core/SimulatorControl.h"
#include "net/UdpEndpoint.h"

#include <Eigen/Core>

#include <QObject>
#include <QUdpSocket>

#include <array>
#include <functional>
#include <optional>

class grSim_Packet;

namespace ssl::net {

// The grSim simulator as a CommandSink: grSim_Packet datagrams to its command
// port (default 127.0.0.1:20011). One packet per team per cycle. Velocity
// mode (veltangent = robot x forward, velnormal = robot y left, velangular)
// unless a wheel mapper is set, then wheel speeds (wheelsspeed = true).
// Kick speed straight (kickspeedx) or as a 45° chip (x and z components);
// spinner on while the dribbler turns. Replacement packets place robots and
// the ball. grSim has no telemetry on this port: takeTelemetry() is empty.
class GrSimSink : public QObject, public CommandSink, public SimulatorControl
{
    Q_OBJECT
public:
    // Robot-frame command → the four wheel speeds grSim expects [rad/s].
    using WheelMapper = std::function<std::array<double, 4>(const RobotCommand &)>;
    using Clock = std::function<double()>; // seconds, for grSim_Commands.timestamp

    struct Options
    {
        UdpEndpoint target = UdpEndpoint::grSimCommands();
        std::optional<Team> team; // if set, commands for the other team are dropped (counted)
        WheelMapper wheelSpeeds;  // empty: velocity mode
    };

    explicit GrSimSink(const Options &options, Clock clock = {}, QObject *parent = nullptr);
    ~GrSimSink() override;

    // CommandSink: "grSim ADDR:PORT, blue only, local velocities".
    QString sinkName() const override;
    // Which team it drives ("blue only", "yellow only", "both teams") and
    // the command convention ("local velocities": veltangent/velnormal/
    // velangular in the robot frame; "wheel speeds": wheel1…4 in rad/s).
    QString teamText() const;
    QString convention() const;
    void sendCommands(const std::vector<RobotCommand> &commands) override;
    std::vector<RobotTelemetry> takeTelemetry() override { return {}; }

    // Replacement: positions in field metres, orientation in rad (grSim wants degrees).
    bool placeRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad, bool turnOn = true);
    bool placeBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps = Eigen::Vector2d::Zero());

    // SimulatorControl: grSim's replacement packets place robots and the ball.
    unsigned simulatorCapabilities() const override { return PlaceRobot | PlaceBall; }
    bool placeSimulatedRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad) override
    {
        return placeRobot(robot, position_m, orientation_rad);
    }
    bool placeSimulatedBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps) override
    {
        return placeBall(position_m, velocity_mps);
    }

    std::uint64_t packetsSent() const { return m_sent; }
    std::uint64_t sendErrors() const { return m_errors; }
    std::uint64_t wrongTeam() const { return m_wrongTeam; }

    // The packet for one team's commands (others in the list are ignored).
    static grSim_Packet commandPacket(Team team, const std::vector<RobotCommand> &commands, double timestamp_s,
                                      const WheelMapper &wheelSpeeds = {});

private:
    bool send(const grSim_Packet &packet);

    Options m_options;
    Clock m_clock;
    QUdpSocket m_socket{this}; // a child: moveToThread() takes it along
    std::uint64_t m_sent = 0, m_errors = 0, m_wrongTeam = 0;
};

} // namespace ssl::net
