#pragma once

#include "vision/BrightnessModel.h"
#include "vision/ColorLut.h"
#include "vision/ImageFormat.h"

#include <cstdint>
#include <vector>

namespace ssl::vision {

// The sparse probe's bit tables with the brightness gain folded in (issue
// 17), for its vector path (LatticeProbe) on BGR frames with auto-calibrated
// thresholds. Per gain level of the tiles, one bit per coarse cell of the
// camera's raw pixel: set when some raw colour of the cell, once normalised
// at that level, lands in a coarse cell of ColorLut that is not 0 — the same
// bits as GainFoldedLut's folded cells that are not 0, but built in well
// under a millisecond (GainFoldedLut takes tens), since a gain change from
// the online colour update rebuilds them on the processing thread: per
// channel the raw cell reaches an interval of cells (the level's scale table
// is applied per channel), so the set is the ColorLut's non-empty cells
// dilated by those intervals, one axis at a time on 32-bit words.
class GainProbeBits
{
public:
    static constexpr int kWords = (1 << 15) / 32; // words of one level's table

    // For one image size's tiles and one input format (BGR: all three
    // channels scaled; YUYV: Y scaled, U and V about 128). Builds the table of
    // `lut` for the format if it was not built yet.
    void build(const ColorLut &lut, ImageFormat format, const BrightnessModel::Tiles &tiles);
    void clear() { m_bits.clear(); m_levels = 0; }
    bool empty() const { return m_bits.empty(); }
    ImageFormat format() const { return m_format; }
    int levels() const { return m_levels; }
    // Level 0's table; level l's is kWords words further.
    const std::uint32_t *bits(int level = 0) const { return m_bits.data() + std::size_t(level) * kWords; }

private:
    std::vector<std::uint32_t> m_bits; // levels × kWords
    int m_levels = 0;
    ImageFormat m_format = ImageFormat::Bgr;
};

} // namespace ssl::vision
