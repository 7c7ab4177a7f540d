// Calibration against a known synthetic camera (the simulator's CameraModel,
// an independent implementation of the same OpenCV lens model): pixel ↔ field
// on planes of different heights, intrinsics from chessboard views,
// extrinsics from clicked field points, and the calibration file.
#include "sim/camera/CameraModel.h"
#include "sim/camera/CameraRig.h"
#include "vision/CalibrationFile.h"
#include "sim/camera/SimCameraBridge.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;
using namespace ssl::vision;

namespace {

sim::CameraModel thesisCamera()
{
    sim::CameraRig::Options o;
    o.width_px = 780;
    o.height_px = 580;
    return sim::CameraRig::thesisPair(FieldGeometry::divisionB(), o).camera(0);
}

} // namespace

class TstCameraCalibration : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void pixelToFieldInvertsTheCamera()
    {
        const sim::CameraModel model = thesisCamera();
        const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(0, model);
        double worst = 0.0;
        for (double h : {0.0, 0.0215, 0.15}) {
            for (double x = -4.0; x <= -0.2; x += 0.4) {
                for (double y = -3.0; y <= 3.0; y += 0.5) {
                    const Eigen::Vector3d p(x, y, h);
                    const auto px = model.project(p);
                    if (!px || !model.inImage(*px))
                        continue;
                    const auto back = calib.pixelToField(*px, h);
                    QVERIFY(back);
                    worst = std::max(worst, (*back - p.head<2>()).norm());
                    const auto fwd = calib.fieldToPixel(p);
                    QVERIFY(fwd);
                    QVERIFY((*fwd - *px).norm() < 1e-6);
                }
            }
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    }

    void parallaxIsCorrected()
    {
        // A robot top 0.15 m high at the image corner: mapping its pixel onto
        // the floor puts it 0.15/(4 − 0.15) of its horizontal distance from the
        // camera further out (similar triangles); on its own plane it is exact.
        const sim::CameraModel model = thesisCamera();
        const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(0, model);
        const Eigen::Vector3d top(-4.0, 2.8, 0.15);
        const auto px = model.project(top);
        QVERIFY(px && model.inImage(*px));
        const Eigen::Vector2d c = calib.cameraPosition().head<2>();
        const double H = calib.cameraPosition().z();
        const Eigen::Vector2d floor = *calib.pixelToField(*px, 0.0);
        const Eigen::Vector2d expected = c + (top.head<2>() - c) * H / (H - 0.15);
        QVERIFY((floor - expected).norm() < 1e-6);
        QVERIFY((floor - top.head<2>()).norm() > 0.1); // > 10 cm error without the correction
        QVERIFY((*calib.pixelToField(*px, 0.15) - top.head<2>()).norm() < 1e-6);
    }

    void chessboardRecoversIntrinsics()
    {
        const sim::CameraModel model = thesisCamera();
        const cv::Size board(9, 6);
        const double square = 0.12;
        std::vector<cv::Point3d> obj;
        for (int r = 0; r < board.height; ++r)
            for (int c = 0; c < board.width; ++c)
                obj.emplace_back(c * square, r * square, 0.0);
        // Board poses in front of the camera (camera frame), tilted different ways.
        std::vector<std::vector<cv::Point2f>> views;
        cv::RNG rng(11);
        for (int v = 0; v < 12; ++v) {
            const cv::Vec3d rvec(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3));
            const cv::Vec3d tvec(rng.uniform(-1.0, 0.0), rng.uniform(-0.7, 0.0), rng.uniform(1.0, 1.6));
            std::vector<cv::Point2d> px;
            cv::projectPoints(obj, rvec, tvec, model.cameraMatrix(), model.distCoeffs(), px);
            std::vector<cv::Point2f> pf;
            for (const auto &p : px)
                pf.emplace_back(float(p.x + rng.gaussian(0.05)), float(p.y + rng.gaussian(0.05)));
            views.push_back(pf);
        }
        QString error;
        const auto fit = CameraCalibration::calibrateFromCorners(views, board, square, cv::Size(780, 580), &error);
        QVERIFY2(fit, qPrintable(error));
        const auto &k = fit->intrinsics;
        const auto &truth = model.intrinsics();
        qInfo("fx %.2f (true %.2f), cx %.2f (%.2f), k1 %.4f (%.4f), rms %.3f px", k.fx, truth.fx_px, k.cx, truth.cx_px,
              k.k1, truth.k1, fit->rms_px);
        QVERIFY(std::abs(k.fx / truth.fx_px - 1.0) < 0.01);
        QVERIFY(std::abs(k.fy / truth.fy_px - 1.0) < 0.01);
        QVERIFY(std::abs(k.cx - truth.cx_px) < 3.0);
        QVERIFY(std::abs(k.cy - truth.cy_px) < 3.0);
        QVERIFY(std::abs(k.k1 - truth.k1) < 0.02);
        QVERIFY(fit->rms_px < 0.2); // the added noise is 0.05 px per coordinate
        QVERIFY(!CameraCalibration::calibrateFromCorners({views[0], views[1]}, board, square, cv::Size(780, 580), &error));
        QVERIFY(error.contains(QStringLiteral("at least 3")));
    }

    void findsARenderedChessboard()
    {
        cv::Mat img(300, 400, CV_8UC3, cv::Scalar(255, 255, 255));
        const int s = 30;
        for (int r = 0; r < 7; ++r)
            for (int c = 0; c < 10; ++c)
                if ((r + c) % 2 == 0)
                    cv::rectangle(img, cv::Rect(50 + c * s, 40 + r * s, s, s), cv::Scalar(0, 0, 0), cv::FILLED);
        std::vector<cv::Point2f> corners;
        QVERIFY(CameraCalibration::findChessboard(img, cv::Size(9, 6), corners));
        QCOMPARE(int(corners.size()), 54);
        // Inner corners lie on the square grid, half a pixel off the drawn edge (pixel centres).
        for (const auto &p : corners) {
            const double gx = (p.x - 50 + 0.5) / s, gy = (p.y - 40 + 0.5) / s;
            QVERIFY(std::abs(gx - std::round(gx)) < 0.05 && std::abs(gy - std::round(gy)) < 0.05);
        }
    }

    void extrinsicsFromClickedFieldPoints()
    {
        const sim::CameraModel model = thesisCamera();
        CameraCalibration truth = sim::SimCameraBridge::calibrationOf(0, model);
        CameraCalibration calib(0, truth.intrinsics()); // lens known, pose not
        QVERIFY(!calib.isValid());
        QVERIFY(!calib.pixelToField({100, 100}, 0.0));
        // Field markings a user would click: corners of the half, defence area, centre.
        const std::vector<Eigen::Vector3d> field{{-4.5, -3.0, 0}, {-4.5, 3.0, 0}, {0.0, -3.0, 0}, {0.0, 3.0, 0},
                                                 {-3.5, -1.0, 0}, {-3.5, 1.0, 0}, {-0.5, 0.0, 0}};
        std::vector<Eigen::Vector2d> pixels;
        cv::RNG rng(2);
        for (const auto &p : field)
            pixels.push_back(*model.project(p) + Eigen::Vector2d(rng.gaussian(0.3), rng.gaussian(0.3)));
        QString error;
        const auto rms = calib.fitExtrinsics(field, pixels, &error);
        QVERIFY2(rms, qPrintable(error));
        QVERIFY(*rms < 1.0);
        QVERIFY((calib.cameraPosition() - model.position()).norm() < 0.03);
        // Clicking 0.3 px off moves a field point by well under a centimetre.
        const auto p = calib.pixelToField(*model.project({-2.0, 1.0, 0.15}), 0.15);
        QVERIFY(p && (*p - Eigen::Vector2d(-2.0, 1.0)).norm() < 0.01);
        QVERIFY(!calib.fitExtrinsics({field.begin(), field.begin() + 3}, {pixels.begin(), pixels.begin() + 3}, &error));
        QVERIFY(error.contains(QStringLiteral("at least 4")));
        CameraCalibration none;
        QVERIFY(!none.fitExtrinsics(field, pixels, &error));
        QVERIFY(error.contains(QStringLiteral("no intrinsics")));
    }

    void fileRoundTripAndErrors()
    {
        const CameraCalibration calib = sim::SimCameraBridge::calibrationOf(3, thesisCamera());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cam3.json"));
        QCOMPARE(CalibrationFile::save(calib, path), QString());
        const CalibrationLoad back = CalibrationFile::load(path);
        QVERIFY2(back.calibration, qPrintable(back.error));
        QCOMPARE(back.calibration->cameraId(), 3);
        QVERIFY(back.calibration->isValid());
        const Eigen::Vector2d px(123.4, 456.7);
        QVERIFY((*back.calibration->pixelToField(px, 0.15) - *calib.pixelToField(px, 0.15)).norm() < 1e-9);

        QByteArray text = CalibrationFile::serialize(calib);
        auto expectError = [](const QByteArray &json, const char *what) {
            const CalibrationLoad l = CalibrationFile::parse(json, QStringLiteral("c.json"));
            QVERIFY(!l.calibration);
            QVERIFY2(l.error.contains(QLatin1String(what)), qPrintable(l.error));
        };
        expectError(QByteArray(text).replace("\"fx_px\"", "\"fx\""), "intrinsics.fx: unknown key");
        expectError(QByteArray(text).replace("\"camera_id\": 3", "\"camera_id\": -1"), "camera_id: -1 is out of range");
        expectError(QByteArray(text).replace("\"width_px\": 780", "\"width_px\": \"780\""), "image.width_px: must be a number");
        expectError(QByteArray(text).replace("\"format\": \"ssl-station camera calibration\"", "\"format\": \"x\""), "format: must be");
        // Without extrinsics: intrinsics only.
        QJsonObject o = QJsonDocument::fromJson(text).object();
        o.remove(QStringLiteral("extrinsics"));
        const CalibrationLoad lensOnly = CalibrationFile::parse(QJsonDocument(o).toJson(), QStringLiteral("c.json"));
        QVERIFY(lensOnly.calibration && lensOnly.calibration->hasIntrinsics() && !lensOnly.calibration->hasExtrinsics());
    }
};

QTEST_GUILESS_MAIN(TstCameraCalibration)
#include "tst_cameracalibration.moc"
