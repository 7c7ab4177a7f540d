#include "net/XBeeSerialLink.h"

#include "net/NetLogging.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <memory>

namespace ssl::net {

namespace {
// Waiting for the last bytes on close: a few frames at 115200 Bd take ~1 ms.
constexpr int kFlushOnClose_ms = 100;
} // namespace

std::uint64_t XBeeSerialLink::defaultModuleAddress(RobotId id)
{
    return 0x0013A20000000000ull | (static_cast<std::uint64_t>(id.team == Team::Yellow) << 8) |
           static_cast<std::uint64_t>(id.id);
}

XBeeSerialLink::XBeeSerialLink(const Options &options, Clock clock, QObject *parent)
    : QObject(parent)
    , m_options(options)
    , m_clock(std::move(clock))
    , m_codec(options.addresses ? options.addresses : XBeeStationCodec::AddressBook(&defaultModuleAddress))
    , m_book(options.telemetryPeriod_s)
{
    if (!m_clock) {
        auto timer = std::make_shared<QElapsedTimer>();
        timer->start();
        m_clock = [timer] { return static_cast<double>(timer->nsecsElapsed()) * 1e-9; };
    }
    m_retry.setSingleShot(true);
    connect(&m_retry, &QTimer::timeout, this, [this] {
        if (m_running && !m_port.isOpen() && tryOpen(nullptr))
            ++m_reconnects;
        else if (m_running && !m_port.isOpen())
            scheduleReconnect();
    });
    connect(&m_port, &QSerialPort::readyRead, this, &XBeeSerialLink::onReadyRead);
    connect(&m_port, &QSerialPort::errorOccurred, this, &XBeeSerialLink::onError);
}

XBeeSerialLink::~XBeeSerialLink()
{
    stop();
}

QString XBeeSerialLink::sinkName() const
{
    return QStringLiteral("XBee %1 @ %2").arg(m_options.portName).arg(m_options.baud);
}

bool XBeeSerialLink::start(QString *error)
{
    m_running = true;
    m_backoff_s = 0.0;
    if (tryOpen(error))
        return true;
    scheduleReconnect();
    return false;
}

void XBeeSerialLink::stop()
{
    m_running = false;
    m_retry.stop();
    if (m_port.isOpen()) {
        // The last commands (the stop the engine sends on exit) go out
        // before the port closes; close() would discard them.
        if (m_port.bytesToWrite() > 0)
            m_port.waitForBytesWritten(kFlushOnClose_ms);
        m_port.close();
        Q_EMIT connectedChanged(false);
    }
}

bool XBeeSerialLink::tryOpen(QString *error)
{
    m_port.setPortName(m_options.portName);
    if (!m_port.open(QIODevice::ReadWrite)) {
        const QString msg = QStringLiteral("XBee serial port %1: %2").arg(m_options.portName, m_port.errorString());
        if (error)
            *error = msg;
        qCDebug(lcRadio).noquote() << msg;
        return false;
    }
    // 8N1, no flow control: the XBee's factory setting; baud from the config.
    m_port.setBaudRate(m_options.baud);
    m_port.setDataBits(QSerialPort::Data8);
    m_port.setParity(QSerialPort::NoParity);
    m_port.setStopBits(QSerialPort::OneStop);
    m_port.setFlowControl(QSerialPort::NoFlowControl);
    m_backoff_s = 0.0;
    qCInfo(lcRadio).noquote() << "XBee connected on" << m_options.portName << "at" << m_options.baud << "baud";
    Q_EMIT connectedChanged(true);
    return true;
}

void XBeeSerialLink::scheduleReconnect()
{
    if (!m_running)
        return;
    m_backoff_s = m_backoff_s <= 0.0 ? m_options.reconnectMin_s : std::min(2.0 * m_backoff_s, m_options.reconnectMax_s);
    m_retry.start(static_cast<int>(std::lround(m_backoff_s * 1000.0)));
}

void XBeeSerialLink::onError(QSerialPort::SerialPortError error)
{
    if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError)
        return;
    if (!m_port.isOpen())
        return; // open() failures are handled where open() is called
    // Unplugged (ResourceError) or anything else fatal: close, retry later.
    qCWarning(lcRadio).noquote() << "XBee" << m_options.portName << "lost:" << m_port.errorString();
    m_port.close();
    Q_EMIT connectedChanged(false);
    QMetaObject::invokeMethod(this, [this] { scheduleReconnect(); }, Qt::QueuedConnection);
}

void XBeeSerialLink::sendCommands(const std::vector<RobotCommand> &commands)
{
    std::vector<std::uint8_t> bytes;
    for (const RobotCommand &c : commands) {
        const auto frame = m_codec.encode(c);
        bytes.insert(bytes.end(), frame.begin(), frame.end());
        m_book.countSent(c.robot);
    }
    if (!m_port.isOpen() || m_port.bytesToWrite() > m_options.maxBacklogBytes) {
        m_commandsDropped += commands.size();
        return;
    }
    const qint64 n = m_port.write(reinterpret_cast<const char *>(bytes.data()), static_cast<qint64>(bytes.size()));
    if (n > 0)
        m_bytesWritten += static_cast<std::uint64_t>(n);
}

bool XBeeSerialLink::sendServiceMessage(RobotId robot, const std::vector<std::uint8_t> &message)
{
    if (!m_port.isOpen() || m_port.bytesToWrite() > m_options.maxBacklogBytes)
        return false;
    const auto frame = m_codec.encodeService(robot, message);
    const qint64 n = m_port.write(reinterpret_cast<const char *>(frame.data()), static_cast<qint64>(frame.size()));
    if (n > 0)
        m_bytesWritten += static_cast<std::uint64_t>(n);
    return n == static_cast<qint64>(frame.size());
}

void XBeeSerialLink::onReadyRead()
{
    const QByteArray data = m_port.readAll();
    if (data.isEmpty())
        return;
    m_bytesRead += static_cast<std::uint64_t>(data.size());
    auto reports = m_codec.decode(reinterpret_cast<const std::uint8_t *>(data.constData()),
                                  static_cast<size_t>(data.size()), m_clock());
    if (reports.empty())
        return;
    m_book.absorb(reports);
    m_telemetry.insert(m_telemetry.end(), reports.begin(), reports.end());
    constexpr size_t kMaxQueued = 4096; // nobody takes them: keep the newest
    if (m_telemetry.size() > kMaxQueued)
        m_telemetry.erase(m_telemetry.begin(), m_telemetry.end() - kMaxQueued);
    Q_EMIT telemetryAvailable();
}

std::vector<RobotTelemetry> XBeeSerialLink::takeTelemetry()
{
    return std::exchange(m_telemetry, {});
}

std::vector<RadioLinkQuality> XBeeSerialLink::linkQuality() const
{
    return m_book.quality();
}

} // namespace ssl::net
