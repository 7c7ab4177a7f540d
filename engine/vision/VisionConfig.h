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
};

} // namespace ssl::vision
