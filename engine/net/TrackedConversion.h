#pragma once

#include "core/DetectionFrame.h"

#include <QByteArray>
#include <QString>

class TrackerWrapperPacket;
class TrackedFrame;

namespace ssl::net {

// A league tracker's output (TrackerWrapperPacket, match log record type 5)
// → the engine's types. Unlike the raw SSL-Vision frame the tracked frame is
// already in metres, so no unit conversion happens here.
class TrackedConversion
{
public:
    // The camera id a tracked frame gets as a DetectionFrame: all cameras
    // are already merged, so one pseudo-camera.
    static constexpr int kPseudoCameraId = 0;

    // Bytes → packet. False (with the reason) when they do not parse or the
    // required fields (uuid; frame number, timestamp, positions) are missing.
    static bool parse(const QByteArray &bytes, TrackerWrapperPacket &out, QString *why = nullptr);

    // One pseudo-camera frame: frameNumber, captureTime_s = sentTime_s = the
    // tracker's timestamp; confidence = visibility (1 when absent). False for
    // non-finite values, robot ids above 15 or a robot without team colour.
    static bool toDetectionFrame(const TrackedFrame &in, DetectionFrame &out, QString *why = nullptr);
};

} // namespace ssl::net
