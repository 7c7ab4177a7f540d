#include "vision/LatticeProbe.h"

#include <atomic>
#include <cstddef>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SSL_LATTICE_PROBE_AVX2 1
#endif

namespace ssl::vision {

namespace {

std::atomic<bool> g_vectorEnabled{true};

// ColorLut::coarseIndex(b, g, r) of a pixel's bytes B, G, R (and one ignored byte) as one word.
inline std::uint32_t coarseIndexOfWord(std::uint32_t v)
{
    return ((v << 7) & 0x7c00u) | ((v >> 6) & 0x3e0u) | ((v >> 19) & 0x1fu);
}

inline const std::uint32_t *tableOf(const std::uint32_t *bits, const std::uint16_t *levels, int tx)
{
    return levels ? bits + std::size_t(levels[tx]) * std::size_t(LatticeProbe::kBitWords) : bits;
}

#ifdef SSL_LATTICE_PROBE_AVX2
bool cpuHasAvx2()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
}

__attribute__((target("avx2"))) void maybeBgrAvx2(const std::uint8_t *row, int fullTiles, const std::uint32_t *bits,
                                                  const std::uint16_t *levels, std::uint8_t *maybe)
{
    // Lattice pixel k of a tile starts at byte 6k (k = 0 … 7, the tile's 48 bytes). Lane 0 of the
    // result holds pixels 0–3, lane 1 pixels 4–7, one pixel's B, G, R (and a zero byte) per word:
    // pixels 0, 1, 2 / 4, 5, 6 come from bytes 0–15 / 24–39, pixels 3 / 7 from bytes 8–23 / 32–47.
    const __m256i first = _mm256_setr_epi8(0, 1, 2, -1, 6, 7, 8, -1, 12, 13, 14, -1, -1, -1, -1, -1, //
                                           0, 1, 2, -1, 6, 7, 8, -1, 12, 13, 14, -1, -1, -1, -1, -1);
    const __m256i last = _mm256_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 10, 11, 12, -1, //
                                          -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 10, 11, 12, -1);
    const __m256i bMask = _mm256_set1_epi32(0x7c00), gMask = _mm256_set1_epi32(0x3e0), rMask = _mm256_set1_epi32(0x1f);
    const __m256i bitMask = _mm256_set1_epi32(31), one = _mm256_set1_epi32(1);
    for (int tx = 0; tx < fullTiles; ++tx) {
        const std::uint8_t *q = row + std::size_t(3 * LatticeProbe::kTileWidth) * std::size_t(tx);
        const __m256i a = _mm256_loadu2_m128i(reinterpret_cast<const __m128i *>(q + 24), reinterpret_cast<const __m128i *>(q));
        const __m256i b = _mm256_loadu2_m128i(reinterpret_cast<const __m128i *>(q + 32), reinterpret_cast<const __m128i *>(q + 8));
        const __m256i v = _mm256_or_si256(_mm256_shuffle_epi8(a, first), _mm256_shuffle_epi8(b, last));
        const __m256i i = _mm256_or_si256(_mm256_or_si256(_mm256_and_si256(_mm256_slli_epi32(v, 7), bMask),
                                                          _mm256_and_si256(_mm256_srli_epi32(v, 6), gMask)),
                                          _mm256_and_si256(_mm256_srli_epi32(v, 19), rMask));
        const __m256i words = _mm256_i32gather_epi32(reinterpret_cast<const int *>(tableOf(bits, levels, tx)),
                                                     _mm256_srli_epi32(i, 5), 4);
        const __m256i set = _mm256_and_si256(_mm256_srlv_epi32(words, _mm256_and_si256(i, bitMask)), one);
        maybe[tx] = std::uint8_t(!_mm256_testz_si256(set, set));
    }
}
#else
bool cpuHasAvx2() { return false; }
#endif

} // namespace

bool LatticeProbe::vectorised()
{
    static const bool kAvx2 = cpuHasAvx2();
    return kAvx2 && g_vectorEnabled.load(std::memory_order_relaxed);
}

bool LatticeProbe::setVectorEnabled(bool enabled)
{
    return g_vectorEnabled.exchange(enabled);
}

void LatticeProbe::maybeBgr(const std::uint8_t *row, int fullTiles, const std::uint32_t *bits,
                            const std::uint16_t *levels, std::uint8_t *maybe)
{
#ifdef SSL_LATTICE_PROBE_AVX2
    if (vectorised()) {
        maybeBgrAvx2(row, fullTiles, bits, levels, maybe);
        return;
    }
#endif
    maybeBgrPortable(row, fullTiles, bits, levels, maybe);
}

void LatticeProbe::maybeBgrPortable(const std::uint8_t *row, int fullTiles, const std::uint32_t *bits,
                                    const std::uint16_t *levels, std::uint8_t *maybe)
{
    for (int tx = 0; tx < fullTiles; ++tx) {
        const std::uint8_t *q = row + std::size_t(3 * kTileWidth) * std::size_t(tx);
        const std::uint32_t *table = tableOf(bits, levels, tx);
        std::uint32_t any = 0;
        for (int k = 0; k < kTileWidth / 2; ++k) {
            // Three bytes (the word's fourth is ignored; the last pixel's may be past the tile).
            const std::uint32_t v = std::uint32_t(q[6 * k]) | (std::uint32_t(q[6 * k + 1]) << 8)
                                    | (std::uint32_t(q[6 * k + 2]) << 16);
            const std::uint32_t i = coarseIndexOfWord(v);
            any |= table[i >> 5] >> (i & 31);
        }
        maybe[tx] = std::uint8_t(any & 1u);
    }
}

} // namespace ssl::vision
