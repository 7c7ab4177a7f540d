#pragma once

#include "core/DetectionFrame.h"

#include <QString>

#include <vector>

namespace ssl {

// Where detections come from: camera + vision, SSL-Vision over UDP, a log,
// or the simulator. The engine loop polls it; a source never blocks.
class DetectionSource
{
public:
    virtual ~DetectionSource() = default;
    virtual QString sourceName() const = 0;
    // Frames that arrived since the last call, oldest first.
    virtual std::vector<DetectionFrame> takeDetections() = 0;
    // True once after the source's time jumped (a log seek or step back)
    // before the frames the last takeDetections() returned: the consumer
    // drops its tracks before using them, since they cannot run backwards.
    virtual bool takeTimeJump() { return false; }
};

} // namespace ssl
