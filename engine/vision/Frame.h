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
};

} // namespace ssl::vision
