#pragma once

#include "vision/BrightnessModel.h"
#include "vision/ColorLut.h"
#include "vision/ImageFormat.h"

#include <cstdint>
#include <vector>

namespace ssl::vision {

// ColorLut's coarse summary with each tile's brightness gain folded in
// (issue 17: bounded cost with auto-calibrated thresholds). Dividing a pixel
// by its tile's gain costs three byte look-ups before the coarse table can
// even be read; most pixels are carpet, far from every class. So for every
// gain level of the tiles there is one more 2^15-entry coarse table indexed
// by the camera's raw pixel: a cell holds a label when every raw colour of
// the cell, once normalised at that level, falls in coarse cells of
// ColorLut that all hold that same label (0 included), and
// ColorLut::kMixedCell otherwise. The segmenter reads it first and takes the
// normalising path only for kMixedCell, so its classes are exactly those of
// normalise-then-look-up (it is a conservative summary, never a guess).
class GainFoldedLut
{
public:
    // For the tiles of one image size and one input format (BGR: B, G, R
    // all scaled; YUYV: Y scaled, U and V about 128). Builds the table of
    // `lut` for the format if it was not built yet.
    void build(const ColorLut &lut, ImageFormat format, const BrightnessModel::Tiles &tiles);
    void clear() { m_cells.clear(); m_levels = 0; }
    bool empty() const { return m_cells.empty(); }
    ImageFormat format() const { return m_format; }
    int levels() const { return m_levels; }

    // The folded coarse table of gain level `level` (an index into Tiles::scale).
    const std::uint8_t *coarse(int level) const
    {
        return m_cells.data() + std::size_t(level) * kCells;
    }

    static constexpr std::size_t kCells = std::size_t(1) << 15;

private:
    std::vector<std::uint8_t> m_cells; // levels × kCells
    int m_levels = 0;
    ImageFormat m_format = ImageFormat::Bgr;
};

} // namespace ssl::vision
