#include "vision/GainProbeBits.h"

#include <algorithm>
#include <array>

namespace ssl::vision {

namespace {
constexpr int kCellValues = 8; // raw values per coarse cell and channel (ColorLut::coarseIndex: v >> 3)
constexpr int kCells = 256 / kCellValues;
static_assert(kCells == 32, "one 32-bit word holds a row of cells along the last channel");

// Coarse cells [lo, hi] that the mapped values of raw cell a reach (no monotonicity assumed).
struct Span
{
    int lo, hi;
};

std::array<Span, kCells> spans(const std::array<std::uint8_t, 256> &map)
{
    std::array<Span, kCells> s{};
    for (int a = 0; a < kCells; ++a) {
        int lo = 255, hi = 0;
        for (int v = a * kCellValues; v < (a + 1) * kCellValues; ++v)
            lo = std::min<int>(lo, map[std::size_t(v)]), hi = std::max<int>(hi, map[std::size_t(v)]);
        s[std::size_t(a)] = {lo / kCellValues, hi / kCellValues};
    }
    return s;
}

std::uint32_t rangeMask(Span s)
{
    const std::uint32_t upTo = s.hi >= 31 ? ~0u : (1u << (s.hi + 1)) - 1u;
    return upTo & ~((1u << s.lo) - 1u);
}
} // namespace

void GainProbeBits::build(const ColorLut &lut, ImageFormat format, const BrightnessModel::Tiles &tiles)
{
    const std::uint32_t *base = lut.coarseBits(format); // throws for Bayer; word (a << 5) | b, bit c
    m_format = format;
    m_levels = int(tiles.scale.size());
    m_bits.assign(std::size_t(m_levels) * kWords, 0u);
    std::vector<std::uint32_t> alongC(kWords), alongB(kWords);
    for (int l = 0; l < m_levels; ++l) {
        // Channel order of the table: B, G, R (all scaled) or Y (scaled), U, V (centred).
        const auto s0 = spans(tiles.scale[std::size_t(l)]);
        const auto s12 = spans(format == ImageFormat::Yuyv ? tiles.centred[std::size_t(l)] : tiles.scale[std::size_t(l)]);
        std::array<std::uint32_t, kCells> cMask{};
        for (int c = 0; c < kCells; ++c)
            cMask[std::size_t(c)] = rangeMask(s12[std::size_t(c)]);
        // Last channel: bit c of a word set when the word has a bit in c's interval.
        for (int w = 0; w < kWords; ++w) {
            std::uint32_t out = 0;
            const std::uint32_t in = base[w];
            if (in)
                for (int c = 0; c < kCells; ++c)
                    out |= (in & cMask[std::size_t(c)]) ? 1u << c : 0u;
            alongC[std::size_t(w)] = out;
        }
        // Middle channel, then the first: OR of the words in the interval.
        for (int a = 0; a < kCells; ++a)
            for (int b = 0; b < kCells; ++b) {
                std::uint32_t out = 0;
                for (int j = s12[std::size_t(b)].lo; j <= s12[std::size_t(b)].hi; ++j)
                    out |= alongC[std::size_t((a << 5) | j)];
                alongB[std::size_t((a << 5) | b)] = out;
            }
        std::uint32_t *dst = m_bits.data() + std::size_t(l) * kWords;
        for (int a = 0; a < kCells; ++a)
            for (int b = 0; b < kCells; ++b) {
                std::uint32_t out = 0;
                for (int i = s0[std::size_t(a)].lo; i <= s0[std::size_t(a)].hi; ++i)
                    out |= alongB[std::size_t((i << 5) | b)];
                dst[(a << 5) | b] = out;
            }
    }
}

} // namespace ssl::vision
