#pragma once

#include <vector>

namespace ssl::sim {

// What makes simulated SSL-Vision look like a real one, beyond the Gaussian
// noise, misses and latency of DetectionNoise (which it adds to). Used by
// CameraSplitDetector: `ssl-station sim --serve` always, the in-process
// SimulationSession when any of these is set (!isPlain()); scenario "vision".
struct VisionRealism
{
    int cameras = 1;                  // 1 (whole field), 2 (halves, x < 0 / x ≥ 0) or 4 (quadrants)
    double overlap_m = 0.3;           // each camera sees this far past its part of the field [m]
    double jitter_s = 0.0;            // sent time = capture + latency + U(−jitter, +jitter) [s]
    double edgeMissProbability = 0.0; // extra miss chance within edgeWidth_m of a camera's image edge [0–1]
    double edgeWidth_m = 0.3;         // [m]
    double falseBallRate_hz = 0.0;    // false ball detections per camera per second, uniform in its view [1/s]
    std::vector<double> cameraNoise_m; // σ of positions per camera id [m]; missing: DetectionNoise::position_m

    // Nothing beyond DetectionNoise is asked for (one camera, no jitter, edge misses, false balls).
    bool isPlain() const
    {
        return cameras == 1 && jitter_s == 0.0 && edgeMissProbability == 0.0 && falseBallRate_hz == 0.0 &&
               cameraNoise_m.empty();
    }
};

} // namespace ssl::sim
