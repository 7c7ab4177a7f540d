#pragma once

#include "core/DetectionFrame.h"
#include "net/UdpEndpoint.h"
#include "sim/DetectionSimulator.h"
#include "sim/PseudoTerminal.h"
#include "sim/Scenario.h"
#include "sim/WorldSimulator.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>
#include <memory>

namespace ssl::net {
class SslVisionPublisher;
}

namespace ssl::sim {

// A field in a box: the built-in simulator behind the two ports a real field
// gives the station, so a team rehearses its field setup on one machine.
//  - Vision: the scenario's noisy detections (DetectionSimulator, one camera,
//    as SimulationSession draws them) go out as SSL_WrapperPacket over UDP to
//    a given ADDR:PORT (SslVisionPublisher), with the field geometry in the
//    first packet and then once per geometry period; capture and sent times
//    are Unix seconds, as SSL-Vision stamps them, or (VisionClock) seconds
//    since the start, as grSim stamps them, or a clock off by a given offset
//    and drift, as a camera machine's may be.
//  - Radio: the station's XBee module is a pseudo-terminal; the station opens
//    its slave (/dev/pts/N, or a stable symlink to it) as its serial port and
//    talks API frames to the robots' real firmware (WorldSimulator), with the
//    scenario's radio latency, jitter and loss in the air between them.
// The world runs on wall time: a 1 ms timer advances it by the elapsed time in
// whole physics steps. It lives in sim/ because it is the simulator presented
// through the real ports (the net/ classes it uses are the station's own).
// Needs the event loop of the thread that owns it.
class FieldEmulator : public QObject
{
    Q_OBJECT
public:
    // The clock vision stamps its frames with.
    struct VisionClock
    {
        enum class Mode { Unix, SinceStart, Offset };
        Mode mode = Mode::Unix;
        double offset_s = 0.0;  // Offset: Unix time + this …
        double drift_ppm = 0.0; // … + this much faster than real time (from the start); SinceStart too

        // "unix", "since-start[,drift:PPM]", "offset:S[,drift:PPM]". False with a message on bad text.
        static bool parse(const QString &text, VisionClock &out, QString *error = nullptr);
        QString toString() const;
    };

    struct Options
    {
        net::UdpEndpoint vision;     // required; tests and one-laptop use: 127.0.0.1
        int multicastTtl = 1;        // if vision is a multicast group
        QString radioLinkPath;       // empty: none; else a symlink made to the pty slave
        double frameRate_hz = 60.0;  // SSL-Vision's usual camera rate
        double geometryPeriod_s = 1.0;
        double tick_s = 0.001;       // timer period
        // A stalled process (debugger, overloaded machine) does not make the
        // world race to catch up by more than this; the rest is skipped.
        double maxCatchUp_s = 0.1;
        // false: nothing runs by itself; the owner calls pump() (deterministic tests).
        bool wallClock = true;
        VisionClock visionClock;
        // > 0: no more vision packets after this many (frameLimitReached fires once).
        std::uint64_t frameLimit = 0;
    };

    struct Stats
    {
        std::uint64_t framesPublished = 0;
        std::uint64_t publishErrors = 0;
        std::uint64_t bytesFromStation = 0;
        std::uint64_t bytesToStation = 0;
        std::uint64_t bytesDropped = 0; // telemetry while the station had the port closed, or line full
        std::uint64_t unplugs = 0;
        double skipped_s = 0.0;         // wall time not simulated (see maxCatchUp_s)
    };

    FieldEmulator(const Scenario &scenario, const Options &options, QObject *parent = nullptr);
    ~FieldEmulator() override;

    // Opens the radio's pty (and the symlink), then runs. False with a message
    // when the options are bad or the pty or the link cannot be made.
    bool start(QString *error = nullptr);
    void stop();
    bool running() const { return m_started; }

    // The "XBee serial port": the pty's slave, and the stable name if one was made.
    QString radioPort() const { return m_pty.isOpen() ? m_pty.slavePath() : QString(); }
    QString radioLinkPath() const { return m_options.radioLinkPath; }
    // What the station should open: the link if there is one, else the slave.
    QString stationPort() const { return m_options.radioLinkPath.isEmpty() ? radioPort() : m_options.radioLinkPath; }
    // Pulls the XBee's USB cable: the pty goes away (the station's port
    // errors) and the link is removed; the world keeps running and the robots
    // fall into their failsafe. plugRadio() makes a new pty and points the
    // link at it, as a re-plugged adapter comes back (often as a new device).
    void unplugRadio();
    bool plugRadio(QString *error = nullptr);
    bool radioPlugged() const { return m_pty.isOpen(); }
    bool stationAttached() const { return m_pty.peerAttached(); }

    // Advances by elapsed_s of wall time (what the timer does; tests may call it).
    void pump(double elapsed_s);

    const Scenario &scenario() const { return m_scenario; }
    WorldSimulator &world() { return *m_world; }
    WorldTruth truth() const { return m_world->truth(); }
    double time() const { return m_world->time(); }
    // Unix time of simulation time 0 (Unix capture stamps are this + world time).
    double unixEpoch_s() const { return m_unixEpoch_s; }
    // A world time as vision stamps it (Options::visionClock).
    double visionStamp(double worldTime_s) const;
    const Stats &stats() const { return m_stats; }

Q_SIGNALS:
    void message(const QString &text);
    void frameLimitReached();

private:
    bool makeLink(QString *error);
    void removeLink();
    void exchangeRadio(std::vector<std::uint8_t> &toStation);
    void onTick();

    Scenario m_scenario;
    Options m_options;
    std::unique_ptr<WorldSimulator> m_world;
    DetectionSimulator m_detector;
    std::unique_ptr<net::SslVisionPublisher> m_publisher;
    PseudoTerminal m_pty;
    QTimer m_timer{this};
    QElapsedTimer m_wall;
    qint64 m_lastWall_ns = 0;
    double m_debt_s = 0.0;
    double m_nextFrame_s = 0.0;
    double m_nextGeometry_s = 0.0;
    double m_unixEpoch_s = 0.0;
    std::deque<DetectionFrame> m_pending; // captured, waiting for vision latency
    Stats m_stats;
    bool m_reportedPublishError = false;
    bool m_started = false;
};

} // namespace ssl::sim
