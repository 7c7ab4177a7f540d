#pragma once

#include "core/DetectionSource.h"
#include "core/FieldGeometry.h"
#include "net/MatchLogFormat.h"
#include "net/RefereeState.h"

#include <QString>

#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace ssl::net {

// Replays a match log as a DetectionSource on virtual time: play/pause,
// single steps (one vision frame), seek, speed factor, and an index of
// referee events (every new command) to jump to. Time 0 is the log's first
// record. Nothing moves by itself: the owner calls advance(elapsed wall
// time) — the engine once per cycle, or a panel's timer — so replay is as
// deterministic as its caller.
//
// Replayed frames carry player time: sentTime_s is when the record was
// received (player seconds), captureTime_s that minus the original capture
// → send latency, so a tracker on the player's clock sees the original
// timing.
//
// Thread-safe: the engine thread advances it and takes its frames while the
// GUI's log player panel plays, pauses, steps and seeks it. What load()
// builds (the records, refereeEvents(), visionFrames(), sourceName()) does
// not change afterwards; load() and setRecords() must not race with readers.
// Every jump that is not plain playing (seek, step back, a new log) counts
// as a discontinuity, so the consumer knows to reset its tracking.
class LogPlayer : public DetectionSource
{
public:
    struct RefereeEvent
    {
        double time_s = 0.0;
        RefereeState state;
        QString label; // e.g. "12.3 s  STOP"
    };

    LogPlayer();
    explicit LogPlayer(std::vector<MatchLogRecord> records);
    ~LogPlayer() override;

    // Reads the file (plain or .gz). A truncated or corrupt tail is not an
    // error: what was readable is loaded and loadMessage() says what was cut.
    //
    // A log with tracker records (type 5) but no raw vision (types 2/4), as
    // an autoref or TIGERs tracker writes, replays its TrackedFrames as
    // DetectionFrames of one pseudo-camera (TrackedConversion); with raw
    // vision present the tracker records are decoded but not replayed.
    // loadMessage() / trackerMessage() say which happened.
    bool load(const QString &path, QString *error = nullptr);
    void setRecords(std::vector<MatchLogRecord> records);
    const QString &loadMessage() const { return m_loadMessage; }
    bool truncated() const { return m_truncated; }

    // DetectionSource
    QString sourceName() const override { return QStringLiteral("log %1").arg(m_name); }
    std::vector<DetectionFrame> takeDetections() override;
    // The same, with discontinuities() read under the same lock, so a seek
    // from another thread falls either before both or after both.
    std::vector<DetectionFrame> takeDetections(std::uint64_t &discontinuities);
    // Referee states crossed since the last call (in replay order).
    std::vector<RefereeState> takeRefereeStates();

    // Transport.
    void play();
    void pause();
    bool playing() const;
    // Clamped to [0.01, 100].
    void setSpeed(double factor);
    double speed() const;
    // Moves playing time by elapsed × speed; stops (paused) at the end.
    void advance(double elapsedWall_s);
    // Jumps without replaying what lies between: the vision frame at exactly
    // t_s is the next one out; the referee state in force at t_s comes out at once.
    void seek(double t_s);
    // To the next / previous vision frame, which is then handed out; pauses.
    bool stepForward();
    bool stepBackward();
    bool seekToRefereeEvent(size_t index);

    double position_s() const;
    double duration_s() const { return m_duration_s; }
    bool atEnd() const;
    // Counts seeks, backward steps and loads: a consumer seeing it change
    // drops what it tracked, since time went backwards or jumped.
    std::uint64_t discontinuities() const;

    const std::vector<RefereeEvent> &refereeEvents() const { return m_events; }
    std::optional<RefereeState> refereeAt(double t_s) const;
    std::optional<FieldGeometry> geometryAt(double t_s) const;
    size_t visionFrames() const { return m_frames.size(); }
    size_t undecodable() const { return m_undecodable; } // vision/referee/tracker records that did not parse
    size_t trackerRecords() const { return m_trackerRecords; } // type-5 records that parsed
    // Non-empty when the frames replayed are a tracker's (its source name).
    const QString &trackerSource() const { return m_trackerSource; }
    bool replaysTracker() const { return !m_trackerSource.isEmpty(); }
    const QString &trackerMessage() const { return m_trackerMessage; }

private:
    struct TimedFrame
    {
        double t_s;
        DetectionFrame frame;
    };
    template <class T>
    struct Timed
    {
        double t_s;
        T value;
    };
    void moveTo(double t_s, bool emit); // with m_mutex held
    void seekLocked(double t_s);

    QString m_name;
    QString m_loadMessage;
    bool m_truncated = false;
    std::vector<TimedFrame> m_frames;
    std::vector<Timed<RefereeState>> m_referee;
    std::vector<Timed<FieldGeometry>> m_geometry;
    std::vector<RefereeEvent> m_events;
    size_t m_undecodable = 0;
    size_t m_trackerRecords = 0;
    QString m_trackerSource;
    QString m_trackerMessage;
    double m_duration_s = 0.0;
    double m_position_s = 0.0;
    size_t m_nextFrame = 0;   // first frame with t > position (not yet handed out)
    size_t m_nextReferee = 0;
    bool m_playing = false;
    double m_speed = 1.0;
    std::vector<DetectionFrame> m_out;
    std::vector<RefereeState> m_refereeOut;
    std::uint64_t m_discontinuities = 0;
    mutable std::mutex m_mutex; // the transport state above (position, queues, playing, speed)
};

} // namespace ssl::net
