#pragma once

namespace ssl::vision {

// Pixel layouts the pipeline accepts (the ones cameras deliver).
enum class ImageFormat {
    Bgr,     // CV_8UC3, OpenCV's BGR order
    Yuyv,    // CV_8UC2, packed Y0 U Y1 V (BT.601 video range), as cv::COLOR_YUV2BGR_YUYV decodes it
    BayerBg, // CV_8UC1 raw mosaic in the layout OpenCV calls "BG" (demosaiced with cv::COLOR_BayerBG2BGR)
};

inline const char *imageFormatName(ImageFormat f)
{
    switch (f) {
    case ImageFormat::Bgr: return "bgr";
    case ImageFormat::Yuyv: return "yuyv";
    case ImageFormat::BayerBg: return "bayer-bg";
    }
    return "?";
}

} // namespace ssl::vision
