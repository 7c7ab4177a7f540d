#pragma once

#include "net/InputStats.h"
#include "net/RefereeState.h"
#include "net/UdpEndpoint.h"
#include "net/UdpInput.h"

#include <QObject>

#include <optional>

namespace ssl::net {

// The game controller's Referee messages over UDP (default multicast
// 224.5.23.1:10003). latest() is the newest state; commandChanged fires once
// per new command (command_counter changed) — HALT and STOP also fire
// haltRequested / stopRequested so the engine can act within the cycle.
// Packets older than the newest accepted one are "stale".
class RefereeReceiver : public QObject
{
    Q_OBJECT
public:
    struct Options
    {
        UdpEndpoint endpoint = UdpEndpoint::referee();
        int maxDatagramBytes = 8192;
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
};

} // namespace ssl::net
