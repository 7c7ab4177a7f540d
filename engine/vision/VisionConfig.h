#pragma once

#include "core/RobotPattern.h"

namespace ssl::vision {

// How the pipeline reads the blobs it finds: which pattern each team wears
// and the geometry it checks them against (SI units).
struct VisionConfig
{
    PatternScheme blueScheme = PatternScheme::SslStandard;
    PatternScheme yellowScheme = PatternScheme::SslStandard;
    // The thesis pattern has no id; its robots get this one.
    int thesisBlueId = 0;
    int thesisYellowId = 0;

    // Planes the blobs are mapped onto (parallax, thesis 1.2.2's 4 m high cameras).
    double robotHeight_m = 0.15;   // the pattern on the top plate
    double ballRadius_m = 0.0215;  // its centre is this high, and its silhouette this wide

    // Thesis 4.2.3: the purple front patch must lie within a distance window of the centre patch.
    double thesisFrontMin_m = 0.025;
    double thesisFrontMax_m = 0.080;
    // SSL pattern: a marker dot belongs to a centre when its distance is 65 mm ± this.
    double markerTolerance_m = 0.022;

    // Plausibility of a blob's area against the area the object would have
    // there (from the calibration): outside [min, max] × expected it is not that object.
    double minAreaRatio = 0.2;
    double maxAreaRatio = 2.5;
    // Two robots closer than this are one (duplicate rejection).
    double duplicateDistance_m = 0.12;

    // Thesis 4.2.1's morphological opening (3 × 3, per class). Off by default: it
    // costs a pass per class and the area limits already drop speckle.
    bool morphology = false;
    // Keep the label image in the result (for the panel's mask view).
    bool keepLabels = false;
    // Segment at full resolution only around what a 2-pixel lattice finds
    // (ColorSegmenter::encodeSparse): the cost follows the coloured area,
    // not the frame size. Off: every pixel (ColorSegmenter::encode).
    bool sparseSegmentation = true;
    // Bounded work per frame whatever the noise (issue 17): of the blobs of
    // one class that pass the area check, at most this many (those whose
    // area is nearest the expected one) reach identification; the rest are
    // counted in VisionResult::work.droppedByCap. 4 dots × 22 robots = 88
    // markers of two classes is the most a real frame holds.
    int maxCandidatesPerClass = 128;
    // Thesis pattern: centre and front patch positions from PatchCentroid
    // (coverage-weighted, sub-pixel) instead of the binary regions' centroids.
    // BGR and Bayer input only (YUYV keeps the regions' centroids).
    bool refineThesisPatches = true;
    // Slow online colour update (issue 17, OnlineColorUpdate): every
    // onlineUpdateEvery_frames frames, the classes' boxes and the brightness
    // model's overall gain move a bounded step toward the colours of what
    // the pipeline confirmed (dots of identified robots, a ball seen in
    // consecutive frames, the carpet), never so far that a box holds more
    // than a small share of the carpet. Follows daylight; off by default.
    bool onlineColorUpdate = false;
    int onlineUpdateEvery_frames = 30;
    // Rebuild the look-up table on the vision thread when a box moved
    // (deterministic: tests, benchmarks) instead of on a worker thread
    // (a live camera: no stall, the new table from the first frame after it is ready).
    bool onlineUpdateBlocking = false;
    // Auto exposure (ExposureControl): on the online update's samples (every
    // onlineUpdateEvery_frames frames, with or without the update itself), ask
    // the camera for the exposure that keeps the carpet as bright as when the
    // thresholds were set and the markers below 255 — so the hall's light
    // does not clip the markers. Needs a source that can set its exposure
    // (FrameSource::setExposure). Off by default.
    bool autoExposure = false;
};

} // namespace ssl::vision
