// Segmentation: the compiled table against the thesis's cvtColor + inRange,
// runs and regions of hand-made images (areas, centroids, connectivity, area
// limits), YUYV and Bayer input, and the morphological opening.
#include "vision/ColorSegmenter.h"
#include "vision/RegionFinder.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

using namespace ssl::vision;

namespace {

ColorClass makeClass(const char *name, std::array<std::uint8_t, 3> lo, std::array<std::uint8_t, 3> hi, int minArea = 1,
                     int maxArea = 1000000)
{
    ColorClass c;
    c.name = QLatin1String(name);
    c.low = lo;
    c.high = hi;
    c.minArea_px = minArea;
    c.maxArea_px = maxArea;
    return c;
}

// Two classes that overlap (the first has priority) and one elsewhere.
ColorThresholds testThresholds()
{
    ColorThresholds t;
    t.classes = {makeClass("a", {{40, 150, 0}}, {{255, 255, 120}}), makeClass("b", {{30, 0, 150}}, {{170, 115, 255}}),
                 makeClass("c", {{100, 140, 60}}, {{255, 200, 140}})};
    return t;
}

// Reference label image, the thesis's way: cvtColor to YCrCb, inRange per class.
cv::Mat referenceLabels(const cv::Mat &bgr, const ColorThresholds &t)
{
    cv::Mat ycc, mask;
    cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
    cv::Mat labels = cv::Mat::zeros(bgr.size(), CV_8U);
    for (int k = int(t.classes.size()) - 1; k >= 0; --k) { // first class last: it wins
        const ColorClass &c = t.classes[std::size_t(k)];
        cv::inRange(ycc, cv::Scalar(c.low[0], c.low[1], c.low[2]), cv::Scalar(c.high[0], c.high[1], c.high[2]), mask);
        labels.setTo(cv::Scalar(k + 1), mask);
    }
    return labels;
}

cv::Mat labelsFromRuns(const RunLengthImage &r)
{
    cv::Mat out = cv::Mat::zeros(r.height, r.width, CV_8U);
    for (const Run &run : r.runs)
        for (int x = run.x0; x <= run.x1; ++x)
            out.at<std::uint8_t>(run.y, x) = static_cast<std::uint8_t>(run.label);
    return out;
}

} // namespace

class TstSegmentation : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void tableMatchesCvtColorAndInRange()
    {
        const ColorThresholds t = testThresholds();
        ColorLut lut(t);
        cv::Mat bgr(240, 320, CV_8UC3);
        cv::RNG rng(5);
        rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
        const cv::Mat ref = referenceLabels(bgr, t);
        QVERIFY(cv::countNonZero(ref) > 1000); // the test means something
        RunLengthImage runs;
        ColorSegmenter::encode(bgr, ImageFormat::Bgr, lut, runs);
        QCOMPARE(cv::norm(labelsFromRuns(runs), ref, cv::NORM_INF), 0.0);
        cv::Mat labels;
        ColorSegmenter::labels(bgr, ImageFormat::Bgr, lut, labels);
        QCOMPARE(cv::norm(labels, ref, cv::NORM_INF), 0.0);
    }

    void yuyvMatchesDecodedImage()
    {
        const ColorThresholds t = testThresholds();
        ColorLut lut(t);
        cv::Mat yuyv(120, 160, CV_8UC2);
        cv::RNG rng(9);
        rng.fill(yuyv, cv::RNG::UNIFORM, 0, 256);
        cv::Mat bgr;
        cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
        const cv::Mat ref = referenceLabels(bgr, t);
        RunLengthImage runs;
        ColorSegmenter::encode(yuyv, ImageFormat::Yuyv, lut, runs);
        QCOMPARE(cv::norm(labelsFromRuns(runs), ref, cv::NORM_INF), 0.0);
    }

    void handMadeRegions()
    {
        // Class a: BGR (0, 0, 255) is pure red: Y 76, Cr 255, Cb 85 → inside a (Cb ≤ 120).
        // Class b: pure blue (255, 0, 0): Y 29? — no, 0.114·255 = 29: below b's Y 30; use (255, 60, 0): Y 64, Cb 231, Cr 83.
        ColorThresholds t = testThresholds();
        t.classes[0].minArea_px = 5;
        ColorLut lut(t);
        cv::Mat img(60, 80, CV_8UC3, cv::Scalar(40, 100, 40));
        const cv::Scalar red(0, 0, 255), blue(255, 60, 0);
        cv::rectangle(img, cv::Rect(10, 10, 6, 4), red, cv::FILLED); // 24 px, centre (12.5, 11.5)
        cv::rectangle(img, cv::Rect(40, 20, 3, 7), blue, cv::FILLED); // 21 px, centre (41, 23)
        // An L of red: 4-connected through the corner pixel (two rects sharing a column).
        cv::rectangle(img, cv::Rect(60, 40, 10, 2), red, cv::FILLED); // 20 px
        cv::rectangle(img, cv::Rect(60, 42, 2, 8), red, cv::FILLED);  // 16 px
        // Diagonal neighbours only: not 4-connected, two regions of 4 px each (below class a's minimum 5).
        cv::rectangle(img, cv::Rect(20, 40, 2, 2), red, cv::FILLED);
        cv::rectangle(img, cv::Rect(22, 42, 2, 2), red, cv::FILLED);
        RunLengthImage runs;
        ColorSegmenter::encode(img, ImageFormat::Bgr, lut, runs);
        std::vector<Blob> blobs = RegionFinder::find(runs, t);
        QCOMPARE(int(blobs.size()), 3);
        // Class a first, larger first: the L (36 px), then the rectangle.
        QCOMPARE(blobs[0].classIndex, 0);
        QCOMPARE(blobs[0].area_px, 36);
        // L centroid by hand: (20·(64.5) + 16·(60.5)) / 36 x; (20·40.5 + 16·45.5)/36 y.
        QVERIFY(std::abs(blobs[0].centroid.x() - (20 * 64.5 + 16 * 60.5) / 36.0) < 1e-9);
        QVERIFY(std::abs(blobs[0].centroid.y() - (20 * 40.5 + 16 * 45.5) / 36.0) < 1e-9);
        QCOMPARE(blobs[1].area_px, 24);
        QVERIFY((blobs[1].centroid - Eigen::Vector2d(12.5, 11.5)).norm() < 1e-9);
        QCOMPARE(blobs[1].left, 10);
        QCOMPARE(blobs[1].right, 15);
        QCOMPARE(blobs[1].top, 10);
        QCOMPARE(blobs[1].bottom, 13);
        QCOMPARE(blobs[2].classIndex, 1);
        QCOMPARE(blobs[2].area_px, 21);
        QVERIFY((blobs[2].centroid - Eigen::Vector2d(41.0, 23.0)).norm() < 1e-9);
        // Without limits the two diagonal 4-px squares appear as separate regions.
        std::vector<Blob> all = RegionFinder::findAll(runs);
        int fours = 0;
        for (const Blob &b : all)
            fours += b.area_px == 4;
        QCOMPARE(fours, 2);
        // A max area below the L's drops it.
        t.classes[0].maxArea_px = 30;
        blobs = RegionFinder::find(runs, t);
        QCOMPARE(int(blobs.size()), 2);
        QCOMPARE(blobs[0].area_px, 24);
    }

    void regionsMatchConnectedComponents()
    {
        // A second method: cv::connectedComponentsWithStats (4-connectivity) on each class mask.
        const ColorThresholds t = testThresholds();
        ColorLut lut(t);
        cv::Mat small(40, 50, CV_8UC3), img;
        cv::RNG rng(3);
        rng.fill(small, cv::RNG::UNIFORM, 0, 256);
        cv::resize(small, img, cv::Size(200, 160), 0, 0, cv::INTER_NEAREST);
        RunLengthImage runs;
        ColorSegmenter::encode(img, ImageFormat::Bgr, lut, runs);
        const std::vector<Blob> blobs = RegionFinder::findAll(runs);
        const cv::Mat labels = labelsFromRuns(runs);
        std::size_t expected = 0;
        long long expectedArea = 0;
        for (int k = 1; k <= 3; ++k) {
            cv::Mat mask = labels == k, cc, stats, centroids;
            const int n = cv::connectedComponentsWithStats(mask, cc, stats, centroids, 4);
            expected += std::size_t(n - 1);
            for (int i = 1; i < n; ++i)
                expectedArea += stats.at<int>(i, cv::CC_STAT_AREA);
        }
        QCOMPARE(blobs.size(), expected);
        long long area = 0;
        for (const Blob &b : blobs)
            area += b.area_px;
        QCOMPARE(area, expectedArea);
    }

    void bayerIsDemosaicedFirst()
    {
        // A flat colour survives the mosaic and the demosaic.
        const ColorThresholds t = testThresholds();
        ColorLut lut(t);
        cv::Mat bgr(32, 32, CV_8UC3, cv::Scalar(0, 0, 255));
        cv::Mat bayer(32, 32, CV_8UC1);
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) // R at (0, 0): rows R G / G B
                bayer.at<std::uint8_t>(y, x) = bgr.at<cv::Vec3b>(y, x)[(y % 2 == 0 && x % 2 == 0) ? 2 : (y % 2 == 1 && x % 2 == 1) ? 0 : 1];
        cv::Mat back;
        cv::cvtColor(bayer, back, cv::COLOR_BayerBG2BGR);
        RunLengthImage runs;
        ColorSegmenter::encode(back, ImageFormat::Bgr, lut, runs);
        const auto blobs = RegionFinder::find(runs, t);
        QCOMPARE(int(blobs.size()), 1);
        QCOMPARE(blobs[0].area_px, 32 * 32);
        QVERIFY_EXCEPTION_THROWN(lut.table(ImageFormat::BayerBg), std::invalid_argument);
    }

    void openingRemovesSpeckle()
    {
        ColorThresholds t = testThresholds();
        ColorLut lut(t);
        cv::Mat img(30, 30, CV_8UC3, cv::Scalar(40, 100, 40));
        cv::rectangle(img, cv::Rect(5, 5, 8, 8), cv::Scalar(0, 0, 255), cv::FILLED);
        img.at<cv::Vec3b>(20, 20) = cv::Vec3b(0, 0, 255); // a single noisy pixel
        cv::Mat labels;
        ColorSegmenter::labels(img, ImageFormat::Bgr, lut, labels);
        QCOMPARE(cv::countNonZero(labels), 65);
        ColorSegmenter::open(labels, lut.classCount());
        QCOMPARE(cv::countNonZero(labels), 64); // the 8 × 8 square survives a 3 × 3 opening whole
        QCOMPARE(int(labels.at<std::uint8_t>(20, 20)), 0);
    }

    void badInputThrows()
    {
        ColorLut lut(testThresholds());
        RunLengthImage runs;
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::encode(cv::Mat(4, 4, CV_8UC1), ImageFormat::Bgr, lut, runs),
                                 std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::encode(cv::Mat(4, 5, CV_8UC2), ImageFormat::Yuyv, lut, runs),
                                 std::invalid_argument);
        ColorThresholds many;
        many.classes.resize(33);
        QVERIFY_EXCEPTION_THROWN(ColorLut{many}, std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(TstSegmentation)
#include "tst_segmentation.moc"
