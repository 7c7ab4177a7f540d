#pragma once

#include <cstdint>

namespace ssl::vision {

// The vector form of ColorSegmenter::encodeSparse's first pass on BGR
// input (issue 17: the probe cost as much as ssl-vision's whole AVX2
// threshold pass). For one row and each full tile of kTileWidth pixels it
// says whether one of the tile's 8 lattice pixels (every second pixel from
// the tile's first) lies in a coarse cell whose bit is set
// (ColorLut::coarseBits, GainProbeBits). A clear bit means no colour of
// the cell has a class, so a tile without a set bit has no coloured lattice
// pixel; the segmenter classifies the others exactly, and its hit tiles are
// those of the portable loop, bit for bit.
// The AVX2 path (8 pixels: two shuffles, one gather of the 4 KB bit table)
// is chosen at run time when the CPU has AVX2; otherwise, or when disabled,
// a portable loop gives the same answer.
class LatticeProbe
{
public:
    static constexpr int kTileWidth = 16;
    static constexpr int kBitWords = (1 << 15) / 32; // words of one bit table

    // The CPU has AVX2 and it has not been disabled.
    static bool vectorised();
    // Allows (true, the default) or forbids the AVX2 path, for tests and
    // benches that compare both. Returns the previous setting.
    static bool setVectorEnabled(bool enabled);

    // row: the first byte of a BGR row; fullTiles: tiles of kTileWidth
    // pixels inside it. bits: one bit table, or with levels (a tile's gain
    // level, one per tile) the first of kBitWords-word tables, one per level.
    // Writes maybe[0 .. fullTiles). The AVX2 path when vectorised().
    static void maybeBgr(const std::uint8_t *row, int fullTiles, const std::uint32_t *bits,
                         const std::uint16_t *levels, std::uint8_t *maybe);
    // The portable path, always.
    static void maybeBgrPortable(const std::uint8_t *row, int fullTiles, const std::uint32_t *bits,
                                 const std::uint16_t *levels, std::uint8_t *maybe);
};

} // namespace ssl::vision
