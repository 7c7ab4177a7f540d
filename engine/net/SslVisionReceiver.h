#pragma once

#include "core/DetectionSource.h"
#include "core/FieldGeometry.h"
#include "net/InputStats.h"
#include "net/UdpEndpoint.h"
#include "net/UdpInput.h"

#include <QObject>

#include <deque>
#include <map>
#include <optional>

namespace ssl::net {

// SSL-Vision (or grSim's vision output) as a DetectionSource: SSL_WrapperPacket
// datagrams over UDP, multicast (default 224.5.23.2:10006, grSim 10020) or
// unicast. Detections from every camera are handed on as they came (the
// tracker merges cameras); geometry packets update geometry(). Bad datagrams
// are counted in stats() and dropped; nothing here blocks or throws.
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
    void poll();

Q_SIGNALS:
    void geometryChanged(const ssl::FieldGeometry &geometry);
    void detectionsAvailable();

private:
    Options m_options;
    UdpInput m_input{this}; // a child: moveToThread() takes it along
    InputStats m_stats;
    std::deque<DetectionFrame> m_queue;
    std::map<int, double> m_lastCapture_s; // per camera
    std::optional<FieldGeometry> m_geometry;
    std::uint64_t m_geometryUpdates = 0;
};

} // namespace ssl::net
