#pragma once

#include "core/SenderClock.h"

#include <QJsonObject>
#include <QString>

#include <map>

namespace ssl::app {

// How the command line and the window show senders' clocks (SenderClock).
class ClockReport
{
public:
    // {"camera_0": {"offset_s", "drift_ppm", "jitter_ms", "jumps", "suspects", "absurd", "samples"}, …}
    static QJsonObject json(const std::map<int, SenderClock::Status> &cameras);
    static QJsonObject json(const SenderClock::Status &clock);
    // "offset −56.1 years (absurd), drift 0.0 ppm, jitter 0.04 ms, 0 jumps"
    static QString text(const SenderClock::Status &clock);
    // The status bar's one item: the camera furthest off, e.g. "clock −56.1 years";
    // empty without cameras. warn: absurd offset or a jump on some camera.
    static QString compact(const std::map<int, SenderClock::Status> &cameras, bool *warn = nullptr);
};

} // namespace ssl::app
