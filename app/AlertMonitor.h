#pragma once

#include "loop/WorldSnapshot.h"

#include <QString>

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

class QSettings;

namespace ssl::app {

// Limits over snapshot fields above which the operator is alerted; kept in
// QSettings (alerts/…) and edited in Settings → Alert thresholds.
struct AlertThresholds
{
    double notSeen_s = 0.5;         // a robot of ours without a detection this long
    double lowBattery_V = 14.0;     // 4S LiPo: ~3.5 V per cell
    double kickerCharge_s = 3.0;    // kicker not ready this long (the capacitor charges in ~1.5 s)
    double radioLoss = 0.2;         // share of commands that did not arrive (0…1)
    double noTelemetry_s = 1.0;     // commands sent, no telemetry back this long
    double minFrameRate_hz = 30.0;  // detection frames used per second
    double refereeSilence_s = 1.0;  // referee attached, no message accepted this long

    static AlertThresholds load(const QSettings &settings);
    void save(QSettings &settings) const;
};

// What needs the operator now, evaluated from the engine's snapshots (the
// engine owns the state; this only compares its fields with thresholds and
// remembers, on the snapshot clock, since when a condition holds). Alerts
// are keyed by kind and robot; each one can be dismissed, which hides it
// until its condition ends and comes back. Newest first.
class AlertMonitor
{
public:
    enum class Kind { NotSeen, Failsafe, HallFault, LowBattery, KickerNotCharging, RadioLoss, VisionRate, RefereeLost };
    enum class Severity { Critical, Warning };
    struct Alert
    {
        Kind kind;
        std::optional<RobotId> robot;
        Severity severity = Severity::Warning;
        QString text;
        double since_s = 0.0;     // snapshot time the condition began
        std::uint64_t order = 0;  // raise order: higher is newer
    };
    // Grace after the first snapshot before frame rate and referee are judged.
    static constexpr double kStartGrace_s = 2.0;

    void setThresholds(const AlertThresholds &thresholds) { m_thresholds = thresholds; }
    const AlertThresholds &thresholds() const { return m_thresholds; }
    // Evaluates one snapshot: raises what began, ends what stopped.
    void update(const loop::WorldSnapshot &snapshot);
    // Shown alerts (active, not dismissed), newest first.
    std::vector<Alert> alerts() const;
    bool active(Kind kind, std::optional<RobotId> robot = std::nullopt) const;
    void dismiss(Kind kind, std::optional<RobotId> robot = std::nullopt);
    void dismissAll();
    // Robots with a shown alert: their status row and field marker flash.
    std::vector<RobotId> flashingRobots() const;
    static QString kindName(Kind kind);
    // "kind:team:id" — a stable key for a view's dismiss button.
    static QString key(Kind kind, std::optional<RobotId> robot);
    static std::optional<std::pair<Kind, std::optional<RobotId>>> parseKey(const QString &key);

private:
    using Key = std::pair<int, int>; // kind, robot (team * 1000 + id; -1: none)
    static Key keyOf(Kind kind, std::optional<RobotId> robot);
    struct Entry
    {
        Alert alert;
        bool dismissed = false;
        bool seen = false; // still holds in this snapshot
    };
    void raise(Kind kind, std::optional<RobotId> robot, Severity severity, const QString &text, double now_s);

    AlertThresholds m_thresholds;
    std::map<Key, Entry> m_entries;
    std::map<RobotId, double> m_kickerLowSince_s;
    std::optional<std::uint64_t> m_refereeAccepted;
    double m_refereeChanged_s = 0.0;
    std::optional<double> m_firstTime_s;
    std::optional<double> m_lastTime_s;
    bool m_rateLow = false;
    std::uint64_t m_order = 0;
};

} // namespace ssl::app
