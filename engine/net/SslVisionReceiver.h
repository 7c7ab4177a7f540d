#pragma once

#include "core/DetectionSource.h"
#include "core/FieldGeometry.h"
#include "core/SenderClock.h"
#include "net/InputStats.h"
#include "net/SimulationTime.h"
#include "net/UdpEndpoint.h"
#include "net/UdpInput.h"

#include <QObject>

#include <deque>
#include <functional>
#include <map>
#include <optional>

namespace ssl::net {

// SSL-Vision (or grSim's vision output) as a DetectionSource: SSL_WrapperPacket
// datagrams over UDP, multicast (default 224.5.23.2:10006, grSim 10020) or
// unicast. Detections from every camera are handed on as they came (the
// tracker merges cameras); geometry packets update geometry(). Bad datagrams
// are counted in stats() and dropped; nothing here blocks or throws.
//
// Stamps are the sender's (SSL-Vision: Unix time; grSim: seconds since it
// started; a log: the time it was recorded; a camera machine: its own clock).
// Each camera's clock is estimated from t_sent against the receive time on
// our clock (SenderClock: offset, drift, jitter, jumps) and every frame's
// t_capture and t_sent are converted to our clock before they are handed on,
// so latency and prediction are right whatever the sender's clock says. An
// absurd offset or a jump is logged as a warning, and the estimate re-locks.
// A camera whose stamps are a simulation's time (SimulationTime: grSim runs
// 2 % slow, and wanders on a loaded machine) is taken at receive time.
//
// Owned by the engine thread: takeDetections() polls the socket itself, and
// with an event loop running, readyRead also drains it.
class SslVisionReceiver : public QObject, public DetectionSource
{
    Q_OBJECT
public:
    struct Options
    {
        UdpEndpoint endpoint = UdpEndpoint::sslVision();
        int maxDatagramBytes = 16384; // a full frame with geometry is a few kB
        int maxCameraId = 15;         // larger camera ids are "wrong"
        // A frame whose capture time is up to this much older than the last
        // accepted frame of its camera is "stale" (out of order, duplicated);
        // a larger jump back is taken as a restart of the vision software.
        double restartJump_s = 1.0;
        size_t maxQueuedFrames = 256; // beyond: the oldest are dropped
        FieldGeometry baseGeometry = FieldGeometry::divisionB();
        // Our clock at receive time, seconds; empty: Unix time (the engine's live clock).
        std::function<double()> clock;
        SenderClock::Params senderClock;
        // false: the sender's stamps are taken as our clock (SSL-Vision on a
        // machine synchronised with ours, e.g. by PTP); the clocks are still
        // estimated and reported.
        bool convertStamps = true;
    };

    explicit SslVisionReceiver(const Options &options, QObject *parent = nullptr);
    explicit SslVisionReceiver(QObject *parent = nullptr) : SslVisionReceiver(Options{}, parent) {}
    ~SslVisionReceiver() override;

    bool open(QString *error = nullptr);
    void close();
    bool isOpen() const { return m_input.isOpen(); }
    quint16 localPort() const { return m_input.localPort(); }
    const Options &options() const { return m_options; }

    // DetectionSource
    QString sourceName() const override;
    std::vector<DetectionFrame> takeDetections() override;

    // The field as the last good geometry packet described it.
    std::optional<FieldGeometry> geometry() const { return m_geometry; }
    std::uint64_t geometryUpdates() const { return m_geometryUpdates; }
    const InputStats &stats() const { return m_stats; }

    // One datagram's bytes, as if received (tests, fuzzing, log replay).
    // True if it was accepted.
    bool processDatagram(const QByteArray &datagram);
    // … received at received_s on our clock.
    bool processDatagram(const QByteArray &datagram, double received_s);
    void poll();

    // Each camera's clock against ours, by camera id.
    std::map<int, SenderClock::Status> clocks() const;

Q_SIGNALS:
    void geometryChanged(const ssl::FieldGeometry &geometry);
    void detectionsAvailable();

private:
    void toOurClock(DetectionFrame &frame, double received_s);

    Options m_options;
    UdpInput m_input{this}; // a child: moveToThread() takes it along
    InputStats m_stats;
    std::deque<DetectionFrame> m_queue;
    std::map<int, double> m_lastCapture_s; // per camera, sender's clock
    std::map<int, SenderClock> m_clocks;   // per camera
    std::map<int, SimulationTime> m_simulationTime; // per camera: is it a simulation's time (grSim)?
    std::optional<FieldGeometry> m_geometry;
    std::uint64_t m_geometryUpdates = 0;
};

} // namespace ssl::net
