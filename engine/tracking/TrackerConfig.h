#pragma once

namespace ssl::tracking {

// Noise models and track management of the Tracker. Defaults match the
// station's vision (millimetre-level position noise) and an SSL robot's
// manoeuvres; resources/tracking/tracker.json holds the shipped values.
struct TrackerConfig
{
    // Measurement noise (1σ) of one detection.
    double robotPositionNoise_m = 0.003;
    double robotOrientationNoise_rad = 0.02;
    double ballPositionNoise_m = 0.003;
    // Process noise: spectral density of the (white) acceleration.
    double robotAccelerationNoise = 2.0;         // [m²/s³]: σ(Δv) ≈ 0.18 m/s per 60 Hz frame, > 3 m/s² manoeuvres
    double robotAngularAccelerationNoise = 400.0; // [rad²/s³]
    double ballAccelerationNoise = 60.0;         // [m²/s³] (kicks and bounces)
    // Association.
    double robotGate_m = 0.5;  // a detection farther than this from the prediction is an outlier …
    int outliersToReset = 3;   // … unless this many arrive in a row: the robot was moved
    double ballGate_m = 0.4;
    int ballHitsToConfirm = 3; // a new ball track is reported after this many detections
    double minConfidence = 0.1;
    // Coasting and removal.
    double robotTimeout_s = 1.0;
    double ballTimeout_s = 0.5;
    double visibleWithin_s = 0.05; // "seen" if updated this recently
};

} // namespace ssl::tracking
