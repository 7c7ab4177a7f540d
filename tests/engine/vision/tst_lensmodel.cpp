// The station's one camera model (vision::LensModel) against OpenCV on
// random points: projection against cv::projectPoints, undistortion against
// cv::undistortPoints; and the simulator's camera and vision's calibration
// of the same camera agree to rounding, because both are that model.
#include "sim/camera/CameraModel.h"
#include "sim/camera/LensDistortion.h"
#include "sim/camera/SimCameraBridge.h"
#include "vision/CameraCalibration.h"
#include "vision/LensModel.h"

#include <QtTest>

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <random>

using namespace ssl;

namespace {

constexpr int kPoints = 2000;

struct RandomCamera
{
    vision::LensModel lens;
    cv::Vec3d rvec, tvec;
    int width = 0, height = 0;
};

// A camera of random intrinsics, a lens from none to a wide-angle barrel
// (the simulator's default and beyond), and a random pose.
RandomCamera randomCamera(std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    RandomCamera c;
    c.width = 640 + 2 * int(u(rng) * 320);
    c.height = 480 + 2 * int(u(rng) * 240);
    c.lens.fx = 500.0 + 600.0 * u(rng);
    c.lens.fy = c.lens.fx * (0.98 + 0.04 * u(rng));
    c.lens.cx = 0.5 * (c.width - 1) + 20.0 * (u(rng) - 0.5);
    c.lens.cy = 0.5 * (c.height - 1) + 20.0 * (u(rng) - 0.5);
    c.lens.k1 = -0.25 * u(rng);
    c.lens.k2 = 0.05 * u(rng);
    c.lens.p1 = 4e-4 * (u(rng) - 0.5);
    c.lens.p2 = 4e-4 * (u(rng) - 0.5);
    c.lens.k3 = 0.0;
    c.rvec = {0.4 * (u(rng) - 0.5), 0.4 * (u(rng) - 0.5), 3.0 * (u(rng) - 0.5)};
    c.tvec = {2.0 * (u(rng) - 0.5), 2.0 * (u(rng) - 0.5), 3.0 + 2.0 * u(rng)};
    return c;
}

} // namespace

class TestLensModel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void projectionMatchesCvProjectPoints()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        double worst = 0.0;
        for (int cam = 0; cam < 20; ++cam) {
            const RandomCamera c = randomCamera(rng);
            const Eigen::Matrix3d R = vision::LensModel::rotationOf(c.rvec);
            const Eigen::Vector3d t(c.tvec[0], c.tvec[1], c.tvec[2]);
            std::vector<cv::Point3d> obj;
            std::vector<Eigen::Vector2d> ours;
            while (obj.size() < kPoints / 20) {
                // Points in front of the camera within about ±35° of its axis.
                const Eigen::Vector3d cp(0.7 * u(rng), 0.7 * u(rng), 1.0);
                const Eigen::Vector3d camPoint = cp * (1.0 + 3.0 * std::abs(u(rng)));
                const Eigen::Vector3d field = R.transpose() * (camPoint - t);
                const auto px = c.lens.project(R, t, field);
                QVERIFY(px.has_value());
                obj.emplace_back(field.x(), field.y(), field.z());
                ours.push_back(*px);
            }
            std::vector<cv::Point2d> ref;
            cv::projectPoints(obj, c.rvec, c.tvec, c.lens.cameraMatrix(), c.lens.distCoeffs(), ref);
            for (std::size_t i = 0; i < ref.size(); ++i)
                worst = std::max(worst, std::hypot(ours[i].x() - ref[i].x, ours[i].y() - ref[i].y));
        }
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    }

    void undistortionMatchesCvUndistortPoints()
    {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double worstCv = 0.0, worstRoundTrip = 0.0;
        for (int cam = 0; cam < 20; ++cam) {
            const RandomCamera c = randomCamera(rng);
            std::vector<cv::Point2d> pixels, ref;
            for (int i = 0; i < kPoints / 20; ++i)
                pixels.emplace_back(u(rng) * (c.width - 1), u(rng) * (c.height - 1));
            // OpenCV's fixed point run to convergence.
            cv::undistortPoints(pixels, ref, c.lens.cameraMatrix(), c.lens.distCoeffs(), cv::noArray(), cv::noArray(),
                                cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 1000, 1e-14));
            for (std::size_t i = 0; i < pixels.size(); ++i) {
                const Eigen::Vector2d px(pixels[i].x, pixels[i].y);
                const Eigen::Vector2d n = c.lens.undistort(px);
                // Normalised units → pixels (× focal length) for the comparison.
                worstCv = std::max(worstCv, c.lens.fx * std::hypot(n.x() - ref[i].x, n.y() - ref[i].y));
                worstRoundTrip = std::max(worstRoundTrip, (c.lens.distort(n) - px).norm());
            }
        }
        QVERIFY2(worstCv < 1e-6, qPrintable(QString::number(worstCv)));
        QVERIFY2(worstRoundTrip < 1e-9, qPrintable(QString::number(worstRoundTrip)));
    }

    void backProjectionMeetsThePlane()
    {
        // A camera 4 m above the field looking straight down (R = diag(1, −1, −1)):
        // the centre pixel sees the point below it on every plane.
        vision::LensModel lens;
        lens.fx = lens.fy = 600.0;
        lens.cx = 389.5;
        lens.cy = 289.5;
        lens.k1 = -0.18;
        Eigen::Matrix3d R;
        R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
        const Eigen::Vector3d center(1.0, -0.5, 4.0);
        for (double h : {0.0, 0.0215, 0.15}) {
            const auto p = lens.backProject(R, center, {lens.cx, lens.cy}, h);
            QVERIFY(p.has_value());
            QVERIFY((*p - Eigen::Vector3d(1.0, -0.5, h)).norm() < 1e-12);
        }
        // A plane above the camera is not in front of it.
        QVERIFY(!lens.backProject(R, center, {lens.cx, lens.cy}, 5.0));
    }

    void simulatorCameraAndCalibrationAreOneModel()
    {
        sim::CameraIntrinsics k;
        k.width_px = 780;
        k.height_px = 580;
        k.fx_px = k.fy_px = 560.0;
        k.cx_px = 389.5;
        k.cy_px = 289.5;
        const sim::LensDistortion d;
        k.k1 = d.k1, k.k2 = d.k2, k.p1 = d.p1, k.p2 = d.p2, k.k3 = d.k3;
        const sim::CameraModel model = sim::CameraModel::overhead(k, {1.2, -0.4, 4.0}, 0.3, 0.01, -0.02);
        const vision::CameraCalibration calib = sim::SimCameraBridge::calibrationOf(0, model);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int i = 0; i < 500; ++i) {
            const Eigen::Vector2d px(u(rng) * 779.0, u(rng) * 579.0);
            const double h = 0.15 * u(rng);
            const auto a = model.backProject(px, h);
            const auto b = calib.pixelToField(px, h);
            QVERIFY(a && b);
            QVERIFY2((a->head<2>() - *b).norm() < 1e-9, qPrintable(QString::number((a->head<2>() - *b).norm())));
            const auto pa = model.project(*a);
            const auto pb = calib.fieldToPixel(*a);
            QVERIFY(pa && pb);
            QVERIFY((*pa - *pb).norm() < 1e-9);
            QVERIFY((*pa - px).norm() < 1e-6);
        }
    }
};

QTEST_APPLESS_MAIN(TestLensModel)
#include "tst_lensmodel.moc"
