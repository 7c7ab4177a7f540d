// Bounded work per frame (issue 17): sparse segmentation gives the regions
// dense segmentation gives (on rendered frames, hard realism, shipped
// thresholds whose green class fires on the carpet's texture), and a frame
// sprinkled with hundreds of marker-sized dots is capped, with the drop counted.
#include "../../common/HardThesisCamera.h"

#include "vision/ColorSegmenter.h"
#include "vision/RegionFinder.h"
#include "vision/ThresholdsFile.h"
#include "vision/VisionPipeline.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <random>

using namespace ssl;
using namespace ssl::vision;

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
            cv::Mat yuyv;
            {
                cv::Mat yuv;
                cv::cvtColor(img, yuv, cv::COLOR_BGR2YUV);
                yuyv.create(img.rows, img.cols, CV_8UC2);
                for (int y = 0; y < img.rows; ++y)
                    for (int x = 0; x < img.cols; x += 2) {
                        const cv::Vec3b p0 = yuv.at<cv::Vec3b>(y, x), p1 = yuv.at<cv::Vec3b>(y, x + 1);
                        std::uint8_t *q = yuyv.ptr<std::uint8_t>(y) + 2 * x;
                        q[0] = p0[0], q[1] = std::uint8_t((p0[1] + p1[1]) / 2), q[2] = p1[0],
                        q[3] = std::uint8_t((p0[2] + p1[2]) / 2);
                    }
            }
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
