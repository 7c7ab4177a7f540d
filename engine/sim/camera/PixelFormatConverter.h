#pragma once

#include "sim/camera/PixelFormat.h"

#include <opencv2/core.hpp>

namespace ssl::sim {

// Conversions between BGR and the formats a camera delivers. fromBgr() is
// the camera's side (encode); toBgr() is what a frame consumer does (OpenCV's
// decoders: COLOR_YUV2BGR_YUYV, COLOR_BayerBG2BGR).
class PixelFormatConverter
{
public:
    // bgr: CV_8UC3 with even width (and even height for Bayer); throws
    // std::invalid_argument otherwise.
    static cv::Mat fromBgr(const cv::Mat &bgr, PixelFormat format);
    static cv::Mat toBgr(const cv::Mat &image, PixelFormat format);
};

} // namespace ssl::sim
