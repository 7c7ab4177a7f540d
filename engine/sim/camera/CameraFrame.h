#pragma once

#include "sim/camera/ObjectTruth.h"
#include "sim/camera/PixelFormat.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace ssl::sim {

// One image as a camera delivers it, with the truth it shows.
struct CameraFrame
{
    cv::Mat image;                    // in `format` (see PixelFormat)
    PixelFormat format = PixelFormat::Bgr;
    int cameraId = 0;
    std::uint64_t frameNumber = 0;
    double captureTime_s = 0.0;       // world time at mid-exposure
    double exposure = 1.0;            // SyntheticCamera::setExposure's factor it was taken with
    double balanceBlue = 1.0, balanceRed = 1.0; // SyntheticCamera::setWhiteBalance's gains
    // Every robot and ball whose centre projects inside the image (occluded
    // ones included and flagged), robots first.
    std::vector<ObjectTruth> truth;
};

} // namespace ssl::sim
