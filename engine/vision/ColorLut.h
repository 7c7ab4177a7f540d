#pragma once

#include "vision/ColorThresholds.h"
#include "vision/ImageFormat.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ssl::vision {

// The thresholds compiled for speed (the ssl-vision way). First, one 32-bit
// class mask per channel value: bit k of yMask[y] is set when class k
// accepts Y = y, and likewise for Cr and Cb, so a YCrCb colour's classes are
// yMask[y] & crMask[cr] & cbMask[cb]. Then, because converting every pixel
// to YCrCb costs more than looking it up, a 2^24-entry table per input
// format maps the camera's own pixel (B,G,R or Y,U,V) straight to its class
// (index + 1, 0 = none; the first class wins, the thresholds' priority). The
// tables are filled by running OpenCV's own conversions (cvtColor BGR→YCrCb,
// YUYV→BGR→YCrCb) over every colour, so a pixel's class is exactly what the
// thesis's cvtColor + inRange would give. A table is built on first use
// (≈ 40 ms) and rebuilt when the thresholds change.
class ColorLut
{
public:
    ColorLut() = default;
    explicit ColorLut(const ColorThresholds &thresholds) { compile(thresholds); }

    // Throws std::invalid_argument for more than kMaxClasses classes.
    void compile(const ColorThresholds &thresholds);
    int classCount() const { return m_classCount; }

    // Classes (bit mask) of one YCrCb colour.
    std::uint32_t maskOf(std::uint8_t y, std::uint8_t cr, std::uint8_t cb) const
    {
        return m_masks[0][y] & m_masks[1][cr] & m_masks[2][cb];
    }
    // Class index + 1 of one YCrCb colour (0 = none).
    std::uint8_t labelOfYCrCb(std::uint8_t y, std::uint8_t cr, std::uint8_t cb) const;

    // The table for BGR (index b<<16 | g<<8 | r) or YUYV (index y<<16 | u<<8 | v) input.
    // Throws std::invalid_argument for Bayer (demosaic first).
    const std::uint8_t *table(ImageFormat format) const;

    // A 2^15-entry summary of a table (8 × 8 × 8 colour cells): 0 when no
    // colour of the cell has a class, the label when all have the same one,
    // kMixedCell otherwise. Most pixels (carpet, and the inside of the
    // colour boxes) are decided from this 32 KB table, which stays in cache,
    // without touching the 16 MB one. Index coarseIndex(a, b, c) in the table's
    // channel order.
    static constexpr std::uint8_t kMixedCell = 255;
    const std::uint8_t *coarse(ImageFormat format) const
    {
        table(format);
        return format == ImageFormat::Yuyv ? m_yuyvCoarse.data() : m_bgrCoarse.data();
    }
    // The coarse table as one bit per cell (4 KB, stays in L1 beside the
    // frame's rows): bit i (word i >> 5, bit i & 31) is set when cell i is
    // not 0, i.e. some colour of it may have a class. The sparse probe's
    // vector path reads it (ColorSegmenter::encodeSparse).
    const std::uint32_t *coarseBits(ImageFormat format) const
    {
        table(format);
        return format == ImageFormat::Yuyv ? m_yuyvBits.data() : m_bgrBits.data();
    }
    // The bit form of any 2^15-entry coarse table.
    static std::vector<std::uint32_t> bitsOf(const std::uint8_t *coarse);

    static std::uint32_t coarseIndex(std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
        return ((a >> 3) << 10) | ((b >> 3) << 5) | (c >> 3);
    }

    static std::uint32_t bgrIndex(std::uint8_t b, std::uint8_t g, std::uint8_t r)
    {
        return (std::uint32_t(b) << 16) | (std::uint32_t(g) << 8) | r;
    }

private:
    void buildBgr() const;
    void buildYuyv() const;

    std::array<std::array<std::uint32_t, 256>, 3> m_masks{};
    int m_classCount = 0;
    mutable std::vector<std::uint8_t> m_bgr, m_yuyv; // empty until first use
    mutable std::vector<std::uint8_t> m_bgrCoarse, m_yuyvCoarse;
    mutable std::vector<std::uint32_t> m_bgrBits, m_yuyvBits;
};

} // namespace ssl::vision
