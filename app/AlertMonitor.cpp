#include "AlertMonitor.h"

#include <QSettings>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace ssl::app {

namespace {
QString robotText(RobotId r)
{
    return QStringLiteral("%1 %2").arg(teamName(r.team)).arg(r.id);
}
} // namespace

AlertThresholds AlertThresholds::load(const QSettings &s)
{
    AlertThresholds t;
    t.notSeen_s = s.value(QStringLiteral("alerts/notSeen_s"), t.notSeen_s).toDouble();
    t.lowBattery_V = s.value(QStringLiteral("alerts/lowBattery_V"), t.lowBattery_V).toDouble();
    t.kickerCharge_s = s.value(QStringLiteral("alerts/kickerCharge_s"), t.kickerCharge_s).toDouble();
    t.radioLoss = s.value(QStringLiteral("alerts/radioLoss"), t.radioLoss).toDouble();
    t.noTelemetry_s = s.value(QStringLiteral("alerts/noTelemetry_s"), t.noTelemetry_s).toDouble();
    t.minFrameRate_hz = s.value(QStringLiteral("alerts/minFrameRate_hz"), t.minFrameRate_hz).toDouble();
    t.refereeSilence_s = s.value(QStringLiteral("alerts/refereeSilence_s"), t.refereeSilence_s).toDouble();
    return t;
}

void AlertThresholds::save(QSettings &s) const
{
    s.setValue(QStringLiteral("alerts/notSeen_s"), notSeen_s);
    s.setValue(QStringLiteral("alerts/lowBattery_V"), lowBattery_V);
    s.setValue(QStringLiteral("alerts/kickerCharge_s"), kickerCharge_s);
    s.setValue(QStringLiteral("alerts/radioLoss"), radioLoss);
    s.setValue(QStringLiteral("alerts/noTelemetry_s"), noTelemetry_s);
    s.setValue(QStringLiteral("alerts/minFrameRate_hz"), minFrameRate_hz);
    s.setValue(QStringLiteral("alerts/refereeSilence_s"), refereeSilence_s);
}

AlertMonitor::Key AlertMonitor::keyOf(Kind kind, std::optional<RobotId> robot)
{
    return {static_cast<int>(kind), robot ? static_cast<int>(robot->team) * 1000 + robot->id : -1};
}

QString AlertMonitor::key(Kind kind, std::optional<RobotId> robot)
{
    return robot ? QStringLiteral("%1:%2:%3").arg(static_cast<int>(kind)).arg(static_cast<int>(robot->team)).arg(robot->id)
                 : QString::number(static_cast<int>(kind));
}

std::optional<std::pair<AlertMonitor::Kind, std::optional<RobotId>>> AlertMonitor::parseKey(const QString &k)
{
    const QStringList parts = k.split(QLatin1Char(':'));
    bool ok = false;
    const int kind = parts.value(0).toInt(&ok);
    if (!ok || kind < 0 || kind > static_cast<int>(Kind::RefereeLost) || (parts.size() != 1 && parts.size() != 3))
        return std::nullopt;
    std::optional<RobotId> robot;
    if (parts.size() == 3)
        robot = RobotId{parts[1].toInt() == 1 ? Team::Yellow : Team::Blue, parts[2].toInt()};
    return std::make_pair(static_cast<Kind>(kind), robot);
}

QString AlertMonitor::kindName(Kind kind)
{
    switch (kind) {
    case Kind::NotSeen: return QStringLiteral("not seen");
    case Kind::Failsafe: return QStringLiteral("failsafe");
    case Kind::HallFault: return QStringLiteral("Hall fault");
    case Kind::LowBattery: return QStringLiteral("battery low");
    case Kind::KickerNotCharging: return QStringLiteral("kicker not charging");
    case Kind::RadioLoss: return QStringLiteral("radio loss");
    case Kind::VisionRate: return QStringLiteral("vision frame rate");
    case Kind::RefereeLost: return QStringLiteral("referee lost");
    }
    return {};
}

void AlertMonitor::raise(Kind kind, std::optional<RobotId> robot, Severity severity, const QString &text, double now_s)
{
    auto [it, fresh] = m_entries.try_emplace(keyOf(kind, robot));
    Entry &e = it->second;
    if (fresh) {
        e.alert.kind = kind;
        e.alert.robot = robot;
        e.alert.since_s = now_s;
        e.alert.order = ++m_order;
    }
    e.alert.severity = severity;
    e.alert.text = text;
    e.seen = true;
}

void AlertMonitor::update(const loop::WorldSnapshot &s)
{
    const double now = s.time_s;
    if (!m_firstTime_s)
        m_firstTime_s = now;
    const bool advanced = !m_lastTime_s || now > *m_lastTime_s;
    m_lastTime_s = now;
    const bool pastGrace = now - *m_firstTime_s > kStartGrace_s;
    for (auto &[key, e] : m_entries)
        e.seen = false;
    const AlertThresholds &t = m_thresholds;

    const bool simulatorSink = s.sinkName.startsWith(QLatin1String("grSim ")) ||
                               s.sinkName.startsWith(QLatin1String("sim-protocol "));
    for (const loop::RobotStatus &r : s.robots) {
        if (r.robot.team != s.ourTeam)
            continue;
        const QString name = robotText(r.robot);
        // Vision: the tracker's last detection of it, on the snapshot's clock.
        if (!r.tracked) {
            raise(Kind::NotSeen, r.robot, Severity::Critical, QStringLiteral("%1 not seen by vision").arg(name), now);
        } else {
            const double age = s.tracked.time_s - r.tracked->lastSeen_s;
            if (age > t.notSeen_s)
                raise(Kind::NotSeen, r.robot, Severity::Critical,
                      QStringLiteral("%1 not seen for %2 s").arg(name).arg(age, 0, 'f', 1), now);
        }
        // Radio: loss over the link, or nothing back at all. A simulator sink
        // (grSim's port, the simulation protocol) has no firmware telemetry
        // to miss: seen against grSim, every robot was a red "no telemetry".
        if (r.commandsSent > 0 && r.telemetryAge_s > t.noTelemetry_s && !simulatorSink)
            raise(Kind::RadioLoss, r.robot, Severity::Critical,
                  std::isfinite(r.telemetryAge_s)
                      ? QStringLiteral("%1: no telemetry for %2 s").arg(name).arg(r.telemetryAge_s, 0, 'f', 1)
                      : QStringLiteral("%1: no telemetry").arg(name),
                  now);
        else if (!std::isnan(r.packetLoss) && r.packetLoss > t.radioLoss)
            raise(Kind::RadioLoss, r.robot, Severity::Warning,
                  QStringLiteral("%1: radio loss %2 %").arg(name).arg(100.0 * r.packetLoss, 0, 'f', 0), now);
        if (!r.telemetry) {
            m_kickerLowSince_s.erase(r.robot);
            continue;
        }
        const fw::Telemetry &rep = r.telemetry->report;
        if (r.telemetry->failsafe())
            raise(Kind::Failsafe, r.robot, Severity::Critical,
                  QStringLiteral("%1: failsafe engaged (no valid command: motors off)").arg(name), now);
        if (r.telemetry->hallFault())
            raise(Kind::HallFault, r.robot, Severity::Critical,
                  QStringLiteral("%1: Hall fault, wheels %2").arg(name).arg(rep.hallFaultMask, 4, 2, QLatin1Char('0')), now);
        const double volts = rep.batteryMillivolts / 1000.0;
        if (volts < t.lowBattery_V)
            raise(Kind::LowBattery, r.robot, Severity::Warning,
                  QStringLiteral("%1: battery %2 V (< %3 V)").arg(name).arg(volts, 0, 'f', 1).arg(t.lowBattery_V, 0, 'f', 1),
                  now);
        if ((rep.status & fw::kStatusKickerReady) != 0) {
            m_kickerLowSince_s.erase(r.robot);
        } else {
            const double since = m_kickerLowSince_s.try_emplace(r.robot, now).first->second;
            if (now - since > t.kickerCharge_s)
                raise(Kind::KickerNotCharging, r.robot, Severity::Warning,
                      QStringLiteral("%1: kicker not charging (%2 V for %3 s)")
                          .arg(name)
                          .arg(rep.kickerVolts)
                          .arg(now - since, 0, 'f', 0),
                      now);
        }
    }

    // Vision rate: judged while the clock runs (a paused simulator or log
    // uses no frames and is not a failing camera).
    if (advanced)
        m_rateLow = pastGrace && s.frameRate_hz < t.minFrameRate_hz;
    if (m_rateLow)
        raise(Kind::VisionRate, std::nullopt, Severity::Warning,
              QStringLiteral("vision: %1 frames/s (< %2)").arg(s.frameRate_hz, 0, 'f', 0).arg(t.minFrameRate_hz, 0, 'f', 0),
              now);

    // Referee: attached, and its accepted count has not moved for a while.
    if (s.refereeInput) {
        if (!m_refereeAccepted || *m_refereeAccepted != s.refereeInput->accepted) {
            m_refereeAccepted = s.refereeInput->accepted;
            m_refereeChanged_s = now;
        }
        const double silent = now - m_refereeChanged_s;
        if (silent > t.refereeSilence_s)
            raise(Kind::RefereeLost, std::nullopt, Severity::Critical,
                  QStringLiteral("referee: nothing from the game controller for %1 s").arg(silent, 0, 'f', 1), now);
    } else {
        m_refereeAccepted.reset();
    }

    // What no longer holds ends (a dismissed one with it, so it shows again
    // if it comes back).
    for (auto it = m_entries.begin(); it != m_entries.end();)
        it = it->second.seen ? std::next(it) : m_entries.erase(it);
}

std::vector<AlertMonitor::Alert> AlertMonitor::alerts() const
{
    std::vector<Alert> out;
    for (const auto &[key, e] : m_entries)
        if (!e.dismissed)
            out.push_back(e.alert);
    std::sort(out.begin(), out.end(), [](const Alert &a, const Alert &b) { return a.order > b.order; });
    return out;
}

bool AlertMonitor::active(Kind kind, std::optional<RobotId> robot) const
{
    const auto it = m_entries.find(keyOf(kind, robot));
    return it != m_entries.end() && !it->second.dismissed;
}

void AlertMonitor::dismiss(Kind kind, std::optional<RobotId> robot)
{
    const auto it = m_entries.find(keyOf(kind, robot));
    if (it != m_entries.end())
        it->second.dismissed = true;
}

void AlertMonitor::dismissAll()
{
    for (auto &[key, e] : m_entries)
        e.dismissed = true;
}

std::vector<RobotId> AlertMonitor::flashingRobots() const
{
    std::vector<RobotId> out;
    for (const auto &[key, e] : m_entries)
        if (!e.dismissed && e.alert.robot && std::find(out.begin(), out.end(), *e.alert.robot) == out.end())
            out.push_back(*e.alert.robot);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace ssl::app
