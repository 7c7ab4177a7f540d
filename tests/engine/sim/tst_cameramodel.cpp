// The camera model against OpenCV (cv::projectPoints, cv::undistortPoints)
// and hand formulas; the default rig's coverage of the field.
#include "sim/camera/CameraModel.h"
#include "sim/camera/CameraRig.h"

#include <QtTest>

#include <opencv2/calib3d.hpp>

#include <cmath>

using namespace ssl;
using namespace ssl::sim;

namespace {

cv::Point2d cvProject(const CameraModel &m, const Eigen::Vector3d &p)
{
    std::vector<cv::Point3d> obj{{p.x(), p.y(), p.z()}};
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, m.rvec(), m.tvec(), m.cameraMatrix(), m.distCoeffs(), img);
    return img[0];
}

std::vector<CameraRig> rigs()
{
    std::vector<CameraRig> out;
    for (const FieldGeometry &f : {FieldGeometry::thesis(), FieldGeometry::divisionB(), FieldGeometry::divisionA()}) {
        for (auto res : {std::pair<int, int>{780, 580}, std::pair<int, int>{1280, 1024}}) {
            CameraRig::Options o;
            o.width_px = res.first;
            o.height_px = res.second;
            out.push_back(CameraRig::thesisPair(f, o));
        }
    }
    return out;
}

} // namespace

class TestCameraModel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void projectionMatchesCvProjectPoints()
    {
        double worst = 0.0;
        int checked = 0;
        for (const CameraRig &rig : rigs()) {
            for (const auto &cam : rig.cameras()) {
                for (double h : {0.0, 0.0215, 0.15, 0.6}) {
                    for (double x = -6.0; x <= 6.0; x += 0.37) {
                        for (double y = -4.5; y <= 4.5; y += 0.41) {
                            const Eigen::Vector3d p(x, y, h);
                            const auto px = cam.model.project(p);
                            if (!px)
                                continue;
                            const cv::Point2d ref = cvProject(cam.model, p);
                            worst = std::max(worst, std::hypot(px->x() - ref.x, px->y() - ref.y));
                            ++checked;
                        }
                    }
                }
            }
        }
        qInfo("projection vs cv::projectPoints: %d points, worst %.3g px", checked, worst);
        QVERIFY(checked > 5000);
        QVERIFY2(worst < 1e-7, qPrintable(QString("worst %1 px").arg(worst)));
    }

    void distortionRoundTripsThroughUndistortPoints()
    {
        // Pixel → cv::undistortPoints (the model's undistort) → forward model
        // and cv::projectPoints → pixel, over the whole image.
        double worst = 0.0, worstCv = 0.0;
        for (const CameraRig &rig : rigs()) {
            const CameraModel &m = rig.camera(0);
            for (int v = 0; v < m.height(); v += 23) {
                for (int u = 0; u < m.width(); u += 19) {
                    for (const Eigen::Vector2d &px : {Eigen::Vector2d(u, v), Eigen::Vector2d(m.width() - 1, v),
                                                     Eigen::Vector2d(u, m.height() - 1)}) {
                        const Eigen::Vector2d n = m.undistort(px);
                        worst = std::max(worst, (m.distort(n) - px).norm());
                        // The same through OpenCV alone: normalised point → camera ray → field point.
                        const auto field = m.backProject(px, 0.15);
                        QVERIFY(field);
                        QCOMPARE(field->z(), 0.15);
                        const cv::Point2d ref = cvProject(m, *field);
                        worstCv = std::max(worstCv, std::hypot(ref.x - px.x(), ref.y - px.y()));
                    }
                }
            }
        }
        qInfo("undistort round trip: worst %.3g px (model), %.3g px (back-projection + cv::projectPoints)", worst, worstCv);
        QVERIFY2(worst < 1e-6, qPrintable(QString("worst %1 px").arg(worst)));
        QVERIFY2(worstCv < 1e-6, qPrintable(QString("worst %1 px").arg(worstCv)));
    }

    void plainUndistortPointsAgreesInTheCentre()
    {
        // OpenCV's default undistortPoints (5 iterations) on its own, near the
        // principal point where it converges, agrees with the model.
        const CameraModel &m = CameraRig::thesisPair(FieldGeometry::divisionB()).camera(1);
        std::vector<cv::Point2d> src, dst;
        for (int i = -5; i <= 5; ++i)
            src.emplace_back(m.intrinsics().cx_px + 20.0 * i, m.intrinsics().cy_px - 15.0 * i);
        cv::undistortPoints(src, dst, m.cameraMatrix(), m.distCoeffs());
        for (size_t i = 0; i < src.size(); ++i) {
            const Eigen::Vector2d n = m.undistort({src[i].x, src[i].y});
            QVERIFY(std::abs(n.x() - dst[i].x) < 1e-6 && std::abs(n.y() - dst[i].y) < 1e-6);
        }
    }

    void rayMapMeetsPlanesWhereBackProjectionDoes()
    {
        const CameraModel m = CameraRig::thesisPair(FieldGeometry::divisionB()).camera(0);
        const cv::Mat &rays = m.rayMap();
        QCOMPARE(rays.type(), CV_32FC2);
        QCOMPARE(rays.cols, m.width());
        double worst = 0.0;
        for (int v = 0; v < m.height(); v += 97) {
            for (int u = 0; u < m.width(); u += 101) {
                for (double h : {0.0, 0.15}) {
                    const auto ref = m.backProject({u, v}, h);
                    QVERIFY(ref);
                    const cv::Vec2f a = rays.at<cv::Vec2f>(v, u);
                    const Eigen::Vector2d p = m.position().head<2>() + (m.position().z() - h) * Eigen::Vector2d(a[0], a[1]);
                    worst = std::max(worst, (p - ref->head<2>()).norm());
                }
            }
        }
        QVERIFY2(worst < 5e-6, qPrintable(QString("worst %1 m").arg(worst)));
    }

    void overheadCameraByHand()
    {
        // Straight down from 4 m, image right along +y: the nadir is the
        // principal point; 1 m along +y is x_n = 0.25 on the image axis,
        // distorted by hand: x_d = x (1 + k1 x² + k2 x⁴) + 3 p2 x².
        CameraIntrinsics k;
        k.width_px = 1280;
        k.height_px = 1024;
        k.fx_px = k.fy_px = 900.0;
        k.cx_px = 640.0;
        k.cy_px = 500.0;
        k.k1 = -0.2;
        k.k2 = 0.04;
        k.p1 = 1e-3;
        k.p2 = -2e-3;
        const CameraModel m = CameraModel::overhead(k, {1.0, -0.5, 4.0}, M_PI / 2.0);
        QVERIFY((m.position() - Eigen::Vector3d(1.0, -0.5, 4.0)).norm() < 1e-12);
        const auto c = m.project({1.0, -0.5, 0.0});
        QVERIFY(c && (*c - Eigen::Vector2d(640.0, 500.0)).norm() < 1e-9);
        const double x = 0.25;
        const double xd = x * (1.0 - 0.2 * x * x + 0.04 * x * x * x * x) + 3.0 * -2e-3 * x * x;
        const double yd = 1e-3 * x * x; // p1 (r² + 2y²) with y = 0
        const auto p = m.project({1.0, 0.5, 0.0});
        QVERIFY(p);
        QVERIFY(std::abs(p->x() - (640.0 + 900.0 * xd)) < 1e-9);
        QVERIFY(std::abs(p->y() - (500.0 + 900.0 * yd)) < 1e-9);
        // Image down is +x.
        const auto q = m.project({1.4, -0.5, 0.0});
        QVERIFY(q && q->y() > 500.0 + 50.0 && std::abs(q->x() - 640.0) < 5.0);
        // Parallax: a point 0.15 m up lies farther from the principal point by
        // the factor 4 / 3.85 (before distortion).
        const auto up = m.project({1.0, 0.5, 0.15});
        const double xu = 1.0 / 3.85;
        const double xud = xu * (1.0 - 0.2 * xu * xu + 0.04 * std::pow(xu, 4)) + 3.0 * -2e-3 * xu * xu;
        QVERIFY(up && std::abs(up->x() - (640.0 + 900.0 * xud)) < 1e-9);
    }

    void badModelsAreRefused()
    {
        CameraIntrinsics k;
        const Eigen::Vector3d pos(0.0, 0.0, 4.0);
        CameraIntrinsics odd = k;
        odd.width_px = 781;
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(odd, pos, 0.0), std::invalid_argument);
        CameraIntrinsics tiny = k;
        tiny.width_px = tiny.height_px = 0;
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(tiny, pos, 0.0), std::invalid_argument);
        CameraIntrinsics noFocal = k;
        noFocal.fx_px = 0.0;
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(noFocal, pos, 0.0), std::invalid_argument);
        CameraIntrinsics nan = k;
        nan.k1 = std::nan("");
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(nan, pos, 0.0), std::invalid_argument);
        CameraIntrinsics folding = k;
        folding.fx_px = folding.fy_px = 500.0;
        folding.k1 = -0.6; // dr_d/dr = 1 − 1.8 r² turns negative at r = 0.75
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(folding, pos, 0.0), std::invalid_argument);
        // Tilted towards the horizon: the top rows see the sky.
        QVERIFY_EXCEPTION_THROWN(CameraModel::overhead(k, pos, 0.0, 1.3), std::invalid_argument);
        // A sane 2×2 camera is fine.
        CameraIntrinsics two = k;
        two.width_px = two.height_px = 2;
        two.cx_px = two.cy_px = 0.5;
        two.fx_px = two.fy_px = 2.0;
        const CameraModel m = CameraModel::overhead(two, pos, 0.0);
        QVERIFY(m.project({0.0, 0.0, 0.0}));
        // Behind the camera, far outside the lens's valid field: no pixel.
        QVERIFY(!m.project({0.0, 0.0, 5.0}));
        QVERIFY(!m.project({100.0, 0.0, 0.0}));
        QVERIFY(!m.backProject({0.5, 0.5}, 4.5));
    }

    void thesisPairCoversEachHalfWithOverlap()
    {
        for (const FieldGeometry &f : {FieldGeometry::thesis(), FieldGeometry::divisionB()}) {
            for (auto res : {std::pair<int, int>{780, 580}, std::pair<int, int>{1280, 1024}}) {
                CameraRig::Options o;
                o.width_px = res.first;
                o.height_px = res.second;
                const CameraRig rig = CameraRig::thesisPair(f, o);
                QCOMPARE(rig.size(), 2);
                QCOMPARE(rig.frameRate_hz(), 60.0);
                for (const auto &cam : rig.cameras()) {
                    QVERIFY(std::abs(cam.model.position().z() - 4.0) < 1e-9);
                    const double side = cam.model.position().x() < 0.0 ? -1.0 : 1.0;
                    // Its half wall to wall, plus the overlap strip beyond the halfway line.
                    for (double x = -0.5 * o.overlap_m; x <= f.wallX(); x += 0.05) {
                        for (double y = -f.wallY(); y <= f.wallY(); y += 0.05) {
                            const auto px = cam.model.project({side * x, y, 0.0});
                            QVERIFY2(px && cam.model.inImage(*px),
                                     qPrintable(QString("%1: (%2, %3) not seen").arg(f.name).arg(side * x).arg(y)));
                        }
                    }
                }
            }
        }
    }

    void rigOptionsAreChecked()
    {
        CameraRig rig = CameraRig::thesisPair(FieldGeometry::divisionB());
        rig.setFrameRate(120.0);
        QCOMPARE(rig.framePeriod_s(), 1.0 / 120.0);
        QVERIFY_EXCEPTION_THROWN(rig.setFrameRate(0.0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(rig.camera(7), std::out_of_range);
        QVERIFY_EXCEPTION_THROWN(rig.addCamera(0, rig.camera(1)), std::invalid_argument);
        CameraRig::Options bad;
        bad.mountHeight_m = 0.0;
        QVERIFY_EXCEPTION_THROWN(CameraRig::thesisPair(FieldGeometry::divisionB(), bad), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(CameraRig::overheadGrid(FieldGeometry::divisionB(), 0, 1, {}), std::invalid_argument);
        const CameraRig four = CameraRig::overheadGrid(FieldGeometry::divisionA(), 2, 2, {});
        QCOMPARE(four.size(), 4);
    }
};

QTEST_APPLESS_MAIN(TestCameraModel)
#include "tst_cameramodel.moc"
