#pragma once

#include "core/SenderClock.h"
#include "net/InputStats.h"
#include "net/RefereeState.h"
#include "net/UdpEndpoint.h"
#include "net/UdpInput.h"

#include <QObject>

#include <functional>
#include <optional>

namespace ssl::net {

// The game controller's Referee messages over UDP (default multicast
// 224.5.23.1:10003). latest() is the newest state; commandChanged fires once
// per new command (command_counter changed) — HALT and STOP also fire
// haltRequested / stopRequested so the engine can act within the cycle.
// Packets older than the newest accepted one are "stale" (by up to 1 s; more
// is a restart of the game controller).
class RefereeReceiver : public QObject
{
    Q_OBJECT
public:
    struct Options
    {
        UdpEndpoint endpoint = UdpEndpoint::referee();
        int maxDatagramBytes = 8192;
        // Our clock at receive time, seconds; empty: Unix time.
        std::function<double()> clock;
    };

    explicit RefereeReceiver(const Options &options, QObject *parent = nullptr);
    ~RefereeReceiver() override;

    bool open(QString *error = nullptr);
    void close();
    bool isOpen() const { return m_input.isOpen(); }
    quint16 localPort() const { return m_input.localPort(); }

    // Drains the socket (the engine calls this at the top of each cycle).
    void poll();
    const std::optional<RefereeState> &latest() const { return m_latest; }
    // States with a new command since the last call, oldest first.
    std::vector<RefereeState> takeCommandChanges();
    const InputStats &stats() const { return m_stats; }
    // The game controller's clock (packet_timestamp) against ours; states
    // carry their packet and command times converted to our clock.
    SenderClock::Status clock() const { return m_clock.status(); }

    bool processDatagram(const QByteArray &datagram);

Q_SIGNALS:
    void stateUpdated(const ssl::net::RefereeState &state);
    void commandChanged(const ssl::net::RefereeState &state);
    void haltRequested();
    void stopRequested();

private:
    Options m_options;
    UdpInput m_input{this}; // a child: moveToThread() takes it along
    InputStats m_stats;
    std::optional<RefereeState> m_latest;
    std::vector<RefereeState> m_changes;
    SenderClock m_clock;
    double m_lastPacketStamp_s = 0.0; // the newest accepted, on the sender's clock
};

} // namespace ssl::net
