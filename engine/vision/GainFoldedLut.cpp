#include "vision/GainFoldedLut.h"

#include <algorithm>
#include <array>

namespace ssl::vision {

namespace {
constexpr int kCellValues = 8; // raw values per coarse cell and channel (ColorLut::coarseIndex: v >> 3)
constexpr int kCellsPerChannel = 256 / kCellValues;

// Coarse cells [lo, hi] of ColorLut that the normalised values of raw cell a reach.
struct Span
{
    std::uint8_t lo, hi;
};

std::array<Span, kCellsPerChannel> spans(const std::array<std::uint8_t, 256> &map)
{
    std::array<Span, kCellsPerChannel> s{};
    for (int a = 0; a < kCellsPerChannel; ++a) {
        int lo = 255, hi = 0;
        for (int v = a * kCellValues; v < (a + 1) * kCellValues; ++v) // no monotonicity assumed
            lo = std::min<int>(lo, map[std::size_t(v)]), hi = std::max<int>(hi, map[std::size_t(v)]);
        s[std::size_t(a)] = {std::uint8_t(lo / kCellValues), std::uint8_t(hi / kCellValues)};
    }
    return s;
}
} // namespace

void GainFoldedLut::build(const ColorLut &lut, ImageFormat format, const BrightnessModel::Tiles &tiles)
{
    const std::uint8_t *base = lut.coarse(format); // throws for Bayer
    m_format = format;
    m_levels = int(tiles.scale.size());
    m_cells.assign(std::size_t(m_levels) * kCells, ColorLut::kMixedCell);
    for (int l = 0; l < m_levels; ++l) {
        // Channel order of the table: B, G, R (all scaled) or Y (scaled), U, V (centred).
        const auto s0 = spans(tiles.scale[std::size_t(l)]);
        const auto s12 = spans(format == ImageFormat::Yuyv ? tiles.centred[std::size_t(l)] : tiles.scale[std::size_t(l)]);
        std::uint8_t *out = m_cells.data() + std::size_t(l) * kCells;
        for (int a = 0; a < kCellsPerChannel; ++a)
            for (int b = 0; b < kCellsPerChannel; ++b)
                for (int c = 0; c < kCellsPerChannel; ++c) {
                    const Span sa = s0[std::size_t(a)], sb = s12[std::size_t(b)], sc = s12[std::size_t(c)];
                    const std::uint8_t first = base[(std::uint32_t(sa.lo) << 10) | (std::uint32_t(sb.lo) << 5) | sc.lo];
                    bool uniform = first != ColorLut::kMixedCell;
                    for (int i = sa.lo; uniform && i <= sa.hi; ++i)
                        for (int j = sb.lo; uniform && j <= sb.hi; ++j)
                            for (int k = sc.lo; uniform && k <= sc.hi; ++k)
                                uniform = base[(std::uint32_t(i) << 10) | (std::uint32_t(j) << 5) | std::uint32_t(k)]
                                          == first;
                    if (uniform)
                        out[(a << 10) | (b << 5) | c] = first;
                }
    }
}

} // namespace ssl::vision
