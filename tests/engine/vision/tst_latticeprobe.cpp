// The sparse probe's vector path (LatticeProbe, issue 17) answers exactly as
// the portable loop and as a plain reading of its contract: a tile "may" be
// coloured when one of its lattice pixels (every second from the tile's
// first) falls in a coarse cell whose bit is set. And the segmenter gives the
// same runs and tiles with the vector path as without it, on hard frames,
// with and without a brightness gain folded in.
#include "../../common/HardThesisCamera.h"
#include "../../common/SameRuns.h"
#include "vision/BrightnessModel.h"
#include "vision/ColorLut.h"
#include "vision/ColorSegmenter.h"
#include "vision/GainFoldedLut.h"
#include "vision/GainProbeBits.h"
#include "vision/LatticeProbe.h"
#include "vision/RegionFinder.h"
#include "vision/ThresholdsFile.h"

#include <QtTest>

#include <random>

using namespace ssl;
using namespace ssl::vision;

namespace {

constexpr int kTile = LatticeProbe::kTileWidth;
constexpr int kWords = LatticeProbe::kBitWords;

// The contract, read directly: cell (b/8, g/8, r/8), bit cell % 32 of word cell / 32.
std::vector<std::uint8_t> expectedMaybe(const std::vector<std::uint8_t> &row, int tiles, const std::vector<std::uint32_t> &bits,
                                        const std::vector<std::uint16_t> *levels)
{
    std::vector<std::uint8_t> out(std::size_t(tiles), 0);
    for (int t = 0; t < tiles; ++t) {
        const std::size_t base = levels ? std::size_t((*levels)[std::size_t(t)]) * kWords : 0;
        for (int x = t * kTile; x < (t + 1) * kTile; x += 2) {
            const int b = row[std::size_t(3 * x)], g = row[std::size_t(3 * x + 1)], r = row[std::size_t(3 * x + 2)];
            const int cell = (b / 8) * 1024 + (g / 8) * 32 + r / 8;
            if (bits[base + std::size_t(cell / 32)] & (1u << (cell % 32)))
                out[std::size_t(t)] = 1;
        }
    }
    return out;
}

using ssl::testing::sameRuns;

// Both paths of the probe on one row, against the contract.
void checkRow(const std::vector<std::uint8_t> &row, int tiles, const std::vector<std::uint32_t> &bits,
              const std::vector<std::uint16_t> *levels, const char *what)
{
    const std::vector<std::uint8_t> want = expectedMaybe(row, tiles, bits, levels);
    std::vector<std::uint8_t> vec(std::size_t(tiles), 7), portable(std::size_t(tiles), 7);
    const std::uint16_t *lv = levels ? levels->data() : nullptr;
    LatticeProbe::maybeBgr(row.data(), tiles, bits.data(), lv, vec.data());
    LatticeProbe::maybeBgrPortable(row.data(), tiles, bits.data(), lv, portable.data());
    QVERIFY2(portable == want, what);
    QVERIFY2(vec == want, what);
}

} // namespace

class TstLatticeProbe : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // One marked colour at every pixel position of a tile in turn, on a row
    // whose other pixels are unmarked: only the 8 even positions count, and
    // only for their own tile (no byte of a neighbour is read as a pixel).
    void everyPositionOfATile()
    {
        std::vector<std::uint32_t> bits(kWords, 0u);
        const int marked = (200 / 8) * 1024 + (40 / 8) * 32 + 90 / 8; // B 200, G 40, R 90
        bits[std::size_t(marked / 32)] |= 1u << (marked % 32);
        constexpr int kTiles = 5;
        for (int pos = 0; pos < kTiles * kTile; ++pos) {
            std::vector<std::uint8_t> row(std::size_t(3 * kTiles * kTile), 0);
            for (int x = 0; x < kTiles * kTile; ++x) { // an unmarked colour whose bytes mix with the marked one's
                row[std::size_t(3 * x)] = 40, row[std::size_t(3 * x + 1)] = 90, row[std::size_t(3 * x + 2)] = 200;
            }
            row[std::size_t(3 * pos)] = 200, row[std::size_t(3 * pos + 1)] = 40, row[std::size_t(3 * pos + 2)] = 90;
            const std::vector<std::uint8_t> want = expectedMaybe(row, kTiles, bits, nullptr);
            int hits = 0;
            for (std::uint8_t v : want)
                hits += v;
            QCOMPARE(hits, pos % 2 == 0 ? 1 : 0);                          // by hand: even positions only
            QCOMPARE(int(want[std::size_t(pos / kTile)]), pos % 2 == 0 ? 1 : 0); // in its own tile
            checkRow(row, kTiles, bits, nullptr, qPrintable(QString::number(pos)));
        }
    }

    // Random rows, random bit tables, one table per tile (gain levels).
    void randomRowsAndLevels()
    {
        std::mt19937 rng(17);
        std::uniform_int_distribution<int> byte(0, 255);
        constexpr int kLevels = 6, kTiles = 49;
        std::vector<std::uint32_t> bits(std::size_t(kLevels) * kWords);
        for (int trial = 0; trial < 200; ++trial) {
            const double density = trial % 2 ? 0.002 : 0.05; // mostly carpet, or busy
            std::bernoulli_distribution on(density);
            for (auto &w : bits) {
                w = 0;
                for (int k = 0; k < 32; ++k)
                    w |= on(rng) ? 1u << k : 0u;
            }
            std::vector<std::uint8_t> row(std::size_t(3 * kTiles * kTile));
            for (auto &v : row)
                v = std::uint8_t(byte(rng));
            std::vector<std::uint16_t> levels(kTiles);
            for (auto &l : levels)
                l = std::uint16_t(rng() % kLevels);
            checkRow(row, kTiles, bits, nullptr, "one table");
            checkRow(row, kTiles, bits, &levels, "per-tile tables");
        }
    }

    // GainProbeBits (intervals dilated per axis) against a second method: the
    // cells of GainFoldedLut (each cell's normalised box checked cell by
    // cell) that are not 0, for every gain level, BGR and YUYV.
    void gainBitsAreTheFoldedCellsThatMayHaveAClass()
    {
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        const ColorLut lut(t);
        const BrightnessModel model
            = BrightnessModel::fromCoefficients({{1.0, 0.2, 0.1, -0.25, 0.0, -0.15, 0.0, 0.0, 0.0, 0.0}}, 780, 580);
        const BrightnessModel::Tiles tiles = model.tiles(780, 580);
        QVERIFY(tiles.scale.size() > 40);
        for (ImageFormat format : {ImageFormat::Bgr, ImageFormat::Yuyv}) {
            GainProbeBits bits;
            bits.build(lut, format, tiles);
            GainFoldedLut folded;
            folded.build(lut, format, tiles);
            QCOMPARE(bits.levels(), folded.levels());
            long set = 0;
            for (int l = 0; l < bits.levels(); ++l) {
                const std::vector<std::uint32_t> want = ColorLut::bitsOf(folded.coarse(l));
                QVERIFY2(std::equal(want.begin(), want.end(), bits.bits(l)), qPrintable(QString::number(l)));
                for (std::uint32_t w : want)
                    set += __builtin_popcount(w);
            }
            // Neither empty nor full: some cells can be coloured, not all.
            const long cells = long(bits.levels()) * (1 << 15);
            qInfo("%s: %ld of %ld cells may be coloured", format == ImageFormat::Bgr ? "BGR" : "YUYV", set, cells);
            QVERIFY(set > 0 && set < cells);
        }
        // Bits for other tiles are refused, not misread.
        GainProbeBits bgr;
        bgr.build(lut, ImageFormat::Bgr, tiles);
        const BrightnessModel::Tiles other = BrightnessModel::fromCoefficients({{1.0, 0.05}}, 780, 580).tiles(780, 580);
        RunLengthImage r;
        const cv::Mat img(580, 780, CV_8UC3, cv::Scalar(40, 120, 40));
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, r, &other, nullptr, &bgr),
                                 std::invalid_argument);
    }

    // The segmenter with and without the vector path: the same runs and
    // tiles on hard frames (shipped thresholds, whose green fires on the
    // carpet), with the gain folded in, at a width that is a multiple of the
    // tile (the last tile read to its last byte) and one that is not.
    void segmenterIsTheSameWithoutVectors()
    {
        if (!LatticeProbe::vectorised())
            qInfo("no AVX2 here: both runs take the portable path");
        testing::HardThesisCamera hard(71, 2, 72);
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        const ColorLut lut(t);
        const BrightnessModel model
            = BrightnessModel::fromCoefficients({{1.0, 0.2, 0.1, -0.25, 0.0, -0.15, 0.0, 0.0, 0.0, 0.0}}, 780, 580);
        const BrightnessModel::Tiles tiles = model.tiles(780, 580);
        GainProbeBits bits;
        bits.build(lut, ImageFormat::Bgr, tiles);
        GainFoldedLut folded;
        folded.build(lut, ImageFormat::Bgr, tiles);
        long runs = 0;
        for (int f = 0; f < 3; ++f) {
            const cv::Mat full = hard.next(std::uint64_t(f)).image;
            for (const cv::Mat &img : {full, cv::Mat(full(cv::Rect(0, 0, 768, 580)).clone())}) {
                const bool gainFits = img.cols == 780;
                // No gain; the gain with its probe bits; the gain folded in too.
                for (int withGain = 0; withGain <= (gainFits ? 2 : 0); ++withGain) {
                    RunLengthImage a, b, dense;
                    const BrightnessModel::Tiles *g = withGain ? &tiles : nullptr;
                    const GainFoldedLut *fl = withGain == 2 ? &folded : nullptr;
                    const GainProbeBits *pb = withGain ? &bits : nullptr;
                    const bool was = LatticeProbe::setVectorEnabled(true);
                    const int ta = ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, a, g, fl, pb);
                    LatticeProbe::setVectorEnabled(false);
                    const int tb = ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, b, g, fl, pb);
                    LatticeProbe::setVectorEnabled(was);
                    QCOMPARE(ta, tb);
                    QVERIFY(sameRuns(a, b));
                    // And the regions of 4+ pixels are those of the dense pass.
                    ColorSegmenter::encode(img, ImageFormat::Bgr, lut, dense, g);
                    int found = 0, big = 0;
                    const auto sparseBlobs = RegionFinder::find(a, t);
                    for (const Blob &x : RegionFinder::find(dense, t)) {
                        if (x.area_px < 4)
                            continue;
                        ++big;
                        for (const Blob &y : sparseBlobs)
                            if (y.classIndex == x.classIndex && y.area_px == x.area_px && y.left == x.left
                                && y.top == x.top) {
                                ++found;
                                break;
                            }
                    }
                    QCOMPARE(found, big);
                    QVERIFY(big > 10);
                    runs += long(a.runs.size());
                }
            }
        }
        QVERIFY(runs > 1000);
    }
};

QTEST_APPLESS_MAIN(TstLatticeProbe)
#include "tst_latticeprobe.moc"
