// BrightnessModel (issue 17: thresholds per region of the image): the gain
// fitted from carpet samples, its tiles, the segmenter's use of it and the
// thresholds file's round trip. Expected values are worked out by hand from
// the gain field the samples were made with.
#include "vision/BrightnessModel.h"
#include "vision/ColorLut.h"
#include "vision/ColorSegmenter.h"
#include "vision/ThresholdsFile.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <cmath>
#include <random>

using namespace ssl::vision;

namespace {
constexpr int kW = 780, kH = 580;

// A vignetted, tilted light: 1 at the centre, 0.5 at the corners (quadratic in
// the radius), times a 20 % ramp from left to right.
double trueLight(double x, double y)
{
    const double r2 = (std::pow(x - kW / 2.0, 2) + std::pow(y - kH / 2.0, 2)) / (std::pow(kW / 2.0, 2) + std::pow(kH / 2.0, 2));
    return (1.0 - 0.5 * r2) * (0.9 + 0.2 * x / kW);
}
} // namespace

class TstBrightnessModel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void fitFollowsTheLightAndIgnoresOutliers()
    {
        // Carpet of brightness 100 under the light, ±5 % texture, and one
        // cell in eight covered by a robot (brightness 20) or a line (220).
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> tex(-0.05, 0.05);
        std::vector<Eigen::Vector3d> samples;
        int k = 0;
        for (int y = 16; y < kH; y += 32)
            for (int x = 16; x < kW; x += 32, ++k) {
                double v = 100.0 * trueLight(x, y) * (1.0 + tex(rng));
                if (k % 8 == 3)
                    v = 20.0;
                else if (k % 8 == 6)
                    v = 220.0;
                samples.emplace_back(x, y, v);
            }
        const BrightnessModel m = BrightnessModel::fit(samples, kW, kH);
        QVERIFY(!m.isIdentity());
        // Relative gain between two places: the light's ratio within 5 %
        // (the model's scale is its own median, so compare ratios).
        const double centre = m.gainAt(kW / 2.0, kH / 2.0);
        for (const auto &[x, y] : std::vector<std::pair<double, double>>{{20, 20}, {760, 20}, {20, 560}, {760, 560}, {390, 40}, {100, 290}}) {
            const double want = trueLight(x, y) / trueLight(kW / 2.0, kH / 2.0);
            const double got = m.gainAt(x, y) / centre;
            QVERIFY2(std::abs(got / want - 1.0) < 0.05, qPrintable(QStringLiteral("%1,%2: %3 vs %4").arg(x).arg(y).arg(got).arg(want)));
        }
        const auto [lo, hi] = m.range();
        QVERIFY(lo < 0.7 && hi > 1.0 && hi < 1.5);
    }

    void tooFewSamplesIsTheIdentity()
    {
        const BrightnessModel m = BrightnessModel::fit({{1, 1, 100}, {2, 2, 100}}, kW, kH);
        QVERIFY(m.isIdentity());
        QCOMPARE(m.gainAt(5, 5), 1.0);
        QVERIFY(m.tiles(kW, kH).empty());
    }

    void tilesDivideByTheGain()
    {
        // A constant gain of 0.5 (the constant term only): every value doubles, clamped at 255.
        std::array<double, BrightnessModel::kTerms> c{};
        c[0] = 0.5;
        const BrightnessModel m = BrightnessModel::fromCoefficients(c, kW, kH);
        const auto t = m.tiles(kW, kH);
        QCOMPARE(t.cols, (kW + 15) / 16);
        QCOMPARE(t.rows, (kH + 7) / 8);
        // The gain is quantised in steps of kLevelStep (1.5 %): within one step, so ±1 here.
        auto near = [](int got, int want) { return std::abs(got - want) <= 1; };
        const std::uint8_t *s = t.scaleAt(100, 100);
        QVERIFY(near(s[50], 100));
        QCOMPARE(int(s[200]), 255);
        const std::uint8_t *u = t.centredAt(100, 100);
        QVERIFY(near(u[138], 148)); // 128 + 2 × 10
        QVERIFY(near(u[118], 108));
        cv::Mat img(8, 16, CV_8UC3, cv::Scalar(10, 60, 40)), out;
        BrightnessModel::normaliseBgr(img, out, t);
        const cv::Vec3b o = out.at<cv::Vec3b>(3, 5);
        QVERIFY(near(o[0], 20) && near(o[1], 120) && near(o[2], 80));
    }

    void segmenterFindsTheDarkCornerColour()
    {
        // A class box for a colour seen at full light; the same paint in a
        // corner at half the light is outside it unless the gain is applied.
        ColorThresholds t;
        ColorClass cls;
        cls.name = QStringLiteral("orange");
        const cv::Vec3b bright(40, 120, 240); // BGR
        cv::Mat one(1, 1, CV_8UC3, cv::Scalar(bright[0], bright[1], bright[2])), ycc;
        cv::cvtColor(one, ycc, cv::COLOR_BGR2YCrCb);
        const cv::Vec3b v = ycc.at<cv::Vec3b>(0, 0);
        for (int ch = 0; ch < 3; ++ch) {
            cls.low[std::size_t(ch)] = std::uint8_t(v[ch] - 6);
            cls.high[std::size_t(ch)] = std::uint8_t(v[ch] + 6);
        }
        t.classes = {cls};
        // Gain 1 on the left half, 0.5 on the right half: g = 0.75 − 0.25 u is
        // linear, so only exactly at the tiles' centres; use the left and right ends.
        std::array<double, BrightnessModel::kTerms> c{};
        c[0] = 0.75, c[1] = -0.25;
        t.brightness = BrightnessModel::fromCoefficients(c, 64, 16);
        cv::Mat img(16, 64, CV_8UC3, cv::Scalar(0, 0, 0));
        const double gl = t.brightness.gainAt(7.5, 3.5), gr = t.brightness.gainAt(55.5, 3.5); // tile centres
        img(cv::Rect(0, 0, 16, 16)).setTo(cv::Scalar(bright[0] * gl, bright[1] * gl, bright[2] * gl));
        img(cv::Rect(48, 0, 16, 16)).setTo(cv::Scalar(bright[0] * gr, bright[1] * gr, bright[2] * gr));
        const ColorLut lut(t);
        cv::Mat plain, scaled;
        ColorSegmenter::labels(img, ImageFormat::Bgr, lut, plain);
        const auto tiles = t.brightness.tiles(64, 16);
        ColorSegmenter::labels(img, ImageFormat::Bgr, lut, scaled, &tiles);
        QCOMPARE(int(plain.at<std::uint8_t>(5, 56)), 0);   // dark paint: outside the box
        QCOMPARE(int(scaled.at<std::uint8_t>(5, 56)), 1);  // normalised: inside
        QCOMPARE(int(scaled.at<std::uint8_t>(5, 4)), 1);
        // Dense and sparse runs agree with the labels.
        RunLengthImage dense, sparse;
        ColorSegmenter::encode(img, ImageFormat::Bgr, lut, dense, &tiles);
        ColorSegmenter::encodeSparse(img, ImageFormat::Bgr, lut, sparse, &tiles);
        QCOMPARE(int(dense.runs.size()), 32); // two 16-pixel squares, one run per row each
        QCOMPARE(int(sparse.runs.size()), 32);
        // Tiles for another image size are refused.
        const auto wrong = t.brightness.tiles(32, 16);
        QVERIFY_EXCEPTION_THROWN(ColorSegmenter::labels(img, ImageFormat::Bgr, lut, scaled, &wrong), std::invalid_argument);
    }

    void thresholdsFileKeepsTheModel()
    {
        ColorThresholds t;
        ColorClass cls;
        cls.name = QStringLiteral("blue");
        t.classes = {cls};
        std::array<double, BrightnessModel::kTerms> c{};
        for (int k = 0; k < BrightnessModel::kTerms; ++k)
            c[std::size_t(k)] = 0.1 * (k + 1) - 0.3;
        t.brightness = BrightnessModel::fromCoefficients(c, 780, 580);
        const ThresholdsLoad back = ThresholdsFile::parse(ThresholdsFile::serialize(t), QStringLiteral("mem"));
        QVERIFY2(back.thresholds, qPrintable(back.error));
        QVERIFY(*back.thresholds == t);
        // Without the key: the identity (hand-made files are unchanged).
        ColorThresholds plain = t;
        plain.brightness = {};
        const ThresholdsLoad p = ThresholdsFile::parse(ThresholdsFile::serialize(plain), QStringLiteral("mem"));
        QVERIFY(p.thresholds && p.thresholds->brightness.isIdentity());
        QVERIFY(!ThresholdsFile::serialize(plain).contains("brightness"));
        // A wrong number of coefficients is named.
        QByteArray bad = ThresholdsFile::serialize(t);
        bad.replace("\"coefficients\": [", "\"coefficients\": [1,");
        const ThresholdsLoad e = ThresholdsFile::parse(bad, QStringLiteral("mem"));
        QVERIFY(!e.thresholds);
        QVERIFY2(e.error.contains(QLatin1String("brightness.coefficients")), qPrintable(e.error));
    }
};

QTEST_APPLESS_MAIN(TstBrightnessModel)
#include "tst_brightnessmodel.moc"
