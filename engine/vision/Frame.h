#pragma once

#include "vision/ImageFormat.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace ssl::vision {

// One captured image, as a frame source delivers it.
struct Frame
{
    cv::Mat image;
    ImageFormat format = ImageFormat::Bgr;
    int cameraId = 0;
    std::uint64_t frameNumber = 0;
    double captureTime_s = 0.0;
    // The camera's exposure this frame was taken with, as a factor of the one it
    // opened with (FrameSource::setExposure; 1 for sources that cannot set it).
    double exposure = 1.0;
    // Its white balance: blue and red gains (FrameSource::setWhiteBalance; 1 = the camera's own).
    double balanceBlue = 1.0, balanceRed = 1.0;
};

} // namespace ssl::vision
