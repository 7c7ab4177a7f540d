#include "vision/ColorLut.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace ssl::vision {

namespace {
constexpr std::size_t kTableSize = std::size_t(1) << 24;
constexpr std::size_t kCoarseCells = std::size_t(1) << 15;

std::vector<std::uint8_t> summarize(const std::vector<std::uint8_t> &table)
{
    std::vector<std::uint8_t> cells(kCoarseCells, 0);
    std::vector<bool> seen(kCoarseCells, false);
    for (std::uint32_t i = 0; i < kTableSize; ++i) {
        const std::uint32_t c = ColorLut::coarseIndex(i >> 16, (i >> 8) & 0xff, i & 0xff);
        if (!seen[c]) {
            seen[c] = true;
            cells[c] = table[i];
        } else if (cells[c] != table[i]) {
            cells[c] = ColorLut::kMixedCell;
        }
    }
    return cells;
}
} // namespace

std::vector<std::uint32_t> ColorLut::bitsOf(const std::uint8_t *coarse)
{
    std::vector<std::uint32_t> bits(kCoarseCells / 32, 0u);
    for (std::uint32_t i = 0; i < kCoarseCells; ++i)
        if (coarse[i])
            bits[i >> 5] |= 1u << (i & 31);
    return bits;
}

void ColorLut::compile(const ColorThresholds &thresholds)
{
    if (thresholds.classes.size() > std::size_t(ColorThresholds::kMaxClasses))
        throw std::invalid_argument("ColorLut: more than 32 colour classes");
    for (auto &channel : m_masks)
        channel.fill(0u);
    m_classCount = static_cast<int>(thresholds.classes.size());
    for (int k = 0; k < m_classCount; ++k) {
        const ColorClass &c = thresholds.classes[std::size_t(k)];
        for (std::size_t ch = 0; ch < 3; ++ch)
            for (int v = c.low[ch]; v <= c.high[ch]; ++v)
                m_masks[ch][std::size_t(v)] |= (1u << k);
    }
    m_bgr.clear();
    m_yuyv.clear();
    m_bgrCoarse.clear();
    m_yuyvCoarse.clear();
    m_bgrBits.clear();
    m_yuyvBits.clear();
}

std::uint8_t ColorLut::labelOfYCrCb(std::uint8_t y, std::uint8_t cr, std::uint8_t cb) const
{
    const std::uint32_t mask = maskOf(y, cr, cb);
    return mask ? static_cast<std::uint8_t>(__builtin_ctz(mask) + 1) : std::uint8_t(0);
}

const std::uint8_t *ColorLut::table(ImageFormat format) const
{
    switch (format) {
    case ImageFormat::Bgr:
        if (m_bgr.empty())
            buildBgr();
        return m_bgr.data();
    case ImageFormat::Yuyv:
        if (m_yuyv.empty())
            buildYuyv();
        return m_yuyv.data();
    case ImageFormat::BayerBg: break;
    }
    throw std::invalid_argument("ColorLut: no table for Bayer input (demosaic to BGR first)");
}

void ColorLut::buildBgr() const
{
    m_bgr.assign(kTableSize, 0);
    // One slice per blue value: 256 × 256 pixels (row g, column r).
    cv::Mat slice(256, 256, CV_8UC3), ycrcb;
    for (int b = 0; b < 256; ++b) {
        for (int g = 0; g < 256; ++g) {
            auto *p = slice.ptr<cv::Vec3b>(g);
            for (int r = 0; r < 256; ++r)
                p[r] = cv::Vec3b(static_cast<uchar>(b), static_cast<uchar>(g), static_cast<uchar>(r));
        }
        cv::cvtColor(slice, ycrcb, cv::COLOR_BGR2YCrCb);
        std::uint8_t *out = m_bgr.data() + (std::size_t(b) << 16);
        const auto *q = ycrcb.ptr<cv::Vec3b>(0);
        for (int i = 0; i < 65536; ++i)
            out[i] = labelOfYCrCb(q[i][0], q[i][1], q[i][2]);
    }
    m_bgrCoarse = summarize(m_bgr);
    m_bgrBits = bitsOf(m_bgrCoarse.data());
}

void ColorLut::buildYuyv() const
{
    m_yuyv.assign(kTableSize, 0);
    // One slice per Y: row u, a pixel pair (Y U Y V) per v, decoded as OpenCV decodes a camera's YUYV.
    cv::Mat slice(256, 512, CV_8UC2), bgr, ycrcb;
    for (int y = 0; y < 256; ++y) {
        for (int u = 0; u < 256; ++u) {
            auto *p = slice.ptr<uchar>(u);
            for (int v = 0; v < 256; ++v) {
                p[4 * v + 0] = static_cast<uchar>(y);
                p[4 * v + 1] = static_cast<uchar>(u);
                p[4 * v + 2] = static_cast<uchar>(y);
                p[4 * v + 3] = static_cast<uchar>(v);
            }
        }
        cv::cvtColor(slice, bgr, cv::COLOR_YUV2BGR_YUYV);
        cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
        std::uint8_t *out = m_yuyv.data() + (std::size_t(y) << 16);
        for (int u = 0; u < 256; ++u) {
            const auto *q = ycrcb.ptr<cv::Vec3b>(u);
            for (int v = 0; v < 256; ++v)
                out[(u << 8) | v] = labelOfYCrCb(q[2 * v][0], q[2 * v][1], q[2 * v][2]);
        }
    }
    m_yuyvCoarse = summarize(m_yuyv);
    m_yuyvBits = bitsOf(m_yuyvCoarse.data());
}

} // namespace ssl::vision
