#include "vision/ColorSegmenter.h"

#include "vision/GainProbeBits.h"
#include "vision/LatticeProbe.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace ssl::vision {

namespace {

void checkInput(const cv::Mat &image, ImageFormat format)
{
    if (format == ImageFormat::Bgr && image.type() == CV_8UC3)
        return;
    if (format == ImageFormat::Yuyv && image.type() == CV_8UC2 && image.cols % 2 == 0)
        return;
    throw std::invalid_argument("ColorSegmenter: expected BGR CV_8UC3 or YUYV CV_8UC2 (even width)");
}

// Runs of one row of labels.
inline void flushRow(const std::uint8_t *labels, int width, int y, std::vector<Run> &runs)
{
    std::uint8_t prev = 0;
    int start = 0;
    for (int x = 0; x < width; ++x) {
        const std::uint8_t c = labels[x];
        if (c != prev) {
            if (prev)
                runs.push_back({y, start, x - 1, prev, 0});
            prev = c;
            start = x;
        }
    }
    if (prev)
        runs.push_back({y, start, width - 1, prev, 0});
}

// How a pixel's channels reach the table: unchanged, or divided by its
// tile's brightness gain (BrightnessModel). tile(x) is called at x = 0 and
// at every multiple of the tile width (kTileWidth == BrightnessModel::kTileWidth).
struct Plain
{
    static constexpr bool kFolded = false;
    void row(int) {}
    void tile(int) {}
    std::uint8_t s(std::uint8_t v) const { return v; } // B, G, R, Y
    std::uint8_t c(std::uint8_t v) const { return v; } // U, V (about 128)
};

struct Scaled
{
    static constexpr bool kFolded = false;
    const BrightnessModel::Tiles &g;
    const std::uint16_t *levels = nullptr;
    const std::uint8_t *sc = nullptr, *ce = nullptr;
    void row(int y) { levels = g.level.data() + std::size_t(y / BrightnessModel::kTileHeight) * std::size_t(g.cols); }
    void tile(int x)
    {
        const std::uint16_t l = levels[x / BrightnessModel::kTileWidth];
        sc = g.scale[l].data();
        ce = g.centred[l].data();
    }
    std::uint8_t s(std::uint8_t v) const { return sc[v]; }
    std::uint8_t c(std::uint8_t v) const { return ce[v]; }
};

// Scaled with the gain folded into the coarse table (GainFoldedLut): one
// look-up of the raw pixel decides unless its folded cell is mixed, and only
// then is the pixel normalised as in Scaled.
struct Folded
{
    static constexpr bool kFolded = true;
    const BrightnessModel::Tiles &g;
    const GainFoldedLut &f;
    const std::uint16_t *levels = nullptr;
    const std::uint8_t *sc = nullptr, *ce = nullptr, *fc = nullptr;
    void row(int y) { levels = g.level.data() + std::size_t(y / BrightnessModel::kTileHeight) * std::size_t(g.cols); }
    void tile(int x)
    {
        const std::uint16_t l = levels[x / BrightnessModel::kTileWidth];
        sc = g.scale[l].data();
        ce = g.centred[l].data();
        fc = f.coarse(l);
    }
    std::uint8_t s(std::uint8_t v) const { return sc[v]; }
    std::uint8_t c(std::uint8_t v) const { return ce[v]; }
};

static_assert(ColorSegmenter::kTileWidth == LatticeProbe::kTileWidth
                  && GainProbeBits::kWords == LatticeProbe::kBitWords,
              "the vector probe's tiles and bit tables are the segmenter's");
static_assert(ColorSegmenter::kTileWidth == BrightnessModel::kTileWidth
                  && ColorSegmenter::kTileHeight == BrightnessModel::kTileHeight,
              "the gain is constant over a segmenter tile");

// Class of one pixel: the coarse cell decides unless it is mixed.
template <class M>
inline std::uint8_t bgrClass(const std::uint8_t *p, const M &m, const std::uint8_t *coarse, const std::uint8_t *table)
{
    if constexpr (M::kFolded) {
        const std::uint8_t f = m.fc[ColorLut::coarseIndex(p[0], p[1], p[2])];
        if (f != ColorLut::kMixedCell)
            return f;
    }
    const std::uint32_t b = m.s(p[0]), g = m.s(p[1]), r = m.s(p[2]);
    const std::uint8_t c = coarse[ColorLut::coarseIndex(b, g, r)];
    return c == ColorLut::kMixedCell ? table[(b << 16) | (g << 8) | r] : c;
}

// The same from one 32-bit load of the pixel's bytes (B, G, R and the next
// pixel's B, which is ignored): the probe's cheaper form. Plain and Folded
// read their first table at the raw pixel; Scaled normalises first.
template <class M>
inline std::uint8_t bgrClassWord(const std::uint8_t *p, const M &m, const std::uint8_t *coarse, const std::uint8_t *table)
{
    if constexpr (std::is_same_v<M, Scaled>) {
        return bgrClass(p, m, coarse, table);
    } else {
        std::uint32_t v;
        std::memcpy(&v, p, sizeof v);
        const std::uint32_t i = ((v << 7) & 0x7c00u) | ((v >> 6) & 0x3e0u) | ((v >> 19) & 0x1fu); // coarseIndex(b, g, r)
        std::uint8_t c;
        if constexpr (M::kFolded)
            c = m.fc[i];
        else
            c = coarse[i];
        return c == ColorLut::kMixedCell ? bgrClass(p, m, coarse, table) : c;
    }
}

template <class M>
inline std::uint8_t yuyvClass(std::uint8_t y8, std::uint8_t u8, std::uint8_t v8, const M &m,
                              const std::uint8_t *coarse, const std::uint8_t *table)
{
    if constexpr (M::kFolded) {
        const std::uint8_t f = m.fc[ColorLut::coarseIndex(y8, u8, v8)];
        if (f != ColorLut::kMixedCell)
            return f;
    }
    const std::uint32_t y = m.s(y8), u = m.c(u8), v = m.c(v8);
    const std::uint8_t c = coarse[ColorLut::coarseIndex(y, u, v)];
    return c == ColorLut::kMixedCell ? table[(y << 16) | (u << 8) | v] : c;
}

void checkGain(const cv::Mat &image, const BrightnessModel::Tiles *gain)
{
    if (gain && !gain->empty()
        && (gain->cols != (image.cols + BrightnessModel::kTileWidth - 1) / BrightnessModel::kTileWidth
            || gain->rows != (image.rows + BrightnessModel::kTileHeight - 1) / BrightnessModel::kTileHeight))
        throw std::invalid_argument("ColorSegmenter: brightness tiles are for another image size");
}

// The folded tables are usable only with the tiles they were built from and for this format.
bool usable(const GainFoldedLut *folded, ImageFormat format, const BrightnessModel::Tiles &gain)
{
    if (!folded || folded->empty())
        return false;
    if (folded->format() != format || folded->levels() != int(gain.scale.size()))
        throw std::invalid_argument("ColorSegmenter: folded gain tables are for another format or other tiles");
    return true;
}

// Runs of the pixels [x0, x1) of row y.
template <class M>
inline void encodeSpan(const std::uint8_t *p, int y, int x0, int x1, ImageFormat format, M &m,
                       const std::uint8_t *coarse, const std::uint8_t *table, std::vector<Run> &runs)
{
    std::uint8_t prev = 0;
    int start = x0;
    if (format == ImageFormat::Bgr) {
        for (int x = x0; x < x1; ++x) {
            if (x == x0 || !(x % BrightnessModel::kTileWidth))
                m.tile(x);
            const std::uint8_t c = bgrClass(p + 3 * x, m, coarse, table);
            if (c != prev) {
                if (prev)
                    runs.push_back({y, start, x - 1, prev, 0});
                prev = c;
                start = x;
            }
        }
    } else {
        for (int x = x0; x < x1; x += 2) { // spans start on a pair
            if (x == x0 || !(x % BrightnessModel::kTileWidth))
                m.tile(x);
            const std::uint8_t *q = p + 2 * x;
            const std::uint8_t c0 = yuyvClass(q[0], q[1], q[3], m, coarse, table);
            const std::uint8_t c1 = yuyvClass(q[2], q[1], q[3], m, coarse, table);
            if (c0 != prev) {
                if (prev)
                    runs.push_back({y, start, x - 1, prev, 0});
                prev = c0;
                start = x;
            }
            if (c1 != prev) {
                if (prev)
                    runs.push_back({y, start, x, prev, 0});
                prev = c1;
                start = x + 1;
            }
        }
    }
    if (prev)
        runs.push_back({y, start, x1 - 1, prev, 0});
}

template <class M>
void encodeDense(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out, M m)
{
    const std::uint8_t *table = lut.table(format);
    const std::uint8_t *coarse = lut.coarse(format);
    out.reset(image.cols, image.rows);
    for (int y = 0; y < image.rows; ++y) {
        out.rowBegin[std::size_t(y)] = static_cast<int>(out.runs.size());
        m.row(y);
        encodeSpan(image.ptr<std::uint8_t>(y), y, 0, image.cols, format, m, coarse, table, out.runs);
    }
    out.rowBegin[std::size_t(image.rows)] = static_cast<int>(out.runs.size());
}

// The probe bits are usable with the tiles they were built from and for this format.
bool usable(const GainProbeBits *bits, ImageFormat format, const BrightnessModel::Tiles &gain)
{
    if (!bits || bits->empty())
        return false;
    if (bits->format() != format || bits->levels() != int(gain.scale.size()))
        throw std::invalid_argument("ColorSegmenter: gain probe bits are for another format or other tiles");
    return true;
}

// m classifies the lattice and the borders, full the marked tiles at full
// resolution; with the gain, gainBits (may be null) are the vector probe's tables.
template <class M, class F>
int encodeSparseWith(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out, M m, F full,
                     const GainProbeBits *gainBits = nullptr)
{
    constexpr int kTw = ColorSegmenter::kTileWidth, kTh = ColorSegmenter::kTileHeight;
    const std::uint8_t *table = lut.table(format);
    const std::uint8_t *coarse = lut.coarse(format);
    const int w = image.cols, h = image.rows;
    const int tw = (w + kTw - 1) / kTw, th = (h + kTh - 1) / kTh;
    // Pass 1: the 2-pixel lattice (in YUYV the first pixel of every second pair is on it).
    thread_local std::vector<std::uint8_t> hit, mark, maybe;
    hit.assign(std::size_t(tw) * std::size_t(th), 0);
    // BGR with a bit table for every tile (no gain: the coarse table's bits; a
    // gain: GainProbeBits): the vector probe rules out most tiles, the loop
    // below looks only at the rest.
    constexpr bool kPlain = std::is_same_v<M, Plain>;
    const bool vector = format == ImageFormat::Bgr && (kPlain || gainBits) && LatticeProbe::vectorised();
    const int fullTiles = w / kTw;
    maybe.assign(std::size_t(tw), 1);
    for (int y = 0; y < h; y += 2) {
        const std::uint8_t *p = image.ptr<std::uint8_t>(y);
        std::uint8_t *row = hit.data() + std::size_t(y / kTh) * std::size_t(tw);
        m.row(y);
        if (vector) {
            if constexpr (kPlain)
                LatticeProbe::maybeBgr(p, fullTiles, lut.coarseBits(format), nullptr, maybe.data());
            else
                LatticeProbe::maybeBgr(p, fullTiles, gainBits->bits(), m.levels, maybe.data());
        }
        // Per tile: its gain once, then its lattice pixels OR-ed (no branch per pixel).
        // A tile hit on an earlier row is not looked at again.
        for (int tx = 0; tx < tw; ++tx) {
            if (row[tx] || !maybe[std::size_t(tx)])
                continue;
            const int x0 = tx * kTw, x1 = std::min(w, x0 + kTw);
            m.tile(x0);
            std::uint8_t any = 0;
            if (format == ImageFormat::Bgr) {
                const int xw = std::min(x1, w - 1); // the 32-bit load stays inside the row
                int x = x0;
                for (; x < xw; x += 2)
                    any |= bgrClassWord(p + 3 * x, m, coarse, table);
                for (; x < x1; x += 2)
                    any |= bgrClass(p + 3 * x, m, coarse, table);
            } else {
                for (int x = x0; x < x1; x += 2) {
                    const std::uint8_t *q = p + 2 * x;
                    any |= yuyvClass(q[0], q[1], q[3], m, coarse, table);
                }
            }
            row[tx] |= std::uint8_t(any != 0);
        }
    }
    // The hit tiles, grown across tile borders that a coloured pixel touches:
    // a region (4-connected, RegionFinder) with a pixel in a marked tile
    // then has every pixel in a marked tile, since it can only leave one
    // through a coloured border pixel. Only the borders are looked at here.
    mark = hit;
    thread_local std::vector<int> queue;
    queue.clear();
    for (std::size_t i = 0; i < mark.size(); ++i)
        if (mark[i])
            queue.push_back(int(i));
    auto colouredAt = [&](const std::uint8_t *p, int x) {
        if (format == ImageFormat::Bgr)
            return bgrClass(p + 3 * x, m, coarse, table) != 0;
        const std::uint8_t *q = p + 2 * (x & ~1); // the pair's Y0 U Y1 V
        return yuyvClass(q[(x & 1) ? 2 : 0], q[1], q[3], m, coarse, table) != 0;
    };
    auto grow = [&](int tx, int ty) {
        const std::size_t k = std::size_t(ty) * std::size_t(tw) + std::size_t(tx);
        if (!mark[k]) {
            mark[k] = 1;
            queue.push_back(int(k));
        }
    };
    while (!queue.empty()) {
        const int k = queue.back();
        queue.pop_back();
        const int tx = k % tw, ty = k / tw;
        const int x0 = tx * kTw, x1 = std::min(w, x0 + kTw), y0 = ty * kTh, y1 = std::min(h, y0 + kTh);
        auto open = [&](int i, int j) { return !mark[std::size_t(j) * std::size_t(tw) + std::size_t(i)]; };
        const bool up = ty > 0 && open(tx, ty - 1), down = ty + 1 < th && open(tx, ty + 1);
        const bool left = tx > 0 && open(tx - 1, ty), right = tx + 1 < tw && open(tx + 1, ty);
        bool toLeft = false, toRight = false;
        for (int y = y0; y < y1; ++y) {
            const bool edgeRow = (up && y == y0) || (down && y == y1 - 1);
            if (!edgeRow && !left && !right)
                continue;
            const std::uint8_t *p = image.ptr<std::uint8_t>(y);
            m.row(y);
            m.tile(x0);
            if (edgeRow) {
                bool any = false;
                for (int x = x0; x < x1 && !any; ++x)
                    any = colouredAt(p, x);
                if (any)
                    grow(tx, y == y0 && up ? ty - 1 : ty + 1);
                if (up && down && y0 == y1 - 1 && any) // a one-row tile: both neighbours
                    grow(tx, ty + 1);
            }
            toLeft = toLeft || (left && colouredAt(p, x0));
            toRight = toRight || (right && colouredAt(p, x1 - 1));
        }
        if (toLeft)
            grow(tx - 1, ty);
        if (toRight)
            grow(tx + 1, ty);
    }
    int tiles = 0;
    for (std::uint8_t v : mark)
        tiles += v;

    // Pass 2: full resolution over each row's spans of marked tiles.
    out.reset(w, h);
    for (int y = 0; y < h; ++y) {
        out.rowBegin[std::size_t(y)] = static_cast<int>(out.runs.size());
        const std::uint8_t *mk = mark.data() + std::size_t(y / kTh) * std::size_t(tw);
        const std::uint8_t *p = image.ptr<std::uint8_t>(y);
        full.row(y);
        for (int tx = 0; tx < tw;) {
            if (!mk[tx]) {
                ++tx;
                continue;
            }
            int tx1 = tx;
            while (tx1 + 1 < tw && mk[tx1 + 1])
                ++tx1;
            encodeSpan(p, y, tx * kTw, std::min(w, (tx1 + 1) * kTw), format, full, coarse, table, out.runs);
            tx = tx1 + 1;
        }
    }
    out.rowBegin[std::size_t(h)] = static_cast<int>(out.runs.size());
    return tiles;
}

template <class M>
void labelsWith(const cv::Mat &image, ImageFormat format, const ColorLut &lut, cv::Mat &out, M m)
{
    const std::uint8_t *table = lut.table(format);
    const std::uint8_t *coarse = lut.coarse(format);
    out.create(image.rows, image.cols, CV_8U);
    for (int y = 0; y < image.rows; ++y) {
        const std::uint8_t *p = image.ptr<std::uint8_t>(y);
        std::uint8_t *o = out.ptr<std::uint8_t>(y);
        m.row(y);
        if (format == ImageFormat::Bgr) {
            for (int x = 0; x < image.cols; ++x) {
                if (!(x % BrightnessModel::kTileWidth))
                    m.tile(x);
                o[x] = bgrClass(p + 3 * x, m, coarse, table);
            }
        } else {
            for (int x = 0; x < image.cols; x += 2) {
                if (!(x % BrightnessModel::kTileWidth))
                    m.tile(x);
                const std::uint8_t *q = p + 2 * x;
                o[x] = yuyvClass(q[0], q[1], q[3], m, coarse, table);
                o[x + 1] = yuyvClass(q[2], q[1], q[3], m, coarse, table);
            }
        }
    }
}

} // namespace

void ColorSegmenter::encode(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out,
                            const Gain *gain, const GainFoldedLut *folded)
{
    checkInput(image, format);
    checkGain(image, gain);
    if (gain && !gain->empty() && usable(folded, format, *gain))
        encodeDense(image, format, lut, out, Folded{*gain, *folded});
    else if (gain && !gain->empty())
        encodeDense(image, format, lut, out, Scaled{*gain});
    else
        encodeDense(image, format, lut, out, Plain{});
}

int ColorSegmenter::encodeSparse(const cv::Mat &image, ImageFormat format, const ColorLut &lut, RunLengthImage &out,
                                 const Gain *gain, const GainFoldedLut *folded, const GainProbeBits *probeBits)
{
    checkInput(image, format);
    checkGain(image, gain);
    const GainProbeBits *bits = gain && !gain->empty() && usable(probeBits, format, *gain) ? probeBits : nullptr;
    if (gain && !gain->empty() && usable(folded, format, *gain))
        return encodeSparseWith(image, format, lut, out, Folded{*gain, *folded}, Scaled{*gain}, bits);
    if (gain && !gain->empty())
        return encodeSparseWith(image, format, lut, out, Scaled{*gain}, Scaled{*gain}, bits);
    return encodeSparseWith(image, format, lut, out, Plain{}, Plain{});
}

void ColorSegmenter::labels(const cv::Mat &image, ImageFormat format, const ColorLut &lut, cv::Mat &out,
                            const Gain *gain)
{
    checkInput(image, format);
    checkGain(image, gain);
    if (gain && !gain->empty())
        labelsWith(image, format, lut, out, Scaled{*gain});
    else
        labelsWith(image, format, lut, out, Plain{});
}

void ColorSegmenter::encodeLabels(const cv::Mat &labels, RunLengthImage &out)
{
    if (labels.type() != CV_8U)
        throw std::invalid_argument("ColorSegmenter: labels must be CV_8U");
    out.reset(labels.cols, labels.rows);
    for (int y = 0; y < labels.rows; ++y) {
        out.rowBegin[std::size_t(y)] = static_cast<int>(out.runs.size());
        flushRow(labels.ptr<std::uint8_t>(y), labels.cols, y, out.runs);
    }
    out.rowBegin[std::size_t(labels.rows)] = static_cast<int>(out.runs.size());
}

void ColorSegmenter::open(cv::Mat &labels, int classCount)
{
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
    cv::Mat result = cv::Mat::zeros(labels.size(), CV_8U), mask;
    for (int k = 1; k <= classCount; ++k) {
        cv::compare(labels, cv::Scalar(k), mask, cv::CMP_EQ);
        if (cv::countNonZero(mask) == 0)
            continue;
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
        result.setTo(cv::Scalar(k), mask);
    }
    labels = result;
}

} // namespace ssl::vision
