#pragma once

#include "core/DetectionFrame.h"
#include "sim/camera/ObjectTruth.h"

#include <cstdint>
#include <vector>

namespace ssl::sim {

// Vision measured against the synthetic camera's ground truth.
//  - Counted objects: not occluded and at least margin_px inside the image
//    (a robot whose pattern is cut by the image edge cannot be identified).
//  - Position/orientation error: of the detection with the right id (robots)
//    or the nearest ball, within matchDistance_m of the truth.
//  - Id accuracy: counted robot-frames with a detection of the right id
//    within matchDistance_m; a missed robot counts as wrong.
//  - Phantom: a detection with no truth object of its kind (counted or not)
//    within phantomDistance_m.
class AccuracyEvaluator
{
public:
    struct Options
    {
        double matchDistance_m = 0.08;
        double phantomDistance_m = 0.15;
        double margin_px = 0.0;
        int width_px = 0, height_px = 0; // image size, for the margin
    };
    struct Summary
    {
        double positionMedian_mm = 0.0, positionP99_mm = 0.0; // robots and balls together
        double robotPositionMedian_mm = 0.0, robotPositionP99_mm = 0.0;
        double ballPositionMedian_mm = 0.0, ballPositionP99_mm = 0.0;
        double orientationMedian_deg = 0.0, orientationP99_deg = 0.0;
        double idAccuracy = 0.0;    // 0–1
        std::int64_t robotFrames = 0, robotsCorrect = 0, ballFrames = 0, ballsFound = 0;
        std::int64_t phantoms = 0, phantomRobots = 0, phantomBalls = 0;
        std::int64_t frames = 0;
    };

    explicit AccuracyEvaluator(const Options &options) : m_options(options) {}

    void add(const DetectionFrame &detections, const std::vector<ObjectTruth> &truth);
    Summary summary() const;

    // The q-quantile (0–1, nearest rank) of values; 0 for none.
    static double quantile(std::vector<double> values, double q);

private:
    bool counted(const ObjectTruth &t) const;

    Options m_options;
    std::vector<double> m_robotPos_mm, m_ballPos_mm, m_orient_deg;
    Summary m_counts;
};

} // namespace ssl::sim
