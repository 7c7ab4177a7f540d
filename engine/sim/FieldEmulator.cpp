#include "sim/FieldEmulator.h"

#include "net/SslVisionPublisher.h"

#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>

#include <algorithm>
#include <chrono>
#include <cmath>

Q_LOGGING_CATEGORY(lcFieldEmu, "ssl.sim.fieldemu")

namespace ssl::sim {

namespace {
double unixSeconds()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
constexpr double kEps_s = 1e-9;
constexpr double kPpm = 1e-6;
constexpr double kMaxClockOffset_s = 100.0 * 365.25 * 86400.0;
constexpr double kMaxClockDrift_ppm = 1e5;
} // namespace

bool FieldEmulator::VisionClock::parse(const QString &text, VisionClock &out, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    const QString t = text.trimmed();
    VisionClock c;
    if (t == QLatin1String("unix")) {
        c.mode = Mode::Unix;
    } else if (t == QLatin1String("since-start") || t.startsWith(QLatin1String("since-start,"))) {
        // grSim: simulation seconds since it started; its 17 ms timer steps
        // 1/60 s, so its clock runs about 2 % slow (since-start,drift:-19608).
        c.mode = Mode::SinceStart;
        const QString rest = t.mid(static_cast<int>(qstrlen("since-start")));
        if (!rest.isEmpty()) {
            bool ok = rest.startsWith(QLatin1String(",drift:"));
            if (ok)
                c.drift_ppm = rest.mid(7).toDouble(&ok);
            if (!ok || !std::isfinite(c.drift_ppm) || std::abs(c.drift_ppm) > kMaxClockDrift_ppm)
                return fail(QStringLiteral("clock \"%1\": since-start[,drift:PPM] (|PPM| ≤ 100000)").arg(text));
        }
    } else if (t.startsWith(QLatin1String("offset:"))) {
        c.mode = Mode::Offset;
        const QStringList parts = t.mid(7).split(QLatin1Char(','));
        bool ok = false;
        c.offset_s = parts.front().toDouble(&ok);
        if (!ok || !std::isfinite(c.offset_s) || std::abs(c.offset_s) > kMaxClockOffset_s)
            return fail(QStringLiteral("clock \"%1\": offset:S needs seconds (a number, at most 100 years)").arg(text));
        if (parts.size() > 2 || (parts.size() == 2 && !parts[1].startsWith(QLatin1String("drift:"))))
            return fail(QStringLiteral("clock \"%1\": after the offset only \",drift:PPM\"").arg(text));
        if (parts.size() == 2) {
            c.drift_ppm = parts[1].mid(6).toDouble(&ok);
            if (!ok || !std::isfinite(c.drift_ppm) || std::abs(c.drift_ppm) > kMaxClockDrift_ppm)
                return fail(QStringLiteral("clock \"%1\": drift:PPM needs parts per million (|PPM| ≤ 100000)").arg(text));
        }
    } else {
        return fail(QStringLiteral("clock \"%1\": unix, since-start[,drift:PPM] or offset:S[,drift:PPM]").arg(text));
    }
    out = c;
    return true;
}

QString FieldEmulator::VisionClock::toString() const
{
    switch (mode) {
    case Mode::Unix: return QStringLiteral("unix");
    case Mode::SinceStart:
        return drift_ppm != 0.0 ? QStringLiteral("since-start,drift:%1").arg(drift_ppm) : QStringLiteral("since-start");
    case Mode::Offset:
        return drift_ppm != 0.0 ? QStringLiteral("offset:%1,drift:%2").arg(offset_s).arg(drift_ppm)
                                : QStringLiteral("offset:%1").arg(offset_s);
    }
    return {};
}

double FieldEmulator::visionStamp(double worldTime_s) const
{
    const VisionClock &c = m_options.visionClock;
    switch (c.mode) {
    case VisionClock::Mode::Unix: return m_unixEpoch_s + worldTime_s;
    case VisionClock::Mode::SinceStart: // grSim: simulation seconds since it started
        return worldTime_s + c.drift_ppm * kPpm * worldTime_s;
    case VisionClock::Mode::Offset: return m_unixEpoch_s + worldTime_s + c.offset_s + c.drift_ppm * kPpm * worldTime_s;
    }
    return m_unixEpoch_s + worldTime_s;
}

FieldEmulator::FieldEmulator(const Scenario &scenario, const Options &options, QObject *parent)
    : QObject(parent)
    , m_scenario(scenario)
    , m_options(options)
    , m_world(scenario.instantiate())
    , m_detector(scenario.vision, scenario.seed)
{
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &FieldEmulator::onTick);
}

FieldEmulator::~FieldEmulator()
{
    stop();
}

bool FieldEmulator::start(QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (m_started)
        return true;
    const QHostAddress &to = m_options.vision.address;
    if (to.isNull() || to == QHostAddress::Any || to == QHostAddress::AnyIPv4 || to == QHostAddress::AnyIPv6 ||
        m_options.vision.port == 0)
        return fail(QStringLiteral("field emulator: no vision target (ADDR:PORT, e.g. 127.0.0.1:10006)"));
    if (!(m_options.frameRate_hz >= 1.0 && m_options.frameRate_hz <= 1000.0))
        return fail(QStringLiteral("field emulator: frame rate must be 1–1000 Hz"));
    if (!(m_options.geometryPeriod_s > 0.0) || !(m_options.tick_s > 0.0 && m_options.tick_s <= 0.1) ||
        !(m_options.maxCatchUp_s >= m_options.tick_s))
        return fail(QStringLiteral("field emulator: geometry period, tick (≤ 0.1 s) and catch-up (≥ tick) must be positive"));
    net::SslVisionPublisher::Options po;
    po.target = m_options.vision;
    po.multicastTtl = m_options.multicastTtl;
    m_publisher = std::make_unique<net::SslVisionPublisher>(po);
    if (!plugRadio(error))
        return false;
    m_unixEpoch_s = unixSeconds() - m_world->time();
    m_wall.start();
    m_lastWall_ns = 0;
    m_debt_s = 0.0;
    m_started = true;
    if (m_options.wallClock)
        m_timer.start(std::max(1, static_cast<int>(std::lround(m_options.tick_s * 1e3))));
    qCInfo(lcFieldEmu).noquote() << "running" << m_scenario.name << "- vision to" << m_options.vision.toString()
                                 << "- radio on" << stationPort();
    return true;
}

void FieldEmulator::stop()
{
    m_started = false;
    m_timer.stop();
    m_pending.clear(); // a restart must not send frames of the old run
    if (m_pty.isOpen()) {
        removeLink();
        m_pty.close();
    }
}

bool FieldEmulator::plugRadio(QString *error)
{
    if (m_pty.isOpen())
        return true;
    QString why;
    if (!m_pty.open(&why)) {
        why = QStringLiteral("field emulator radio: %1").arg(why);
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    if (!makeLink(&why)) {
        m_pty.close();
        if (error)
            *error = why;
        Q_EMIT message(why);
        return false;
    }
    Q_EMIT message(QStringLiteral("radio plugged in: %1").arg(stationPort()));
    return true;
}

void FieldEmulator::unplugRadio()
{
    if (!m_pty.isOpen())
        return;
    removeLink();
    m_pty.close();
    ++m_stats.unplugs;
    Q_EMIT message(QStringLiteral("radio unplugged"));
}

bool FieldEmulator::makeLink(QString *error)
{
    const QString &path = m_options.radioLinkPath;
    if (path.isEmpty())
        return true;
    const QFileInfo info(path);
    if (info.isSymLink()) {
        // A link left by an earlier run (or by the unplugged adapter): re-point it.
        if (!QFile::remove(path)) {
            if (error)
                *error = QStringLiteral("--radio-link %1: cannot replace the existing link").arg(path);
            return false;
        }
    } else if (info.exists()) {
        if (error)
            *error = QStringLiteral("--radio-link %1: exists and is not a symbolic link (not replaced)").arg(path);
        return false;
    }
    if (!QFile::link(m_pty.slavePath(), path)) {
        if (error)
            *error = QStringLiteral("--radio-link %1: cannot create a symbolic link to %2 (does the directory exist?)")
                         .arg(path, m_pty.slavePath());
        return false;
    }
    return true;
}

void FieldEmulator::removeLink()
{
    const QString &path = m_options.radioLinkPath;
    if (path.isEmpty())
        return;
    const QFileInfo info(path);
    // Only our own link: someone may have re-pointed it meanwhile.
    if (info.isSymLink() && info.symLinkTarget() == m_pty.slavePath())
        QFile::remove(path);
}

void FieldEmulator::onTick()
{
    const qint64 now = m_wall.nsecsElapsed();
    const double elapsed = static_cast<double>(now - m_lastWall_ns) * 1e-9;
    m_lastWall_ns = now;
    pump(elapsed);
}

void FieldEmulator::exchangeRadio(std::vector<std::uint8_t> &toStation)
{
    if (!m_pty.isOpen()) {
        toStation.clear();
        return;
    }
    if (!toStation.empty()) {
        const std::size_t n = m_pty.write(toStation.data(), toStation.size());
        m_stats.bytesToStation += n;
        m_stats.bytesDropped += toStation.size() - n;
        toStation.clear();
    }
    const std::vector<std::uint8_t> in = m_pty.read();
    if (!in.empty()) {
        m_world->stationTransmit(in.data(), in.size());
        m_stats.bytesFromStation += in.size();
    }
}

void FieldEmulator::pump(double elapsed_s)
{
    if (std::isfinite(elapsed_s) && elapsed_s > 0.0)
        m_debt_s += elapsed_s;
    if (m_debt_s > m_options.maxCatchUp_s) {
        m_stats.skipped_s += m_debt_s - m_options.maxCatchUp_s;
        m_debt_s = m_options.maxCatchUp_s;
    }
    std::vector<std::uint8_t> toStation;
    exchangeRadio(toStation); // what the station wrote since the last tick goes on the air now
    const double dt = m_world->config().physicsStep_s;
    const double framePeriod = 1.0 / m_options.frameRate_hz;
    while (m_debt_s + kEps_s >= dt) {
        m_debt_s -= dt;
        if (m_world->time() + kEps_s >= m_nextFrame_s) {
            m_pending.push_back(m_detector.detect(m_world->truth()));
            m_nextFrame_s += framePeriod;
        }
        m_world->step();
        const std::vector<std::uint8_t> out = m_world->stationReceive();
        toStation.insert(toStation.end(), out.begin(), out.end());
        // Vision sends a frame once its latency has passed.
        while (m_publisher && !m_pending.empty() && m_pending.front().sentTime_s <= m_world->time() + kEps_s) {
            DetectionFrame f = std::move(m_pending.front());
            m_pending.pop_front();
            if (m_options.frameLimit > 0 && m_stats.framesPublished >= m_options.frameLimit)
                continue;
            f.captureTime_s = visionStamp(f.captureTime_s);
            f.sentTime_s = visionStamp(f.sentTime_s);
            const bool withGeometry = m_world->time() + kEps_s >= m_nextGeometry_s;
            if (withGeometry)
                m_nextGeometry_s = m_world->time() + m_options.geometryPeriod_s;
            QString why;
            const bool ok = withGeometry ? m_publisher->publish(f, m_scenario.field, &why) : m_publisher->publish(f, &why);
            if (ok) {
                ++m_stats.framesPublished;
                if (m_options.frameLimit > 0 && m_stats.framesPublished == m_options.frameLimit)
                    Q_EMIT frameLimitReached();
            } else {
                ++m_stats.publishErrors;
                if (!m_reportedPublishError) { // once, not 60 times a second
                    m_reportedPublishError = true;
                    qCWarning(lcFieldEmu).noquote() << why;
                    Q_EMIT message(why);
                }
            }
        }
    }
    exchangeRadio(toStation); // the robots' replies leave the station's module
}

} // namespace ssl::sim
