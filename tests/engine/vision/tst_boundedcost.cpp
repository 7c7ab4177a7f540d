// Bounded work per frame (issue 17): sparse segmentation gives the regions
// dense segmentation gives (on rendered frames, hard realism, shipped
// thresholds whose green class fires on the carpet's texture), and a frame
// sprinkled with hundreds of marker-sized dots is capped, with the drop counted.
#include "../../common/HardThesisCamera.h"
#include "../../common/SameRuns.h"
#include "vision/BrightnessModel.h"
#include "vision/ColorSegmenter.h"
#include "vision/GainFoldedLut.h"
#include "vision/RegionFinder.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionPipeline.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <random>

namespace {
// The frame packed as a YUYV camera sends it (OpenCV's BGR → YUV, chroma
// averaged over each pixel pair).
cv::Mat toYuyv(const cv::Mat &img)
{
    cv::Mat yuv, yuyv;
    cv::cvtColor(img, yuv, cv::COLOR_BGR2YUV);
    yuyv.create(img.rows, img.cols, CV_8UC2);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; x += 2) {
            const cv::Vec3b p0 = yuv.at<cv::Vec3b>(y, x), p1 = yuv.at<cv::Vec3b>(y, x + 1);
            std::uint8_t *q = yuyv.ptr<std::uint8_t>(y) + 2 * x;
            q[0] = p0[0], q[1] = std::uint8_t((p0[1] + p1[1]) / 2), q[2] = p1[0], q[3] = std::uint8_t((p0[2] + p1[2]) / 2);
        }
    return yuyv;
}
} // namespace

using namespace ssl;
using namespace ssl::vision;

namespace {

// The label image of a run-length image (class index + 1, 0 = none).
cv::Mat labelsOf(const RunLengthImage &r)
{
    cv::Mat out = cv::Mat::zeros(r.height, r.width, CV_8U);
    for (const Run &run : r.runs)
        for (int x = run.x0; x <= run.x1; ++x)
            out.at<std::uint8_t>(run.y, x) = std::uint8_t(run.label);
    return out;
}

using ssl::testing::sameRuns;

// A strong brightness model: gains from about 0.3 (a dark corner) to 1.1 over 780 × 580.
BrightnessModel strongVignetting()
{
    return BrightnessModel::fromCoefficients({{1.0, 0.2, 0.1, -0.25, 0.0, -0.15, 0.0, 0.0, 0.0, 0.0}}, 780, 580);
}

} // namespace

class TstBoundedCost : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void sparseGivesTheDenseRegions()
    {
        testing::HardThesisCamera hard(71, 2, 72);
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        const ColorLut lut(t);
        int compared = 0;
        for (int f = 0; f < 4; ++f) {
            const cv::Mat img = hard.next(std::uint64_t(f)).image;
            RunLengthImage dense, sparse;
            ColorSegmenter::encode(img, ImageFormat::Bgr, lut, dense);
            const int tiles = ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, sparse);
            QVERIFY(tiles > 0 && tiles <= ColorSegmenter::tileCount(img));
            const auto a = RegionFinder::find(dense, t), b = RegionFinder::find(sparse, t);
            // Every region of 4+ pixels that lies inside the image is found with the same area and centroid.
            std::vector<Blob> big;
            for (const Blob &x : a)
                if (x.area_px >= 4)
                    big.push_back(x);
            for (const Blob &x : big) {
                bool same = false;
                for (const Blob &y : b)
                    same = same || (y.classIndex == x.classIndex && y.area_px == x.area_px
                                    && (y.centroid - x.centroid).norm() < 1e-9);
                QVERIFY2(same, qPrintable(QStringLiteral("class %1 area %2 at %3,%4")
                                              .arg(x.classIndex)
                                              .arg(x.area_px)
                                              .arg(x.centroid.x())
                                              .arg(x.centroid.y())));
                ++compared;
            }
            // YUYV too.
            const cv::Mat yuyv = toYuyv(img);
            ColorSegmenter::encode(yuyv, ImageFormat::Yuyv, lut, dense);
            ColorSegmenter::encodeSparse(yuyv, ImageFormat::Yuyv, lut, sparse);
            const auto ya = RegionFinder::find(dense, t), yb = RegionFinder::find(sparse, t);
            for (const Blob &x : ya) {
                if (x.area_px < 4)
                    continue;
                bool same = false;
                for (const Blob &y : yb)
                    same = same || (y.classIndex == x.classIndex && y.area_px == x.area_px);
                QVERIFY(same);
            }
        }
        QVERIFY(compared > 100);
    }

    // GainFoldedLut (the gain folded into the coarse table) gives exactly the
    // classes of normalise-then-classify: checked against OpenCV's own
    // conversion of the normalised frame and the class boxes, pixel by pixel,
    // and as identical runs to the unfolded dense and sparse passes (BGR, YUYV).
    void foldedGainGivesTheNormalisedClasses()
    {
        testing::HardThesisCamera hard(73, 3, 74);
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        const ColorLut lut(t);
        const BrightnessModel model = strongVignetting();
        const auto [gLo, gHi] = model.range();
        QVERIFY(gLo < 0.4 && gHi > 1.05); // the model spans dark corners and a brighter centre
        const BrightnessModel::Tiles tiles = model.tiles(780, 580);
        QVERIFY(tiles.scale.size() > 40); // many gain levels
        GainFoldedLut folded, foldedYuyv;
        folded.build(lut, ImageFormat::Bgr, tiles);
        foldedYuyv.build(lut, ImageFormat::Yuyv, tiles);
        QCOMPARE(folded.levels(), int(tiles.scale.size()));

        long decided = 0, pixels = 0, coloured = 0;
        for (int f = 0; f < 3; ++f) {
            const cv::Mat img = hard.next(std::uint64_t(f)).image;
            // Reference: normalise every pixel, OpenCV's BGR→YCrCb, the class boxes (first class wins).
            cv::Mat normalised, ycrcb;
            BrightnessModel::normaliseBgr(img, normalised, tiles);
            cv::cvtColor(normalised, ycrcb, cv::COLOR_BGR2YCrCb);
            RunLengthImage runs;
            ColorSegmenter::encode(img, ImageFormat::Bgr, lut, runs, &tiles, &folded);
            const cv::Mat got = labelsOf(runs);
            for (int y = 0; y < img.rows; ++y)
                for (int x = 0; x < img.cols; ++x) {
                    const cv::Vec3b c = ycrcb.at<cv::Vec3b>(y, x);
                    std::uint8_t want = 0;
                    for (std::size_t k = 0; k < t.classes.size() && !want; ++k) {
                        const ColorClass &cl = t.classes[k];
                        bool in = true;
                        for (int ch = 0; ch < 3; ++ch)
                            in = in && c[ch] >= cl.low[std::size_t(ch)] && c[ch] <= cl.high[std::size_t(ch)];
                        if (in)
                            want = std::uint8_t(k + 1);
                    }
                    if (got.at<std::uint8_t>(y, x) != want)
                        QFAIL(qPrintable(QStringLiteral("pixel %1,%2: class %3, expected %4")
                                             .arg(x)
                                             .arg(y)
                                             .arg(got.at<std::uint8_t>(y, x))
                                             .arg(want)));
                    coloured += want != 0;
                    // How many pixels the folded table decides alone (the point of it).
                    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
                    const std::uint16_t level = tiles.level[std::size_t(y / BrightnessModel::kTileHeight) * std::size_t(tiles.cols)
                                                            + std::size_t(x / BrightnessModel::kTileWidth)];
                    decided += folded.coarse(level)[ColorLut::coarseIndex(p[0], p[1], p[2])] != ColorLut::kMixedCell;
                    ++pixels;
                }
            // The same runs as the unfolded passes, dense and sparse.
            RunLengthImage plain, sparseFolded, sparsePlain;
            ColorSegmenter::encode(img, ImageFormat::Bgr, lut, plain, &tiles);
            QVERIFY(sameRuns(runs, plain));
            ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, sparseFolded, &tiles, &folded);
            ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, sparsePlain, &tiles);
            QVERIFY(sameRuns(sparseFolded, sparsePlain));
            // YUYV: OpenCV's packing of the frame.
            const cv::Mat yuyv = toYuyv(img);
            ColorSegmenter::encode(yuyv, ImageFormat::Yuyv, lut, runs, &tiles, &foldedYuyv);
            ColorSegmenter::encode(yuyv, ImageFormat::Yuyv, lut, plain, &tiles);
            QVERIFY(sameRuns(runs, plain));
            ColorSegmenter::encodeSparse(yuyv, ImageFormat::Yuyv, lut, sparseFolded, &tiles, &foldedYuyv);
            ColorSegmenter::encodeSparse(yuyv, ImageFormat::Yuyv, lut, sparsePlain, &tiles);
            QVERIFY(sameRuns(sparseFolded, sparsePlain));
        }
        QVERIFY(coloured > 1000); // the frames have markers (and carpet texture in the green class)
        QVERIFY2(double(decided) > 0.8 * double(pixels), qPrintable(QStringLiteral("%1 of %2").arg(decided).arg(pixels)));
        // Tables for the other format or other tiles are refused, not misread.
        RunLengthImage r;
        const cv::Mat img = hard.next(9).image;
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::encode(img, ImageFormat::Bgr, lut, r, &tiles, &foldedYuyv),
                                 std::invalid_argument);
        const BrightnessModel::Tiles other = BrightnessModel::fromCoefficients({{1.0, 0.05}}, 780, 580).tiles(780, 580);
        QVERIFY(other.scale.size() != tiles.scale.size());
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, r, &other, &folded),
                                 std::invalid_argument);
    }

    // A region reaching far beyond the tiles its lattice pixels mark is still
    // encoded whole: one marker-green 2 × 2 block (one lattice pixel) with a
    // one-pixel line on an odd row and then an odd column (no lattice pixel)
    // across many tiles.
    void sparseFollowsARegionAcrossTiles()
    {
        testing::HardThesisCamera plain(sim::CameraRealism{}, 0);
        cv::Mat img = plain.empty(0).image.clone();
        const Bgr g = nominalBgr(RobotPatternColor::Green);
        const cv::Vec3b green(g.b, g.g, g.r);
        for (int y = 101; y <= 102; ++y)
            for (int x = 101; x <= 102; ++x)
                img.at<cv::Vec3b>(y, x) = green; // (102, 102) is on the lattice
        for (int x = 103; x <= 403; ++x)
            img.at<cv::Vec3b>(101, x) = green; // 301 px on an odd row
        for (int y = 102; y <= 301; ++y)
            img.at<cv::Vec3b>(y, 403) = green; // 200 px on an odd column
        const int area = 4 + 301 + 200;
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        const ColorLut lut(t);
        RunLengthImage dense, sparse;
        ColorSegmenter::encode(img, ImageFormat::Bgr, lut, dense);
        const int tiles = ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, sparse);
        // The line's tiles (19 along the row, 25 down the column) and little else.
        QVERIFY2(tiles >= 19 + 25 && tiles < ColorSegmenter::tileCount(img) / 10, qPrintable(QString::number(tiles)));
        const int k = t.indexOf(classnames::green());
        auto shape = [&](const std::vector<Blob> &blobs) {
            for (const Blob &b : blobs)
                if (b.classIndex == k && b.left == 101 && b.top == 101)
                    return b;
            return Blob{};
        };
        const Blob a = shape(RegionFinder::find(dense, t)), b = shape(RegionFinder::find(sparse, t));
        QCOMPARE(a.area_px, area);
        QCOMPARE(b.area_px, area);
        QCOMPARE(b.right, 403);
        QCOMPARE(b.bottom, 301);
    }

    // The pipeline trusts the 16-pixel footprint grid (bilinear) without the
    // exact footprint for blobs 10 % inside the area window: the grid must be
    // far closer than that to the exact footprint everywhere on the image.
    void footprintGridIsCloseToExact()
    {
        const FieldGeometry field = FieldGeometry::divisionB();
        for (const cv::Size size : {cv::Size(780, 580), cv::Size(1280, 1024)}) {
            const sim::CameraRig rig = testing::HardThesisCamera::thesisRig(field, size.width, size.height);
            for (int cam = 0; cam < 2; ++cam) {
                const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(cam, rig.camera(cam));
                constexpr int kStep = 16;
                double worst = 0.0;
                for (const double h : {0.15, 0.0215}) // robot top, ball centre
                    for (int y = 3; y < size.height - kStep; y += 7)
                        for (int x = 5; x < size.width - kStep; x += 7) {
                            const int i = x / kStep, j = y / kStep;
                            const double fx = double(x - i * kStep) / kStep, fy = double(y - j * kStep) / kStep;
                            auto node = [&](int a, int b) {
                                return calib.pixelFootprint_m2(Eigen::Vector2d(a * kStep, b * kStep), h);
                            };
                            const double v00 = node(i, j), v10 = node(i + 1, j), v01 = node(i, j + 1),
                                         v11 = node(i + 1, j + 1);
                            if (!(v00 > 0 && v10 > 0 && v01 > 0 && v11 > 0))
                                continue;
                            const double grid = (v00 * (1 - fx) + v10 * fx) * (1 - fy) + (v01 * (1 - fx) + v11 * fx) * fy;
                            const double exact = calib.pixelFootprint_m2(Eigen::Vector2d(x, y), h);
                            worst = std::max(worst, std::abs(grid / exact - 1.0));
                        }
                QVERIFY2(worst < 0.02, qPrintable(QStringLiteral("%1x%2 camera %3: %4")
                                                      .arg(size.width)
                                                      .arg(size.height)
                                                      .arg(cam)
                                                      .arg(worst)));
            }
        }
    }

    void noiseIsCappedAndCounted()
    {
        testing::HardThesisCamera plain(sim::CameraRealism{}, 0);
        const CameraCalibration calib = plain.calibration();
        cv::Mat img = plain.empty(0).image.clone();
        // 600 marker-green dots of about a marker's size (r 2 px ≈ 20 mm here), 8 px apart or more.
        const Bgr g = nominalBgr(RobotPatternColor::Green);
        std::mt19937 rng(5);
        std::uniform_int_distribution<int> ux(20, 759), uy(20, 559);
        std::vector<cv::Point> dots;
        while (dots.size() < 600) {
            const cv::Point p(ux(rng), uy(rng));
            bool clear = true;
            for (const cv::Point &q : dots)
                clear = clear && std::abs(p.x - q.x) + std::abs(p.y - q.y) >= 8;
            if (clear)
                dots.push_back(p);
        }
        for (const cv::Point &p : dots)
            cv::circle(img, p, 2, cv::Scalar(g.b, g.g, g.r), cv::FILLED);
        const ColorThresholds t = *ThresholdsFile::load(ThresholdsFile::defaultPath()).thresholds;
        VisionConfig config;
        config.maxCandidatesPerClass = 100;
        VisionPipeline p(0, t, calib, config);
        const VisionResult r = p.process(img, ImageFormat::Bgr, 0, 0.0);
        int green = 0;
        for (const Blob &b : r.blobs)
            green += b.classIndex == t.indexOf(classnames::green());
        QCOMPARE(green, int(dots.size())); // each dot is one region
        QCOMPARE(r.work.blobs, int(r.blobs.size()));
        // At most the cap reaches identification; the rest are counted, nothing disappears.
        QVERIFY(r.work.candidates <= 100);
        QVERIFY(r.work.droppedByCap >= int(dots.size()) - 100 - r.work.rejectedByArea);
        QCOMPARE(r.work.candidates + r.work.droppedByCap + r.work.rejectedByArea, green);
        QVERIFY(r.detections.robots.empty());
    }
};

QTEST_APPLESS_MAIN(TstBoundedCost)
#include "tst_boundedcost.moc"
