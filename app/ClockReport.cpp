#include "ClockReport.h"

#include "net/SimulationTime.h"

#include <cmath>

namespace ssl::app {

namespace {
// Sender seconds per second of ours: drift is −(delay growth per sender second).
double rate(const SenderClock::Status &c)
{
    return 1.0 / (1.0 - c.drift_ppm * 1e-6);
}
} // namespace

QJsonObject ClockReport::json(const SenderClock::Status &c)
{
    return {{"offset_s", c.offset_s},
            {"drift_ppm", c.driftKnown ? QJsonValue(c.drift_ppm) : QJsonValue(QJsonValue::Null)},
            {"jitter_ms", c.jitter_s * 1e3},
            {"jumps", double(c.jumps)},
            {"suspects", double(c.suspects)},
            {"absurd", c.absurd},
            {"simulated", net::SimulationTime::isSimulated(c)},
            {"samples", double(c.samples)}};
}

QJsonObject ClockReport::json(const std::map<int, SenderClock::Status> &cameras)
{
    QJsonObject o;
    for (const auto &[camera, c] : cameras)
        o.insert(QStringLiteral("camera_%1").arg(camera), json(c));
    return o;
}

QString ClockReport::text(const SenderClock::Status &c)
{
    if (!c.locked)
        return QStringLiteral("no stamps yet");
    if (net::SimulationTime::isSimulated(c)) // grSim: its time runs at its own pace; the line would not hold
        return QStringLiteral("simulated time (%1 s per second of ours; stamps taken at receive), offset %2, %3 jump%4")
            .arg(rate(c), 0, 'f', 3)
            .arg(SenderClock::formatOffset(c.offset_s))
            .arg(c.jumps)
            .arg(c.jumps == 1 ? QString() : QStringLiteral("s"));
    return QStringLiteral("offset %1%2, drift %3, jitter %4 ms, %5 jump%6")
        .arg(SenderClock::formatOffset(c.offset_s),
             c.absurd ? QStringLiteral(" (absurd: converted with the estimate)") : QString(),
             c.driftKnown ? QStringLiteral("%1 ppm").arg(c.drift_ppm, 0, 'f', 1) : QStringLiteral("not yet (10 s)"))
        .arg(c.jitter_s * 1e3, 0, 'f', 2)
        .arg(c.jumps)
        .arg(c.jumps == 1 ? QString() : QStringLiteral("s"));
}

QString ClockReport::compact(const std::map<int, SenderClock::Status> &cameras, bool *warn)
{
    if (warn)
        *warn = false;
    const SenderClock::Status *worst = nullptr;
    for (const auto &[camera, c] : cameras) {
        if (!c.locked)
            continue;
        // A simulation's time since its start is absurd by design, not a fault.
        if (warn && ((c.absurd && !net::SimulationTime::isSimulated(c)) || c.jumps > 0))
            *warn = true;
        if (!worst || std::abs(c.offset_s) > std::abs(worst->offset_s))
            worst = &c;
    }
    if (!worst)
        return {};
    if (net::SimulationTime::isSimulated(*worst))
        return QStringLiteral("clock: simulated time (%1\u00d7)").arg(rate(*worst), 0, 'f', 2);
    return QStringLiteral("clock %1").arg(SenderClock::formatOffset(worst->offset_s));
}

} // namespace ssl::app
