#pragma once

#include "core/DetectionFrame.h"
#include "net/UdpEndpoint.h"
#include "sim/CameraSplitDetector.h"
#include "sim/Scenario.h"
#include "sim/SimRealism.h"
#include "sim/SimulationSession.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTimer>
#include <QUdpSocket>

#include <deque>
#include <map>
#include <memory>
#include <random>

namespace sslsim {
class RealismConfig;
class RobotSpecs;
class SimulatorConfig;
class SimulatorError;
}
class SSL_GeometryData;
namespace ssl::net {
class SslVisionPublisher;
}

namespace ssl::sim {

// The built-in simulator as a server of the league's simulation protocol, so
// any team's software that drives grSim or the ER-Force simulator can drive
// ours (`ssl-station sim --serve`):
//  - SSL-Vision out: one SSL_WrapperPacket per simulated camera per frame
//    (CameraSplitDetector: 1, 2 or 4 cameras with overlap), geometry once per
//    geometry period; stamps in Unix seconds, as SSL-Vision's.
//  - RobotControl in on the blue and yellow ports: each team's robots only,
//    through that team's command link (delay ± jitter, loss), then the
//    station's own radio codec and the scenario's radio into the robots'
//    firmware (which stops a robot 100 ms after its last command). Every
//    RobotControl is answered with a RobotControlResponse to its sender:
//    dribbler ball contact of each commanded robot, and errors.
//  - SimulatorCommand in on the control port: teleport ball and robots
//    (unset fields unchanged; present = false removes, true adds),
//    simulation speed (0 pauses), configuration: vision_port, geometry (the
//    simulated field and the geometry sent out), robot_specs (radius,
//    height, mass, dribbler distance, kick speed limits, top speed and
//    acceleration onto the robot's body) and realism as ER-Force's
//    RealismConfigErForce Any (onto our knobs). Answered with a
//    SimulatorResponse. What we cannot model (by_force, wheel angles, other
//    Any types, ER-Force fields without a knob here) is answered with a
//    SimulatorError naming the field.
// A datagram that does not parse, or carries fields we do not know, is
// answered with a SimulatorError and counted; nothing crashes the server.
// Every socket binds to Options::bind (127.0.0.1 by default). The world
// runs on the wall clock × speed (a 1 ms timer), or, with wallClock false,
// only when the owner calls pump() (deterministic tests).
class SimProtocolServer : public QObject
{
    Q_OBJECT
public:
    static constexpr double kMaxSpeed = 100.0;

    struct Options
    {
        net::UdpEndpoint vision;                           // required; tests: 127.0.0.1
        int multicastTtl = 1;
        QHostAddress bind = QHostAddress(QHostAddress::LocalHost);
        quint16 controlPort = 10300;                       // 0: any free port (tests)
        quint16 bluePort = 10301;
        quint16 yellowPort = 10302;
        double frameRate_hz = 60.0;
        double geometryPeriod_s = 1.0;
        double tick_s = 0.001;
        double maxCatchUp_s = 0.1;                          // wall time; more is skipped
        bool wallClock = true;
    };

    struct Stats
    {
        std::uint64_t framesPublished = 0;   // detection packets (one per camera per frame)
        std::uint64_t publishErrors = 0;
        std::uint64_t robotControls[2] = {0, 0};        // accepted, blue / yellow
        std::uint64_t robotControlsLost[2] = {0, 0};    // dropped by the command link
        std::uint64_t robotCommands[2] = {0, 0};        // robot commands delivered to the firmware
        std::uint64_t simulatorCommands = 0;
        std::uint64_t responsesSent = 0;
        std::uint64_t errorsSent = 0;                   // SimulatorError entries answered
        std::uint64_t malformed = 0;                    // datagrams that did not parse
        double skipped_s = 0.0;
    };

    SimProtocolServer(const Scenario &scenario, const Options &options, QObject *parent = nullptr);
    ~SimProtocolServer() override;

    // Binds the three ports and starts. False with a message naming the port.
    bool start(QString *error = nullptr);
    void stop();
    bool running() const { return m_started; }

    // Reads what arrived, then advances by elapsed_s of wall time × speed.
    void pump(double elapsed_s);

    quint16 controlPort() const { return m_control.localPort(); }
    quint16 bluePort() const { return m_blue.localPort(); }
    quint16 yellowPort() const { return m_yellow.localPort(); }
    quint16 visionPort() const { return m_visionTarget.port; }

    double time() const { return m_session->time(); }
    double unixEpoch_s() const { return m_unixEpoch_s; } // vision stamps = this + time()
    bool paused() const { return m_paused; }
    double speed() const { return m_speed; }
    WorldTruth truth() const { return m_session->truth(); }
    WorldSimulator &world() { return m_session->world(); }
    const Scenario &scenario() const { return m_scenario; }
    const CameraSplitDetector &detector() const { return m_detector; }
    const Stats &stats() const { return m_stats; }
    // The realism knobs in use (vision, command links, ball, robots).
    SimRealism realism() const;
    // False (message) for values SimRealism::validate refuses; the last good stay.
    bool setRealism(const SimRealism &realism, QString *error = nullptr);
    const FieldGeometry &field() const { return m_scenario.field; }
    const std::map<QString, std::uint64_t> &errorsByCode() const { return m_errorCodes; }

Q_SIGNALS:
    void message(const QString &text);

private:
    struct Pending
    {
        double deliverAt_s;
        std::vector<RobotCommand> commands;
    };
    void onTick();
    void readAll();
    void handleRobotControl(Team team, QUdpSocket &socket);
    void handleSimulatorCommands();
    void addError(std::vector<sslsim::SimulatorError> &errors, const QString &code, const QString &text);
    void handleConfig(const sslsim::SimulatorConfig &config, std::vector<sslsim::SimulatorError> &errors);
    void applyGeometry(const SSL_GeometryData &geometry, std::vector<sslsim::SimulatorError> &errors);
    void applyRobotSpecs(const sslsim::RobotSpecs &specs, std::vector<sslsim::SimulatorError> &errors);
    void applyRealismConfig(const sslsim::RealismConfig &config, std::vector<sslsim::SimulatorError> &errors);
    void publishDue();
    bool bindSocket(QUdpSocket &socket, quint16 port, const char *what, QString *error);
    void setVisionPort(quint16 port);

    Scenario m_scenario;
    Options m_options;
    std::unique_ptr<SimulationSession> m_session;
    CameraSplitDetector m_detector;
    net::UdpEndpoint m_visionTarget;
    std::unique_ptr<net::SslVisionPublisher> m_publisher;
    QUdpSocket m_control{this}, m_blue{this}, m_yellow{this};
    QTimer m_timer{this};
    QElapsedTimer m_wall;
    qint64 m_lastWall_ns = 0;
    double m_debt_s = 0.0;
    double m_nextFrame_s = 0.0;
    double m_nextGeometry_s = 0.0;
    double m_unixEpoch_s = 0.0;
    bool m_paused = false;
    double m_speed = 1.0;
    std::deque<Pending> m_pending[2];
    std::deque<DetectionFrame> m_frames; // captured, waiting for vision latency
    std::mt19937_64 m_rng;
    Stats m_stats;
    std::map<QString, std::uint64_t> m_errorCodes;
    bool m_started = false;
};

} // namespace ssl::sim
