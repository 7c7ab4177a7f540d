#pragma once

#include "core/CommandSink.h"
#include "core/SimulatorControl.h"

#include <Eigen/Core>

#include <QHostAddress>
#include <QObject>
#include <QUdpSocket>

#include <cstdint>
#include <optional>

namespace sslsim {
class RobotControl;
class SimulatorCommand;
}

namespace ssl::net {

// A simulator that speaks the league's simulation protocol (grSim, the
// ER-Force simulator, `ssl-station sim --serve`) as a CommandSink: our team's
// commands as one RobotControl per cycle to the team's port (default 10301
// blue, 10302 yellow), other teams' commands dropped (counted). Each robot
// gets MoveLocalVelocity (forward = robot x, left = robot y, angular), or,
// for a robot the station drives in the thesis's wheel mode (RobotCommand::
// wheelRpm set), MoveWheelVelocity: each wheel's rim speed [m/s], positive
// along the thesis's drive direction Ψn (counter-clockwise about the robot
// centre; front_left = wheel 0 at Ψ = 157°, back_left = 1, back_right = 2,
// front_right = 3). Kick speed [m/s] with kick_angle 0° (straight) or 45°
// (chip); dribbler_speed in rpm. HALT sends zero velocities, no kick, no
// dribbler. The simulator's RobotControlResponse (dribbler ball contact,
// errors) arrives on the same socket and is read in takeTelemetry();
// SimulatorCommand (teleport robot/ball, simulation speed) goes to the
// control port (default 10300) for the window's simulator controls.
class SimProtocolSink : public QObject, public CommandSink, public SimulatorControl
{
    Q_OBJECT
public:
    static constexpr quint16 kControlPort = 10300;
    static constexpr quint16 kBluePort = 10301;
    static constexpr quint16 kYellowPort = 10302;
    static constexpr double kChipAngle_deg = 45.0;
    static constexpr double kMaxSpeedFactor = 100.0;

    struct Options
    {
        QHostAddress address = QHostAddress(QHostAddress::LocalHost);
        Team team = Team::Blue;
        std::optional<quint16> robotPort; // unset: kBluePort / kYellowPort by team
        quint16 controlPort = kControlPort;
        // Motor shaft rpm → wheel rim speed [m/s]: 2π r / (60 gear) of the
        // firmware's RobotGeometry (thesis 3.1: 25 mm wheels, 1:3).
        double rimSpeedPerMotorRpm_mps = 0.0; // 0: from the firmware's default geometry
    };

    explicit SimProtocolSink(const Options &options, QObject *parent = nullptr);
    ~SimProtocolSink() override;

    // "sim-protocol[:ADDR][@PORT[,CONTROL_PORT]]" (the part after the prefix):
    // false with a message for anything else. The team is not part of the spec.
    static bool parseSpec(const QString &rest, Options &out, QString *error = nullptr);

    quint16 robotPort() const;
    // CommandSink: "sim-protocol 127.0.0.1:10301, blue only, local velocities[, N simulator errors]".
    QString sinkName() const override;
    void sendCommands(const std::vector<RobotCommand> &commands) override;
    std::vector<RobotTelemetry> takeTelemetry() override; // reads the replies; never firmware telemetry
    std::optional<SinkFeedback> feedback() const override { return m_feedback; }

    // SimulatorControl over SimulatorCommand. Pause is speed 0; resume the
    // speed set before. No reset, no single step in the protocol.
    unsigned simulatorCapabilities() const override { return Pause | Speed | PlaceRobot | PlaceBall; }
    void setSimulatorPaused(bool paused) override;
    bool simulatorPaused() const override { return m_paused; }
    void setSimulatorSpeed(double factor) override; // throws std::invalid_argument outside (0, 100]
    double simulatorSpeed() const override { return m_speed; }
    bool placeSimulatedRobot(RobotId robot, const Eigen::Vector2d &position_m, double orientation_rad) override;
    bool placeSimulatedBall(const Eigen::Vector2d &position_m, const Eigen::Vector2d &velocity_mps) override;

    // Reads pending replies now (takeTelemetry() does this every cycle).
    void poll();

    std::uint64_t packetsSent() const { return m_sent; }
    std::uint64_t sendErrors() const { return m_errors; }
    std::uint64_t wrongTeam() const { return m_wrongTeam; }
    const SinkFeedback &replies() const { return m_feedback; }
    QString convention() const;

    // One cycle's RobotControl for our team (others ignored).
    static sslsim::RobotControl robotControl(Team team, const std::vector<RobotCommand> &commands,
                                             double rimSpeedPerMotorRpm_mps);
    static double defaultRimSpeedPerMotorRpm();

private:
    bool send(QUdpSocket &socket, const std::string &bytes, quint16 port);
    bool sendControl(const sslsim::SimulatorCommand &command);
    void readRobotReplies();
    void readControlReplies();
    void countError(const QString &code, const QString &message);

    Options m_options;
    QUdpSocket m_robotSocket{this};   // children: moveToThread() takes them along
    QUdpSocket m_controlSocket{this};
    SinkFeedback m_feedback;
    bool m_wheelMode = false; // the last cycle had a wheel-mode robot
    bool m_paused = false;
    bool m_speedNoted = false; // the note that grSim ignores simulation_speed, once
    double m_speed = 1.0;
    std::uint64_t m_sent = 0, m_errors = 0, m_wrongTeam = 0;
};

} // namespace ssl::net
