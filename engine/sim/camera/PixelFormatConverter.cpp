#include "sim/camera/PixelFormatConverter.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace ssl::sim {

namespace {

// BT.601 video range in 16-bit fixed point: the exact inverse of the
// decoder OpenCV uses for YUV 4:2:2 (R = 1.164 (Y − 16) + 1.596 (V − 128) …).
constexpr int kShift = 16;
constexpr int kHalf = 1 << (kShift - 1);
constexpr int fix(double c) { return int(c * (1 << kShift) + (c >= 0 ? 0.5 : -0.5)); }
constexpr int kYR = fix(0.256788), kYG = fix(0.504129), kYB = fix(0.097906);
constexpr int kUR = fix(-0.148223), kUG = fix(-0.290993), kUB = fix(0.439216);
constexpr int kVR = fix(0.439216), kVG = fix(-0.367788), kVB = fix(-0.071427);
constexpr int kYOffset = 16, kCOffset = 128;

inline uchar clamp8(int v) { return uchar(v < 0 ? 0 : (v > 255 ? 255 : v)); }

cv::Mat toYuyv(const cv::Mat &bgr)
{
    cv::Mat out(bgr.rows, bgr.cols, CV_8UC2);
    for (int y = 0; y < bgr.rows; ++y) {
        const uchar *s = bgr.ptr<uchar>(y);
        uchar *d = out.ptr<uchar>(y);
        for (int x = 0; x < bgr.cols; x += 2, s += 6, d += 4) {
            const int b0 = s[0], g0 = s[1], r0 = s[2], b1 = s[3], g1 = s[4], r1 = s[5];
            d[0] = clamp8(kYOffset + ((kYR * r0 + kYG * g0 + kYB * b0 + kHalf) >> kShift));
            d[2] = clamp8(kYOffset + ((kYR * r1 + kYG * g1 + kYB * b1 + kHalf) >> kShift));
            // Chroma of the pair's mean colour (4:2:2 horizontal subsampling).
            const int r = r0 + r1, g = g0 + g1, b = b0 + b1;
            d[1] = clamp8(kCOffset + ((kUR * r + kUG * g + kUB * b + (1 << kShift)) >> (kShift + 1)));
            d[3] = clamp8(kCOffset + ((kVR * r + kVG * g + kVB * b + (1 << kShift)) >> (kShift + 1)));
        }
    }
    return out;
}

cv::Mat toBayerBg(const cv::Mat &bgr)
{
    cv::Mat out(bgr.rows, bgr.cols, CV_8UC1);
    for (int y = 0; y < bgr.rows; ++y) {
        const cv::Vec3b *s = bgr.ptr<cv::Vec3b>(y);
        uchar *d = out.ptr<uchar>(y);
        // Even rows R G R G …, odd rows G B G B … (channel index in BGR).
        const int even = (y % 2 == 0) ? 2 : 1, odd = (y % 2 == 0) ? 1 : 0;
        for (int x = 0; x < bgr.cols; x += 2) {
            d[x] = s[x][even];
            d[x + 1] = s[x + 1][odd];
        }
    }
    return out;
}

} // namespace

cv::Mat PixelFormatConverter::fromBgr(const cv::Mat &bgr, PixelFormat format)
{
    if (bgr.empty())
        return {};
    if (bgr.type() != CV_8UC3)
        throw std::invalid_argument("PixelFormatConverter::fromBgr needs a CV_8UC3 image");
    switch (format) {
    case PixelFormat::Bgr: return bgr.clone();
    case PixelFormat::Yuyv:
        if (bgr.cols % 2 != 0)
            throw std::invalid_argument("YUYV needs an even image width");
        return toYuyv(bgr);
    case PixelFormat::BayerBg:
        if (bgr.cols % 2 != 0 || bgr.rows % 2 != 0)
            throw std::invalid_argument("Bayer needs an even image width and height");
        return toBayerBg(bgr);
    }
    throw std::invalid_argument("unknown pixel format");
}

cv::Mat PixelFormatConverter::toBgr(const cv::Mat &image, PixelFormat format)
{
    if (image.empty())
        return {};
    cv::Mat out;
    switch (format) {
    case PixelFormat::Bgr:
        if (image.type() != CV_8UC3)
            throw std::invalid_argument("a BGR frame must be CV_8UC3");
        return image.clone();
    case PixelFormat::Yuyv:
        if (image.type() != CV_8UC2)
            throw std::invalid_argument("a YUYV frame must be CV_8UC2");
        cv::cvtColor(image, out, cv::COLOR_YUV2BGR_YUYV);
        return out;
    case PixelFormat::BayerBg:
        if (image.type() != CV_8UC1)
            throw std::invalid_argument("a Bayer frame must be CV_8UC1");
        cv::cvtColor(image, out, cv::COLOR_BayerBG2BGR);
        return out;
    }
    throw std::invalid_argument("unknown pixel format");
}

} // namespace ssl::sim
