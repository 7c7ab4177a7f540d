#pragma once

#include "core/DetectionFrame.h"
#include "vision/Blob.h"
#include "vision/ExposureStatus.h"
#include "vision/OnlineUpdateStatus.h"

#include <opencv2/core.hpp>

#include <vector>

namespace ssl::vision {

// Wall time of each pipeline stage for one frame, milliseconds.
struct StageTimings
{
    double convert_ms = 0.0;  // demosaic (Bayer only)
    double segment_ms = 0.0;  // table look-up + run-length encoding (+ morphology)
    double regions_ms = 0.0;  // connected components, areas, centroids
    double identify_ms = 0.0; // field mapping, patterns, ball, duplicates
    double total_ms = 0.0;
};

// How much work a frame took and what was left out to bound it (issue 17).
struct WorkCounters
{
    int tilesSegmented = 0; // sparse segmentation: tiles looked at in full resolution …
    int tilesTotal = 0;     // … of this many (0: dense segmentation)
    int blobs = 0;          // regions within their class's area limits
    int rejectedByArea = 0; // not the size a marker or ball would have where it is seen, or cut by the image edge
    int droppedByCap = 0;   // plausible, but beyond VisionConfig::maxCandidatesPerClass
    int candidates = 0;     // blobs that reached identification
};

// What the pipeline made of one frame: the detections (field metres) and
// what the tuning panel shows (blobs per class, optionally the label image).
struct VisionResult
{
    DetectionFrame detections;
    StageTimings timings;
    std::vector<Blob> blobs;  // every blob within its class's area limits
    int runs = 0;             // run-length segments in the frame
    WorkCounters work;
    ExposureStatus exposure;   // VisionConfig::autoExposure: the exposure asked for (enabled false when off)
    OnlineUpdateStatus online; // VisionConfig::onlineColorUpdate: what it has done (enabled false when off)
    cv::Mat labels;           // CV_8U class index + 1 per pixel, when VisionConfig::keepLabels
};

} // namespace ssl::vision
