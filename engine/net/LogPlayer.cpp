#include "net/LogPlayer.h"

#include "net/MatchLogReader.h"
#include "net/RefereeConversion.h"
#include "net/SslVisionConversion.h"
#include "net/TrackedConversion.h"

#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

#include <QFileInfo>

#include <algorithm>
#include <map>

namespace ssl::net {

LogPlayer::LogPlayer() = default;

LogPlayer::LogPlayer(std::vector<MatchLogRecord> records)
{
    setRecords(std::move(records));
}

LogPlayer::~LogPlayer() = default;

bool LogPlayer::load(const QString &path, QString *error)
{
    MatchLogReader::Contents c;
    if (!MatchLogReader::readAll(path, c, error))
        return false;
    setRecords(std::move(c.records));
    m_name = QFileInfo(path).fileName();
    m_truncated = c.truncated || c.corrupt;
    // What the reader cut (if anything), then what setRecords() decided about tracker frames.
    if (!c.message.isEmpty())
        m_loadMessage = m_trackerMessage.isEmpty() ? c.message : c.message + QStringLiteral("; ") + m_trackerMessage;
    return true;
}

void LogPlayer::setRecords(std::vector<MatchLogRecord> records)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_name = QStringLiteral("(records)");
    m_loadMessage.clear();
    m_truncated = false;
    m_frames.clear();
    m_referee.clear();
    m_geometry.clear();
    m_events.clear();
    m_undecodable = 0;
    m_trackerRecords = 0;
    m_trackerSource.clear();
    m_trackerMessage.clear();
    m_duration_s = 0.0;
    m_position_s = 0.0;
    m_nextFrame = 0;
    m_nextReferee = 0;
    m_playing = false;
    m_out.clear();
    m_refereeOut.clear();
    ++m_discontinuities;
    if (records.empty())
        return;
    std::stable_sort(records.begin(), records.end(),
                     [](const MatchLogRecord &a, const MatchLogRecord &b) { return a.receiveTime_ns < b.receiveTime_ns; });
    const std::int64_t t0 = records.front().receiveTime_ns;
    m_duration_s = static_cast<double>(records.back().receiveTime_ns - t0) * 1e-9;
    FieldGeometry lastGeometry = FieldGeometry::divisionB();
    std::optional<RefereeState> lastReferee;
    // Tracker frames per source (uuid): used only when the log has no raw vision.
    struct TrackerSource
    {
        QString name;
        std::vector<TimedFrame> frames;
    };
    std::map<std::string, TrackerSource> trackers;
    for (const MatchLogRecord &r : records) {
        const double t = static_cast<double>(r.receiveTime_ns - t0) * 1e-9;
        if (r.type == MatchLogFormat::Vision2014 || r.type == MatchLogFormat::Vision2010) {
            // The 2010 wrapper has the same detection messages but an older
            // geometry (other field numbers): from those only detections are used.
            const bool legacy = r.type == MatchLogFormat::Vision2010;
            SSL_WrapperPacket p;
            if (!p.ParsePartialFromArray(r.payload.constData(), r.payload.size()) ||
                (legacy ? (p.has_detection() && !p.detection().IsInitialized()) : !p.IsInitialized())) {
                ++m_undecodable;
                continue;
            }
            if (legacy)
                p.clear_geometry();
            if (p.has_detection()) {
                DetectionFrame f;
                if (SslVisionConversion::fromProto(p.detection(), f)) {
                    const double latency = std::max(0.0, f.sentTime_s - f.captureTime_s);
                    f.sentTime_s = t;
                    f.captureTime_s = t - latency;
                    m_frames.push_back({t, std::move(f)});
                } else {
                    ++m_undecodable;
                }
            }
            if (p.has_geometry()) {
                FieldGeometry g;
                if (SslVisionConversion::fromProto(p.geometry(), lastGeometry, g)) {
                    m_geometry.push_back({t, g});
                    lastGeometry = g;
                }
            }
        } else if (r.type == MatchLogFormat::Tracker2020) {
            TrackerWrapperPacket p;
            if (!TrackedConversion::parse(r.payload, p)) {
                ++m_undecodable;
                continue;
            }
            ++m_trackerRecords;
            if (!p.has_tracked_frame())
                continue;
            DetectionFrame f;
            if (!TrackedConversion::toDetectionFrame(p.tracked_frame(), f)) {
                ++m_undecodable;
                continue;
            }
            // The tracker's timestamp may be predicted ahead of its send time:
            // replayed frames are captured when they were received.
            f.sentTime_s = t;
            f.captureTime_s = t;
            TrackerSource &src = trackers[p.uuid()];
            if (src.name.isEmpty())
                src.name = QString::fromStdString(p.has_source_name() ? p.source_name() : p.uuid());
            src.frames.push_back({t, std::move(f)});
        } else if (r.type == MatchLogFormat::Referee2013) {
            RefereeState s;
            if (!RefereeConversion::parse(r.payload, s)) {
                ++m_undecodable;
                continue;
            }
            if (!lastReferee || lastReferee->commandCounter != s.commandCounter || lastReferee->command != s.command) {
                RefereeEvent e;
                e.time_s = t;
                e.state = s;
                e.label = QStringLiteral("%1 s  %2").arg(t, 0, 'f', 1).arg(RefereeState::commandName(s.command));
                m_events.push_back(e);
            }
            lastReferee = s;
            m_referee.push_back({t, std::move(s)});
        }
    }
    if (!trackers.empty()) {
        // Several trackers in one log (two autorefs) would interleave: the one
        // with the most frames is replayed.
        auto best = trackers.begin();
        for (auto it = trackers.begin(); it != trackers.end(); ++it)
            if (it->second.frames.size() > best->second.frames.size())
                best = it;
        if (!m_frames.empty()) {
            m_trackerMessage = QStringLiteral("tracker frames not replayed: the log has raw vision");
        } else if (!best->second.frames.empty()) {
            m_trackerSource = best->second.name;
            m_frames = std::move(best->second.frames);
            m_trackerMessage = QStringLiteral("no raw vision in the log: replaying %1 tracker frames from %2 as one camera")
                                   .arg(m_frames.size())
                                   .arg(m_trackerSource);
            if (trackers.size() > 1)
                m_trackerMessage += QStringLiteral(" (%1 other tracker sources ignored)").arg(trackers.size() - 1);
        }
    }
    m_loadMessage = m_trackerMessage;
}

void LogPlayer::play()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_playing = true;
}

void LogPlayer::pause()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_playing = false;
}

bool LogPlayer::playing() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_playing;
}

void LogPlayer::setSpeed(double factor)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_speed = std::clamp(factor, 0.01, 100.0);
}

double LogPlayer::speed() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_speed;
}

double LogPlayer::position_s() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_position_s;
}

bool LogPlayer::atEnd() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_position_s >= m_duration_s;
}

std::uint64_t LogPlayer::discontinuities() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_discontinuities;
}

void LogPlayer::moveTo(double t_s, bool emit)
{
    m_position_s = std::clamp(t_s, 0.0, m_duration_s);
    while (m_nextFrame < m_frames.size() && m_frames[m_nextFrame].t_s <= m_position_s) {
        if (emit)
            m_out.push_back(m_frames[m_nextFrame].frame);
        ++m_nextFrame;
    }
    while (m_nextReferee < m_referee.size() && m_referee[m_nextReferee].t_s <= m_position_s) {
        if (emit)
            m_refereeOut.push_back(m_referee[m_nextReferee].value);
        ++m_nextReferee;
    }
}

void LogPlayer::advance(double elapsedWall_s)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_playing || elapsedWall_s <= 0.0)
        return;
    moveTo(m_position_s + elapsedWall_s * m_speed, true);
    if (m_position_s >= m_duration_s)
        m_playing = false;
}

void LogPlayer::seek(double t_s)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    seekLocked(t_s);
}

void LogPlayer::seekLocked(double t_s)
{
    ++m_discontinuities;
    m_out.clear();
    m_refereeOut.clear();
    const double t = std::clamp(t_s, 0.0, m_duration_s);
    // Everything strictly before t counts as passed; the frame at t comes out next.
    m_nextFrame = static_cast<size_t>(
        std::lower_bound(m_frames.begin(), m_frames.end(), t, [](const TimedFrame &f, double v) { return f.t_s < v; }) -
        m_frames.begin());
    // Referee: the state in force at t (one recorded exactly at t included)
    // is handed out at once, so a jump to an event shows that event.
    m_nextReferee = static_cast<size_t>(
        std::upper_bound(m_referee.begin(), m_referee.end(), t,
                         [](double v, const Timed<RefereeState> &f) { return v < f.t_s; }) -
        m_referee.begin());
    m_position_s = t;
    if (m_nextReferee > 0)
        m_refereeOut.push_back(m_referee[m_nextReferee - 1].value);
}

bool LogPlayer::stepForward()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_playing = false;
    if (m_nextFrame >= m_frames.size())
        return false;
    moveTo(m_frames[m_nextFrame].t_s, true);
    return true;
}

bool LogPlayer::stepBackward()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_playing = false;
    // The last frame handed out is m_nextFrame - 1; step to the one before it.
    if (m_nextFrame < 2)
        return false;
    const size_t target = m_nextFrame - 2;
    seekLocked(m_frames[target].t_s);
    moveTo(m_frames[target].t_s, true);
    return true;
}

bool LogPlayer::seekToRefereeEvent(size_t index)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (index >= m_events.size())
        return false;
    seekLocked(m_events[index].time_s);
    return true;
}

std::vector<DetectionFrame> LogPlayer::takeDetections()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return std::exchange(m_out, {});
}

std::vector<DetectionFrame> LogPlayer::takeDetections(std::uint64_t &discontinuities)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    discontinuities = m_discontinuities;
    return std::exchange(m_out, {});
}

std::vector<RefereeState> LogPlayer::takeRefereeStates()
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return std::exchange(m_refereeOut, {});
}

std::optional<RefereeState> LogPlayer::refereeAt(double t_s) const
{
    auto it = std::upper_bound(m_referee.begin(), m_referee.end(), t_s,
                               [](double v, const Timed<RefereeState> &f) { return v < f.t_s; });
    if (it == m_referee.begin())
        return std::nullopt;
    return std::prev(it)->value;
}

std::optional<FieldGeometry> LogPlayer::geometryAt(double t_s) const
{
    if (m_geometry.empty())
        return std::nullopt;
    auto it = std::upper_bound(m_geometry.begin(), m_geometry.end(), t_s,
                               [](double v, const Timed<FieldGeometry> &f) { return v < f.t_s; });
    // Before the first geometry packet the first one is the best guess.
    return it == m_geometry.begin() ? m_geometry.front().value : std::prev(it)->value;
}

} // namespace ssl::net
