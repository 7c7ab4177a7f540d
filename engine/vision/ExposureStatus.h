#pragma once

#include <QString>

#include <array>

namespace ssl::vision {

// What the auto-exposure loop (ExposureControl, issue 17) is doing: the
// exposure it asks the camera for, what it measured and why it moved.
struct ExposureStatus
{
    bool enabled = false;
    double exposure = 1.0;       // factor asked for (of the exposure when the thresholds were set)
    double frameExposure = 1.0;  // factor the last measured frame was taken with
    double target = 1.0;         // where the last step was heading
    double referenceCarpetY = 0.0; // the carpet's median luma when the thresholds were set (0: not yet)
    double referencePeak = 0.0;  // the dots' brightest channel then (0: too few dots yet)
    double carpetY = 0.0;        // last measured (raw levels)
    double peak = 0.0;           // last measured dots' brightest channel (raw levels; 0: too few dots)
    int updates = 0;             // measures taken
    int moves = 0;               // steps that changed the exposure
    int headroomMoves = 0;       // of those, the markers' headroom (not the carpet) set the target
    int atLimit = 0;             // steps cut by the exposure limits
    bool supported = true;       // false: the camera cannot set its exposure (message says why)
    QString message;
    // White balance: blue and red gains against green (1: the camera's own).
    std::array<double, 2> balance{{1.0, 1.0}};
    std::array<double, 3> referenceBgr{{0.0, 0.0, 0.0}}; // the carpet per channel when the thresholds were set
    int balanceMoves = 0;
    bool balanceSupported = true;
    QString balanceMessage;
};

} // namespace ssl::vision
