#pragma once

namespace ssl::sim {

// What a camera delivers.
enum class PixelFormat {
    Bgr,     // CV_8UC3, OpenCV's BGR order
    Yuyv,    // CV_8UC2, YUV 4:2:2 packed Y0 U Y1 V (BT.601 video range, what a
             // UVC camera sends); decode with cv::COLOR_YUV2BGR_YUYV
    BayerBg, // CV_8UC1 raw mosaic (R at (0,0): rows R G R G / G B G B), the
             // layout OpenCV calls "BG"; decode with cv::COLOR_BayerBG2BGR
};

inline const char *pixelFormatName(PixelFormat f)
{
    switch (f) {
    case PixelFormat::Bgr: return "bgr";
    case PixelFormat::Yuyv: return "yuyv";
    case PixelFormat::BayerBg: return "bayer-bg";
    }
    return "?";
}

} // namespace ssl::sim
