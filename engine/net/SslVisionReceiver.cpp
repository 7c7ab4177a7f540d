#include "net/SslVisionReceiver.h"

#include "net/NetLogging.h"
#include "net/SslVisionConversion.h"

#include "ssl_vision_wrapper.pb.h"

#include <chrono>
#include <cmath>

namespace ssl::net {

SslVisionReceiver::SslVisionReceiver(const Options &options, QObject *parent)
    : QObject(parent)
    , m_options(options)
{
    connect(&m_input, &UdpInput::readyRead, this, &SslVisionReceiver::poll);
}

SslVisionReceiver::~SslVisionReceiver() = default;

bool SslVisionReceiver::open(QString *error)
{
    return m_input.open(m_options.endpoint, m_options.maxDatagramBytes, error);
}

void SslVisionReceiver::close()
{
    m_input.close();
}

QString SslVisionReceiver::sourceName() const
{
    return QStringLiteral("ssl-vision %1").arg(m_options.endpoint.toString());
}

void SslVisionReceiver::poll()
{
    const size_t before = m_queue.size();
    m_input.drain([this](const QByteArray &d) { processDatagram(d); }, m_stats);
    if (m_queue.size() != before)
        Q_EMIT detectionsAvailable();
}

std::vector<DetectionFrame> SslVisionReceiver::takeDetections()
{
    poll();
    std::vector<DetectionFrame> out(std::make_move_iterator(m_queue.begin()), std::make_move_iterator(m_queue.end()));
    m_queue.clear();
    return out;
}

namespace {
double unixSeconds()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
} // namespace

std::map<int, SenderClock::Status> SslVisionReceiver::clocks() const
{
    std::map<int, SenderClock::Status> out;
    for (const auto &[camera, clock] : m_clocks) {
        SenderClock::Status s = clock.status();
        // A simulation's time: what SimulationTime measured (its rate as the
        // drift, beyond SenderClock's clamp; the last packet's offset); the
        // line's suspects and jumps do not apply, its restarts do.
        if (const auto sim = m_simulationTime.find(camera); sim != m_simulationTime.end() && sim->second.simulated()) {
            s.offset_s = sim->second.offset_s();
            s.drift_ppm = sim->second.drift_ppm();
            s.driftKnown = true;
            s.jumps = sim->second.restarts();
            s.suspects = 0;
            s.absurd = std::abs(s.offset_s) > clock.params().absurdOffset_s;
        }
        out.emplace(camera, s);
    }
    return out;
}

bool SslVisionReceiver::processDatagram(const QByteArray &datagram)
{
    return processDatagram(datagram, m_options.clock ? m_options.clock() : unixSeconds());
}

bool SslVisionReceiver::processDatagram(const QByteArray &datagram, double received_s)
{
    if (datagram.size() > m_options.maxDatagramBytes) {
        ++m_stats.oversized;
        return false;
    }
    SSL_WrapperPacket packet;
    if (!packet.ParsePartialFromArray(datagram.constData(), datagram.size()) || !packet.IsInitialized()) {
        ++m_stats.malformed;
        qCDebug(lcSslVision) << "malformed wrapper packet," << datagram.size() << "bytes";
        return false;
    }
    if (!packet.has_detection() && !packet.has_geometry()) {
        ++m_stats.wrong;
        return false;
    }
    QString why;
    // Check everything before changing any state: a half-good packet is rejected whole.
    std::optional<DetectionFrame> frame;
    if (packet.has_detection()) {
        DetectionFrame f;
        if (!SslVisionConversion::fromProto(packet.detection(), f, &why) || f.cameraId > m_options.maxCameraId) {
            ++m_stats.wrong;
            qCDebug(lcSslVision).noquote() << "unusable detection frame:" << (why.isEmpty() ? QStringLiteral("camera id") : why);
            return false;
        }
        auto last = m_lastCapture_s.find(f.cameraId);
        if (last != m_lastCapture_s.end() && f.captureTime_s <= last->second &&
            last->second - f.captureTime_s < m_options.restartJump_s) {
            ++m_stats.stale;
            return false;
        }
        frame = std::move(f);
    }
    std::optional<FieldGeometry> geometry;
    if (packet.has_geometry()) {
        FieldGeometry g;
        if (!SslVisionConversion::fromProto(packet.geometry(), m_geometry.value_or(m_options.baseGeometry), g, &why)) {
            ++m_stats.wrong;
            qCWarning(lcSslVision).noquote() << "geometry packet rejected:" << why;
            return false;
        }
        geometry = g;
    }
    ++m_stats.accepted;
    if (frame) {
        m_lastCapture_s[frame->cameraId] = frame->captureTime_s;
        toOurClock(*frame, received_s);
        m_queue.push_back(std::move(*frame));
        while (m_queue.size() > m_options.maxQueuedFrames) {
            m_queue.pop_front();
            ++m_stats.dropped;
        }
    }
    if (geometry) {
        ++m_geometryUpdates;
        m_geometry = geometry;
        Q_EMIT geometryChanged(*geometry);
    }
    return true;
}

void SslVisionReceiver::toOurClock(DetectionFrame &f, double received_s)
{
    SenderClock &clock = m_clocks.try_emplace(f.cameraId, m_options.senderClock).first->second;
    const double before = clock.status().offset_s;
    const SenderClock::Sample r = clock.observe(f.sentTime_s, received_s);
    SimulationTime &sim = m_simulationTime[f.cameraId];
    const bool wasSimulated = sim.simulated();
    sim.observe(f.sentTime_s, received_s);
    if (m_options.convertStamps) {
        // A simulation's time has no line to our clock: by the receive time.
        const bool byReceive = sim.simulated();
        f.captureTime_s = byReceive ? sim.toLocal(f.captureTime_s) : clock.lastToLocal(f.captureTime_s);
        f.sentTime_s = byReceive ? sim.toLocal(f.sentTime_s) : clock.lastToLocal(f.sentTime_s);
    }
    if (sim.simulated() != wasSimulated) {
        if (sim.simulated())
            qCInfo(lcSslVision).noquote()
                << QStringLiteral("camera %1: the sender's time runs %2 s per second of ours — a simulation's (grSim "
                                  "steps 1/60 s per 17 ms tick, slower on a loaded machine): its stamps are taken at receive")
                       .arg(f.cameraId)
                       .arg(sim.rate(), 0, 'f', 3);
        else
            qCInfo(lcSslVision).noquote() << QStringLiteral("camera %1: the sender's clock keeps time again").arg(f.cameraId);
    }
    if (r == SenderClock::Sample::Jump && sim.simulated())
        return; // the line's "jump" is the simulation's wander
    if (r != SenderClock::Sample::Locked && r != SenderClock::Sample::Jump)
        return;
    const SenderClock::Status s = clock.status();
    if (r == SenderClock::Sample::Jump)
        qCWarning(lcSslVision).noquote() << QStringLiteral("camera %1: the sender's clock jumped by %2 (vision or simulator "
                                                           "restarted, log looped, clock stepped): re-locked, offset %3")
                                                .arg(f.cameraId)
                                                .arg(SenderClock::formatOffset(s.offset_s - before),
                                                     SenderClock::formatOffset(s.offset_s));
    else
        qCInfo(lcSslVision).noquote()
            << QStringLiteral("camera %1: sender clock offset %2").arg(f.cameraId).arg(SenderClock::formatOffset(s.offset_s));
    if (s.absurd)
        qCWarning(lcSslVision).noquote()
            << QStringLiteral("camera %1: the sender's clock is %2 off ours (grSim counts from its start; a machine "
                              "without a set clock?): stamps are converted with the estimate")
                   .arg(f.cameraId)
                   .arg(SenderClock::formatOffset(s.offset_s));
}

} // namespace ssl::net
