#pragma once

#include "core/CommandSink.h"
#include "core/ServiceLink.h"
#include "net/RadioLinkBook.h"
#include "net/RadioLinkQuality.h"
#include "net/XBeeStationCodec.h"

#include <QObject>
#include <QSerialPort>
#include <QTimer>

#include <functional>
#include <map>

namespace ssl::net {

// The station's XBee module on a serial port as a CommandSink: commands go
// out as API transmit requests (XBeeStationCodec), telemetry comes back as
// receive packets. When the port goes away (USB unplugged) the link closes
// and retries with exponential back-off until it comes back. Per-robot link
// quality from the telemetry (RadioLinkQuality).
//
// Needs the event loop of the thread that owns it (the engine thread); tests
// pump QCoreApplication::processEvents / QTRY_*.
class XBeeSerialLink : public QObject, public CommandSink, public ServiceLink
{
    Q_OBJECT
public:
    using Clock = std::function<double()>; // seconds, monotonic

    struct Options
    {
        QString portName;          // e.g. /dev/ttyUSB0
        qint32 baud = 115200;
        XBeeStationCodec::AddressBook addresses = &XBeeSerialLink::defaultModuleAddress;
        double reconnectMin_s = 0.2;
        double reconnectMax_s = 5.0;
        double telemetryPeriod_s = 0.010; // firmware's FirmwareConfig::telemetryPeriodMs
        // A cycle's commands are dropped (not queued) while more than this is
        // still waiting for the UART: late commands are worse than none, and
        // the firmware's failsafe covers a gap. One command frame is ~45 bytes,
        // so 115200 baud (11.5 kB/s) carries ~250 commands/s in total.
        qint64 maxBacklogBytes = 1024;
    };

    // The address scheme of our modules: Digi OUI, then team (0 blue, 1 yellow) and id.
    static std::uint64_t defaultModuleAddress(RobotId id);

    explicit XBeeSerialLink(const Options &options, Clock clock = {}, QObject *parent = nullptr);
    ~XBeeSerialLink() override;

    // Opens the port now; if that fails, keeps retrying in the background.
    // Returns whether the port is open now (error: why not).
    bool start(QString *error = nullptr);
    void stop();
    bool isConnected() const { return m_port.isOpen(); }
    double currentBackoff_s() const { return m_backoff_s; }
    std::uint64_t reconnects() const { return m_reconnects; }

    // CommandSink
    QString sinkName() const override;
    void sendCommands(const std::vector<RobotCommand> &commands) override;
    std::vector<RobotTelemetry> takeTelemetry() override;
    // ServiceLink: gains and step tests; refused while disconnected or backlogged.
    bool sendServiceMessage(RobotId robot, const std::vector<std::uint8_t> &message) override;
    std::vector<ReceivedStepChunk> takeStepChunks() override { return m_codec.takeStepChunks(); }

    std::vector<RadioLinkQuality> linkQuality() const;
    const XBeeStationCodec &codec() const { return m_codec; }
    std::uint64_t bytesWritten() const { return m_bytesWritten; }
    std::uint64_t bytesRead() const { return m_bytesRead; }
    // Sent while disconnected or while the UART was still busy with earlier ones.
    std::uint64_t commandsDropped() const { return m_commandsDropped; }
    qint64 backlogBytes() const { return m_port.isOpen() ? m_port.bytesToWrite() : 0; }

Q_SIGNALS:
    void connectedChanged(bool connected);
    void telemetryAvailable();

private:
    bool tryOpen(QString *error);
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);
    void scheduleReconnect();

    Options m_options;
    Clock m_clock;
    QSerialPort m_port{this}; // children: moveToThread() takes them along
    QTimer m_retry{this};
    XBeeStationCodec m_codec;
    bool m_running = false;
    double m_backoff_s = 0.0;
    std::uint64_t m_reconnects = 0;
    std::uint64_t m_bytesWritten = 0, m_bytesRead = 0, m_commandsDropped = 0;
    std::vector<RobotTelemetry> m_telemetry;
    RadioLinkBook m_book; // the station's one radio accounting (net/RadioLinkBook)
};

} // namespace ssl::net
