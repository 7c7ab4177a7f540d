#pragma once

#include "core/DetectionFrame.h"

#include <vector>

namespace ssl::vision {

// Several cameras with overlapping views into one world view: the same
// robot (team + id) seen by two cameras becomes one detection at the
// confidence-weighted mean pose; balls closer than sameBall_m are one ball.
// The merged frame has cameraId −1, the newest frame number and the mean
// capture time.
class CameraMerger
{
public:
    static constexpr int kMergedCameraId = -1;
    static DetectionFrame merge(const std::vector<DetectionFrame> &frames, double sameBall_m = 0.1);
};

} // namespace ssl::vision
