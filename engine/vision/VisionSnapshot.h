#pragma once

#include "vision/CaptureWorker.h"
#include "vision/VisionResult.h"

#include <opencv2/core.hpp>

namespace ssl::vision {

// What the camera tuning panel shows of one camera at one moment: the image
// (BGR; the engine may down-scale it, scale says by how much), the blobs and
// detections of that frame, the stage timings and the capture status. A value
// type the engine publishes; cv::Mat shares its pixels, so copies are cheap —
// the engine must not write into an image after publishing it.
struct VisionSnapshot
{
    int cameraId = 0;
    cv::Mat image;      // CV_8UC3 BGR
    double scale = 1.0; // image pixels per camera pixel
    VisionResult result;
    CaptureWorker::Status status;
};

} // namespace ssl::vision
