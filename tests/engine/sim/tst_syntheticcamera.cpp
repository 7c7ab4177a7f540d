// The synthetic overhead camera: what it draws lands where an independent
// projection (cv::projectPoints / cv::undistortPoints) says, patterns and
// parallax are right, formats decode with OpenCV, frames are deterministic
// and the realism knobs never touch the ground truth.
#include "sim/camera/CameraRig.h"
#include "sim/camera/PixelFormatConverter.h"
#include "sim/camera/SyntheticCamera.h"

#include <QtTest>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <functional>
#include <set>

using namespace ssl;
using namespace ssl::sim;

namespace {

const FieldGeometry kField = FieldGeometry::divisionB();

CameraRig rig(int w = 1280, int h = 1024)
{
    CameraRig::Options o;
    o.width_px = w;
    o.height_px = h;
    return CameraRig::thesisPair(kField, o);
}

SyntheticCamera::Options plainOptions()
{
    SyntheticCamera::Options o;
    o.field = kField;
    return o;
}

// Independent projection: OpenCV alone, from the model's published matrices.
Eigen::Vector2d cvProject(const CameraModel &m, const Eigen::Vector3d &p)
{
    std::vector<cv::Point3d> obj{{p.x(), p.y(), p.z()}};
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, m.rvec(), m.tvec(), m.cameraMatrix(), m.distCoeffs(), img);
    return {img[0].x, img[0].y};
}

// Independent back-projection onto z = h: cv::undistortPoints + Rodrigues.
Eigen::Vector3d cvBackProject(const CameraModel &m, const Eigen::Vector2d &px, double h)
{
    std::vector<cv::Point2d> src{{px.x(), px.y()}}, dst;
    cv::undistortPoints(src, dst, m.cameraMatrix(), m.distCoeffs(), cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12));
    cv::Matx33d R;
    cv::Rodrigues(m.rvec(), R);
    const cv::Vec3d t = m.tvec();
    const cv::Vec3d c = -(R.t() * t);
    const cv::Vec3d d = R.t() * cv::Vec3d(dst[0].x, dst[0].y, 1.0);
    const double s = (h - c[2]) / d[2];
    return {c[0] + s * d[0], c[1] + s * d[1], h};
}

cv::Vec3b at(const cv::Mat &img, const Eigen::Vector2d &px)
{
    return img.at<cv::Vec3b>(int(std::lround(px.y())), int(std::lround(px.x())));
}

double colourDistance(const cv::Vec3b &a, Bgr b)
{
    return std::max({std::abs(a[0] - b.b), std::abs(a[1] - b.g), std::abs(a[2] - b.r)});
}

// Intensity-weighted centroid of `weight` in a disc around `guess`.
Eigen::Vector2d centroid(const cv::Mat &img, const Eigen::Vector2d &guess, double radius_px,
                         const std::function<double(const cv::Vec3b &)> &weight)
{
    double sw = 0.0, su = 0.0, sv = 0.0;
    for (int v = int(guess.y() - radius_px) - 1; v <= int(guess.y() + radius_px) + 1; ++v) {
        for (int u = int(guess.x() - radius_px) - 1; u <= int(guess.x() + radius_px) + 1; ++u) {
            if (std::hypot(u - guess.x(), v - guess.y()) > radius_px)
                continue;
            const double w = weight(img.at<cv::Vec3b>(v, u));
            sw += w;
            su += w * u;
            sv += w * v;
        }
    }
    return {su / sw, sv / sw};
}

double orangeWeight(const cv::Vec3b &c)
{
    // Red channel from carpet (35) to ball (≥ 0.78 · 250 under the shading).
    return std::clamp((c[2] - 35.0) / (195.0 - 35.0), 0.0, 1.0);
}

double blueWeight(const cv::Vec3b &c)
{
    return std::clamp((c[0] - c[2]) / 200.0, 0.0, 1.0);
}

RobotTruth robot(Team team, int id, double x, double y, double theta)
{
    RobotTruth r;
    r.robot = {team, id};
    r.position_m = {x, y};
    r.orientation_rad = theta;
    return r;
}

double metresPerPixel(const CameraModel &m, const Eigen::Vector2d &px, double h)
{
    const Eigen::Vector3d a = cvBackProject(m, px, h), b = cvBackProject(m, px + Eigen::Vector2d(1, 0), h);
    return (a - b).norm();
}

} // namespace

class TestSyntheticCamera : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void fieldLinesLandWhereProjected()
    {
        const CameraRig r = rig();
        SyntheticCamera cam(0, r.camera(0), plainOptions());
        const CameraModel &m = r.camera(0);
        const CameraFrame f = cam.render(WorldTruth{}, 0);
        QCOMPARE(f.image.type(), CV_8UC3);
        QVERIFY(f.truth.empty());
        const Bgr line = nominalBgr(RobotPatternColor::FieldLine), carpet = nominalBgr(RobotPatternColor::Carpet);
        // Field centre (on the halfway line) and a field corner are white;
        // 3 cm off the corner, inside and outside the field, is carpet.
        const double hl = kField.halfLength(), hw = kField.halfWidth();
        QVERIFY(colourDistance(at(f.image, cvProject(m, {0.0, 0.0, 0.0})), line) < 40.0);
        QVERIFY(colourDistance(at(f.image, cvProject(m, {-hl, -hw, 0.0})), line) < 40.0);
        QVERIFY(colourDistance(at(f.image, cvProject(m, {-hl + 0.03, -hw + 0.03, 0.0})), carpet) < 3.0);
        QVERIFY(colourDistance(at(f.image, cvProject(m, {-hl - 0.03, -hw - 0.03, 0.0})), carpet) < 3.0);
        // Sub-pixel: the whiteness centroid across the goal line (x = −hl,
        // along the image rows) back-projects onto x = −hl within 1 mm
        // (away from the junctions with the defence area and the goal).
        double worst = 0.0;
        for (double y : {-2.6, -2.1, -1.6, -1.3, -0.75, -0.25, 0.25, 0.75, 1.3, 1.6, 2.1, 2.6}) {
            const Eigen::Vector2d px = cvProject(m, {-hl, y, 0.0});
            const int u = int(std::lround(px.x()));
            double sw = 0.0, sv = 0.0;
            for (int v = int(px.y()) - 6; v <= int(px.y()) + 6; ++v) {
                const double w = std::clamp((f.image.at<cv::Vec3b>(v, u)[0] - carpet.b) / double(line.b - carpet.b), 0.0, 1.0);
                sw += w;
                sv += w * v;
            }
            const Eigen::Vector3d p = cvBackProject(m, {double(u), sv / sw}, 0.0);
            worst = std::max(worst, std::abs(p.x() + hl));
        }
        qInfo("goal line centroid back-projected: worst %.3g mm off", 1e3 * worst);
        QVERIFY2(worst < 1e-3, qPrintable(QString("worst %1 m").arg(worst)));
    }

    void robotPatternAtPredictedPixels()
    {
        const CameraRig r = rig();
        const CameraModel &m = r.camera(0);
        SyntheticCamera cam(0, m, plainOptions());
        for (int id : {3, 10, 13}) {
            const double theta = 0.6 + 0.9 * id, x = -2.0, y = 1.3;
            WorldTruth w;
            w.robots.push_back(robot(Team::Blue, id, x, y, theta));
            const CameraFrame f = cam.render(w, 0);
            const double h = w.robots[0].height_m;
            // Centre patch: blue at the projection of the 3-D centre.
            QVERIFY(colourDistance(at(f.image, cvProject(m, {x, y, h})), nominalBgr(RobotPatternColor::Blue)) < 12.0);
            // Each corner dot has the table's colour, in the robot's frame
            // rotated by its orientation (front direction = theta).
            const auto colours = RobotPattern::sslCornerColors(id);
            for (int c = 0; c < 4; ++c) {
                const Eigen::Vector2d o = RobotPattern::sslCornerOffset(RobotPattern::Corner(c));
                const Eigen::Vector3d p(x + std::cos(theta) * o.x() - std::sin(theta) * o.y(),
                                        y + std::sin(theta) * o.x() + std::cos(theta) * o.y(), h);
                QVERIFY2(colourDistance(at(f.image, cvProject(m, p)), nominalBgr(colours[size_t(c)])) < 12.0,
                         qPrintable(QString("id %1 corner %2").arg(id).arg(c)));
            }
            // Black top between the dots, just behind the front cut.
            const Eigen::Vector3d top(x + 0.06 * std::cos(theta), y + 0.06 * std::sin(theta), h);
            QVERIFY(colourDistance(at(f.image, cvProject(m, top)), nominalBgr(RobotPatternColor::RobotTop)) < 12.0);
            // Beyond the flat front (0.075 m) but inside the 0.09 m circle: not the top.
            const Eigen::Vector3d cut(x + 0.083 * std::cos(theta), y + 0.083 * std::sin(theta), h);
            QVERIFY(colourDistance(at(f.image, cvProject(m, cut)), nominalBgr(RobotPatternColor::RobotTop)) > 12.0);
        }
    }

    void thesisPatternFrontPatchPointsForward()
    {
        const CameraRig r = rig();
        const CameraModel &m = r.camera(1);
        SyntheticCamera::Options o = plainOptions();
        o.yellowScheme = PatternScheme::Thesis;
        SyntheticCamera cam(1, m, o);
        const double theta = -2.2, x = 2.5, y = -1.0;
        WorldTruth w;
        w.robots.push_back(robot(Team::Yellow, 0, x, y, theta));
        const CameraFrame f = cam.render(w, 0);
        QVERIFY(colourDistance(at(f.image, cvProject(m, {x, y, 0.15})), nominalBgr(RobotPatternColor::Yellow)) < 12.0);
        const Eigen::Vector3d front(x + 0.05 * std::cos(theta), y + 0.05 * std::sin(theta), 0.15);
        QVERIFY(colourDistance(at(f.image, cvProject(m, front)), nominalBgr(RobotPatternColor::Purple)) < 12.0);
        const Eigen::Vector3d back(x - 0.05 * std::cos(theta), y - 0.05 * std::sin(theta), 0.15);
        QVERIFY(colourDistance(at(f.image, cvProject(m, back)), nominalBgr(RobotPatternColor::RobotTop)) < 12.0);
    }

    void parallaxOfBallAndRobotTopMatchesTheModel()
    {
        // Same field position, far from the camera's nadir: the ball centre
        // (0.0215 m) and the robot top (0.15 m) land at different pixels, and
        // the rendered blobs' centroids are where cv::projectPoints puts them.
        const CameraRig r = rig();
        const CameraModel &m = r.camera(0);
        SyntheticCamera cam(0, m, plainOptions());
        const Eigen::Vector2d xy(-3.9, 2.4);
        WorldTruth wb;
        wb.ball = BallTruth{};
        wb.ball->position_m = {xy.x(), xy.y(), 0.0215};
        WorldTruth wr;
        wr.robots.push_back(robot(Team::Blue, 8, xy.x(), xy.y(), 1.0));
        const Eigen::Vector2d ballPx = cvProject(m, {xy.x(), xy.y(), 0.0215});
        const Eigen::Vector2d topPx = cvProject(m, {xy.x(), xy.y(), 0.15});
        const Eigen::Vector2d floorPx = cvProject(m, {xy.x(), xy.y(), 0.0});
        QVERIFY((topPx - floorPx).norm() > 10.0); // the effect is real
        const double mpp = metresPerPixel(m, ballPx, 0.0215);
        const Eigen::Vector2d ball = centroid(cam.render(wb, 0).image, ballPx, (0.0215 + 0.006) / mpp, orangeWeight);
        const Eigen::Vector2d top = centroid(cam.render(wr, 0).image, topPx, 0.035 / mpp, blueWeight);
        qInfo("parallax %.2f px; ball centroid off %.4f px, robot centre patch off %.4f px", (topPx - ballPx).norm(),
              (ball - ballPx).norm(), (top - topPx).norm());
        QVERIFY2((ball - ballPx).norm() < 0.05, qPrintable(QString("ball off by %1 px").arg((ball - ballPx).norm())));
        QVERIFY2((top - topPx).norm() < 0.05, qPrintable(QString("top off by %1 px").arg((top - topPx).norm())));
        QVERIFY(((top - ball) - (topPx - ballPx)).norm() < 0.08);
    }

    void subPixelCentroidsAreUnbiased()
    {
        // The ball moved in 1/8-pixel steps: the measured centroid follows
        // the projection to well below a pixel (no snapping to whole pixels).
        const CameraRig r = rig(780, 580);
        const CameraModel &m = r.camera(0);
        SyntheticCamera cam(0, m, plainOptions());
        double worst = 0.0;
        for (int i = 0; i < 16; ++i) {
            WorldTruth w;
            w.ball = BallTruth{};
            w.ball->position_m = {-2.0 + 0.0009 * i, -0.7 + 0.0004 * i, 0.0215};
            const CameraFrame f = cam.render(w, 0);
            QCOMPARE(int(f.truth.size()), 1);
            const Eigen::Vector2d truth = cvProject(m, w.ball->position_m);
            QVERIFY((f.truth[0].pixel - truth).norm() < 1e-6);
            const double mpp = metresPerPixel(m, truth, 0.0215);
            worst = std::max(worst, (centroid(f.image, truth, 0.028 / mpp, orangeWeight) - truth).norm());
        }
        qInfo("ball centroid over 1/8-px steps: worst %.4f px", worst);
        QVERIFY2(worst < 0.05, qPrintable(QString("worst %1 px").arg(worst)));
    }

    void groundTruthIsTheIndependentProjection()
    {
        const CameraRig r = rig();
        for (const auto &c : r.cameras()) {
            SyntheticCamera cam(c.id, c.model, plainOptions());
            WorldTruth w;
            w.time_s = 12.25;
            for (int i = 0; i < 16; ++i)
                w.robots.push_back(robot(i % 2 ? Team::Yellow : Team::Blue, i, -4.6 + 0.6 * i, std::sin(i) * 3.2, 0.3 * i));
            w.robots.push_back(robot(Team::Blue, 15, 40.0, 0.0, 0.0)); // far away
            w.ball = BallTruth{};
            w.ball->position_m = {0.1, -0.3, 0.0215};
            const CameraFrame f = cam.render(w, 42);
            QCOMPARE(f.cameraId, c.id);
            QCOMPARE(f.frameNumber, std::uint64_t(42));
            QCOMPARE(f.captureTime_s, 12.25);
            // Exactly those whose centre projects into the image.
            size_t expected = 0;
            for (const RobotTruth &rt : w.robots) {
                const Eigen::Vector2d px = cvProject(c.model, {rt.position_m.x(), rt.position_m.y(), rt.height_m});
                if (std::abs(rt.position_m.x()) < 10.0 && px.x() >= -0.5 && px.y() >= -0.5 && px.x() < c.model.width() - 0.5
                    && px.y() < c.model.height() - 0.5)
                    ++expected;
            }
            ++expected; // the ball, near the halfway line, in both views
            QCOMPARE(f.truth.size(), expected);
            for (const ObjectTruth &t : f.truth) {
                const Eigen::Vector3d p(t.position_m.x(), t.position_m.y(), t.height_m);
                QVERIFY((t.pixel - cvProject(c.model, p)).norm() < 1e-6);
                if (t.kind == ObjectTruth::Kind::Robot) {
                    QCOMPARE(t.height_m, 0.15);
                    QCOMPARE(t.orientation_rad, 0.3 * t.robot.id);
                } else {
                    QCOMPARE(t.height_m, 0.0215);
                }
            }
        }
    }

    void formatsDecodeWithOpenCv()
    {
        const CameraRig r = rig(780, 580);
        WorldTruth w;
        for (int i = 0; i < 6; ++i)
            w.robots.push_back(robot(Team::Yellow, i, -3.5 + 0.6 * i, 0.4 * i - 1.0, i));
        w.ball = BallTruth{};
        w.ball->position_m = {-1.0, 0.5, 0.0215};
        SyntheticCamera::Options o = plainOptions();
        const cv::Mat bgr = SyntheticCamera(0, r.camera(0), o).render(w, 3).image;
        o.format = PixelFormat::Yuyv;
        const CameraFrame yuyv = SyntheticCamera(0, r.camera(0), o).render(w, 3);
        o.format = PixelFormat::BayerBg;
        const CameraFrame bayer = SyntheticCamera(0, r.camera(0), o).render(w, 3);
        QCOMPARE(yuyv.format, PixelFormat::Yuyv);
        QCOMPARE(yuyv.image.type(), CV_8UC2);
        QCOMPARE(bayer.image.type(), CV_8UC1);
        QCOMPARE(bayer.image.size(), bgr.size());
        cv::Mat fromYuyv, fromBayer;
        cv::cvtColor(yuyv.image, fromYuyv, cv::COLOR_YUV2BGR_YUYV);
        cv::cvtColor(bayer.image, fromBayer, cv::COLOR_BayerBG2BGR);
        const double yuyvMean = cv::norm(fromYuyv, bgr, cv::NORM_L1) / double(bgr.total() * 3);
        const double bayerMean = cv::norm(fromBayer, bgr, cv::NORM_L1) / double(bgr.total() * 3);
        qInfo("round trip mean abs error: YUYV %.3f DN, Bayer %.3f DN", yuyvMean, bayerMean);
        QVERIFY2(yuyvMean < 1.0, qPrintable(QString("yuyv mean error %1").arg(yuyvMean)));
        QVERIFY2(bayerMean < 1.5, qPrintable(QString("bayer mean error %1").arg(bayerMean)));
        // Flat colours: every palette colour survives both round trips.
        for (int c = 0; c <= int(RobotPatternColor::Surround); ++c) {
            const Bgr n = nominalBgr(RobotPatternColor(c));
            const cv::Mat flat(8, 8, CV_8UC3, cv::Scalar(n.b, n.g, n.r));
            const cv::Mat y = PixelFormatConverter::toBgr(PixelFormatConverter::fromBgr(flat, PixelFormat::Yuyv), PixelFormat::Yuyv);
            const cv::Mat b = PixelFormatConverter::toBgr(PixelFormatConverter::fromBgr(flat, PixelFormat::BayerBg), PixelFormat::BayerBg);
            QVERIFY2(cv::norm(y, flat, cv::NORM_INF) <= 2.0, colorName(RobotPatternColor(c)));
            QVERIFY2(cv::norm(b(cv::Rect(2, 2, 4, 4)), flat(cv::Rect(2, 2, 4, 4)), cv::NORM_INF) <= 1.0,
                     colorName(RobotPatternColor(c)));
        }
        QVERIFY_EXCEPTION_THROWN(PixelFormatConverter::fromBgr(cv::Mat(4, 5, CV_8UC3), PixelFormat::Yuyv),
                                 std::invalid_argument);
    }

    void sameSeedSameBytes()
    {
        const CameraRig r = rig(780, 580);
        SyntheticCamera::Options o = plainOptions();
        o.realism = CameraRealism::typical(99);
        o.realism.occlusion.strength = 10.0; // occluder in half the frames
        WorldTruth w;
        for (int i = 0; i < 8; ++i) {
            RobotTruth rt = robot(Team::Blue, i, -3.0 + 0.5 * i, 0.2 * i, i);
            rt.velocity_mps = {1.5, -0.5};
            rt.angularVelocity_radps = 3.0;
            w.robots.push_back(rt);
        }
        w.ball = BallTruth{};
        w.ball->position_m = {-1.0, 0.0, 0.0215};
        w.ball->velocity_mps = {4.0, 1.0, 0.0};
        SyntheticCamera a(0, r.camera(0), o), b(0, r.camera(0), o);
        for (std::uint64_t n : {0ull, 1ull, 7ull}) {
            const CameraFrame fa = a.render(w, n), fb = b.render(w, n);
            QCOMPARE(cv::norm(fa.image, fb.image, cv::NORM_INF), 0.0);
            QCOMPARE(fa.truth.size(), fb.truth.size());
            for (size_t i = 0; i < fa.truth.size(); ++i)
                QCOMPARE(fa.truth[i].occluded, fb.truth[i].occluded);
        }
        QVERIFY(cv::norm(a.render(w, 1).image, a.render(w, 2).image, cv::NORM_INF) > 0.0); // noise differs per frame
        o.realism.seed = 100;
        SyntheticCamera c(0, r.camera(0), o);
        QVERIFY(cv::norm(a.render(w, 1).image, c.render(w, 1).image, cv::NORM_INF) > 0.0);
        // renderNext numbers frames itself.
        QCOMPARE(c.renderNext(w).frameNumber, std::uint64_t(0));
        QCOMPARE(c.renderNext(w).frameNumber, std::uint64_t(1));
    }

    void realismChangesTheImageNotTheTruth()
    {
        const CameraRig r = rig(780, 580);
        WorldTruth w;
        for (int i = 0; i < 6; ++i) {
            RobotTruth rt = robot(Team::Yellow, i, -3.2 + 0.55 * i, 0.3 * i - 0.8, 0.5 * i);
            rt.velocity_mps = {2.0, 0.0};
            w.robots.push_back(rt);
        }
        w.ball = BallTruth{};
        w.ball->position_m = {-1.5, 1.0, 0.0215};
        w.ball->velocity_mps = {3.0, 0.0, 0.0};
        const CameraFrame plain = SyntheticCamera(0, r.camera(0), plainOptions()).render(w, 5);
        using Knob = RealismKnob CameraRealism::*;
        const Knob knobs[] = {&CameraRealism::lightingGradient, &CameraRealism::vignetting, &CameraRealism::sensorNoise,
                              &CameraRealism::colorShift, &CameraRealism::motionBlur, &CameraRealism::occlusion};
        for (Knob k : knobs) {
            SyntheticCamera::Options o = plainOptions();
            o.realism.*k = RealismKnob::on(k == &CameraRealism::occlusion ? 1000.0 : 1.0);
            const CameraFrame f = SyntheticCamera(0, r.camera(0), o).render(w, 5);
            QVERIFY(cv::norm(f.image, plain.image, cv::NORM_L1) > 100.0);
            QCOMPARE(f.truth.size(), plain.truth.size());
            bool anyOccluded = false;
            for (size_t i = 0; i < f.truth.size(); ++i) {
                QCOMPARE(f.truth[i].pixel, plain.truth[i].pixel);
                QCOMPARE(f.truth[i].position_m, plain.truth[i].position_m);
                QCOMPARE(f.truth[i].orientation_rad, plain.truth[i].orientation_rad);
                anyOccluded = anyOccluded || f.truth[i].occluded;
            }
            QCOMPARE(anyOccluded, k == &CameraRealism::occlusion);
            // Enabled at strength 0 is off.
            SyntheticCamera::Options zero = plainOptions();
            zero.realism.*k = RealismKnob::on(0.0);
            QCOMPARE(cv::norm(SyntheticCamera(0, r.camera(0), zero).render(w, 5).image, plain.image, cv::NORM_INF), 0.0);
        }
    }

    void motionBlurSmearsAlongTheVelocity()
    {
        const CameraRig r = rig();
        const CameraModel &m = r.camera(0);
        SyntheticCamera::Options o = plainOptions();
        o.realism.motionBlur = RealismKnob::on(1.0);
        SyntheticCamera cam(0, m, o);
        WorldTruth w;
        w.ball = BallTruth{};
        w.ball->position_m = {-2.0, 0.0, 0.0215};
        w.ball->velocity_mps = {6.0, 0.0, 0.0}; // 48 mm over the 8 ms exposure
        const CameraFrame f = cam.render(w, 0);
        const Eigen::Vector2d c = f.truth[0].pixel;
        // Second moments of the orange blob along the image direction of +x and across it.
        const Eigen::Vector2d dir = (cvProject(m, {-1.99, 0.0, 0.0215}) - c).normalized();
        double sw = 0.0, su = 0.0, sv = 0.0, along = 0.0, across = 0.0;
        for (int v = int(c.y()) - 25; v <= int(c.y()) + 25; ++v) {
            for (int u = int(c.x()) - 25; u <= int(c.x()) + 25; ++u) {
                const double wt = orangeWeight(f.image.at<cv::Vec3b>(v, u)) > 0.02 ? orangeWeight(f.image.at<cv::Vec3b>(v, u)) : 0.0;
                const Eigen::Vector2d d(u - c.x(), v - c.y());
                sw += wt;
                su += wt * u;
                sv += wt * v;
                along += wt * std::pow(d.dot(dir), 2);
                across += wt * std::pow(d.x() * dir.y() - d.y() * dir.x(), 2);
            }
        }
        QVERIFY(along > 2.0 * across);
        // Symmetric exposure around the capture time: the centroid stays put.
        QVERIFY((Eigen::Vector2d(su / sw, sv / sw) - c).norm() < 0.15);
    }

    void ballBehindARobotIsFlaggedOccluded()
    {
        const CameraRig r = rig();
        const CameraModel &m = r.camera(0);
        SyntheticCamera cam(0, m, plainOptions());
        // Far from the nadir, the ball just beyond the robot (as seen from
        // the camera): the body hides it.
        const Eigen::Vector2d nadir = m.position().head<2>();
        const Eigen::Vector2d rp(-4.0, 2.6);
        const Eigen::Vector2d out = (rp - nadir).normalized();
        WorldTruth w;
        w.robots.push_back(robot(Team::Blue, 1, rp.x(), rp.y(), 0.0));
        w.ball = BallTruth{};
        w.ball->position_m = {rp.x() + 0.115 * out.x(), rp.y() + 0.115 * out.y(), 0.0215};
        CameraFrame f = cam.render(w, 0);
        QCOMPARE(int(f.truth.size()), 2);
        QVERIFY(f.truth[1].kind == ObjectTruth::Kind::Ball && f.truth[1].occluded);
        QVERIFY(orangeWeight(at(f.image, f.truth[1].pixel)) < 0.05);
        // On the near side it is in plain view.
        w.ball->position_m = {rp.x() - 0.115 * out.x(), rp.y() - 0.115 * out.y(), 0.0215};
        f = cam.render(w, 0);
        QVERIFY(!f.truth[1].occluded);
        QVERIFY(orangeWeight(at(f.image, f.truth[1].pixel)) > 0.9);
        // A dribbled ball, partly under the flat front, just below the camera
        // and nearer its nadir than the robot: the top plate still covers the
        // part under it (drawing far-to-near alone would paint the ball over it).
        const double theta = 0.4;
        const Eigen::Vector2d front(std::cos(theta), std::sin(theta));
        w.robots[0].position_m = nadir - 0.05 * front;
        w.robots[0].orientation_rad = theta;
        const Eigen::Vector2d bp = w.robots[0].position_m + 0.0815 * front;
        w.ball->position_m = {bp.x(), bp.y(), 0.0215};
        f = cam.render(w, 0);
        const Eigen::Vector2d rp2 = w.robots[0].position_m;
        const Eigen::Vector3d plate(rp2.x() + 0.07 * front.x(), rp2.y() + 0.07 * front.y(), 0.15);
        QVERIFY(colourDistance(at(f.image, cvProject(m, plate)), nominalBgr(RobotPatternColor::RobotTop)) < 12.0);
        const Eigen::Vector3d ballFront = w.ball->position_m + Eigen::Vector3d(0.015 * front.x(), 0.015 * front.y(), 0.0);
        QVERIFY(orangeWeight(at(f.image, cvProject(m, ballFront))) > 0.9);
    }

    void allSixteenPatternsRenderDistinctly()
    {
        const CameraRig r = rig();
        const CameraModel &m = r.camera(0);
        SyntheticCamera cam(0, m, plainOptions());
        WorldTruth w;
        for (int id = 0; id < 16; ++id)
            w.robots.push_back(robot(Team::Blue, id, -4.0 + 0.9 * (id % 4), -2.0 + 1.1 * (id / 4), 0.4 * id));
        const CameraFrame f = cam.render(w, 0);
        QCOMPARE(int(f.truth.size()), 16);
        std::set<std::array<RobotPatternColor, 4>> decoded;
        for (const RobotTruth &rt : w.robots) {
            std::array<RobotPatternColor, 4> seen{};
            for (int c = 0; c < 4; ++c) {
                const Eigen::Vector2d o = RobotPattern::sslCornerOffset(RobotPattern::Corner(c));
                const double th = rt.orientation_rad;
                const Eigen::Vector3d p(rt.position_m.x() + std::cos(th) * o.x() - std::sin(th) * o.y(),
                                        rt.position_m.y() + std::sin(th) * o.x() + std::cos(th) * o.y(), rt.height_m);
                const cv::Vec3b px = at(f.image, cvProject(m, p));
                const double toPink = colourDistance(px, nominalBgr(RobotPatternColor::Pink));
                const double toGreen = colourDistance(px, nominalBgr(RobotPatternColor::Green));
                QVERIFY(std::min(toPink, toGreen) < 12.0);
                seen[size_t(c)] = toPink < toGreen ? RobotPatternColor::Pink : RobotPatternColor::Green;
            }
            QCOMPARE(RobotPattern::sslIdFromCorners(seen), rt.robot.id);
            decoded.insert(seen);
        }
        QCOMPARE(int(decoded.size()), 16);
    }

    void oddInputsNeverCrash()
    {
        const CameraRig r = rig(780, 580);
        SyntheticCamera cam(0, r.camera(0), plainOptions());
        // Empty world: the bare background.
        CameraFrame f = cam.render(WorldTruth{}, 0);
        QVERIFY(f.truth.empty());
        QCOMPARE(cv::norm(f.image, cam.background(), cv::NORM_INF), 0.0);
        // Off the field, beyond the lens's range, above the camera, at the image edge.
        WorldTruth w;
        w.robots.push_back(robot(Team::Blue, 0, 300.0, -200.0, 0.0));
        w.robots.push_back(robot(Team::Yellow, 1, -kField.wallX() - 0.3, 0.0, 1.0));
        w.ball = BallTruth{};
        w.ball->position_m = {-2.0, 0.0, 10.0};
        f = cam.render(w, 1);
        for (const ObjectTruth &t : f.truth)
            QVERIFY(r.camera(0).inImage(t.pixel));
        // Bad inputs throw clearly.
        WorldTruth bad;
        bad.robots.push_back(robot(Team::Blue, 20, 0.0, 0.0, 0.0));
        QVERIFY_EXCEPTION_THROWN(cam.render(bad, 0), std::invalid_argument);
        bad.robots[0] = robot(Team::Blue, 1, std::nan(""), 0.0, 0.0);
        QVERIFY_EXCEPTION_THROWN(cam.render(bad, 0), std::invalid_argument);
        SyntheticCamera::Options noField = plainOptions();
        noField.field.length_m = 0.0;
        QVERIFY_EXCEPTION_THROWN(SyntheticCamera(0, r.camera(0), noField), std::invalid_argument);
        // A tiny camera renders.
        CameraRig::Options tiny;
        tiny.width_px = 8;
        tiny.height_px = 6;
        const CameraRig t = CameraRig::thesisPair(kField, tiny);
        SyntheticCamera small(0, t.camera(0), plainOptions());
        WorldTruth one;
        one.robots.push_back(robot(Team::Blue, 2, -2.4, 0.0, 0.0));
        const CameraFrame sf = small.render(one, 0);
        QCOMPARE(sf.image.cols, 8);
        QCOMPARE(sf.image.rows, 6);
    }

    void writesAFrameToLookAt()
    {
        // Not an assertion on pixels: a frame for a human to look at.
        const CameraRig r = rig();
        SyntheticCamera::Options o = plainOptions();
        o.realism = CameraRealism::typical(3);
        SyntheticCamera cam(0, r.camera(0), o);
        WorldTruth w;
        for (int id = 0; id < 8; ++id)
            w.robots.push_back(robot(id % 2 ? Team::Yellow : Team::Blue, id, -3.8 + 0.45 * id, 0.35 * id - 1.4, id));
        w.ball = BallTruth{};
        w.ball->position_m = {-1.0, 0.3, 0.0215};
        const QString path = QDir::temp().filePath("ssl_synthetic_camera.png");
        QVERIFY(cv::imwrite(path.toStdString(), cam.render(w, 0).image));
    }
};

QTEST_APPLESS_MAIN(TestSyntheticCamera)
#include "tst_syntheticcamera.moc"
