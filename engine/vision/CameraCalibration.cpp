#include "vision/CameraCalibration.h"

#include "vision/LensModel.h"

#include <Eigen/LU>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace ssl::vision {

CameraCalibration::CameraCalibration(int cameraId, const Intrinsics &intrinsics, const cv::Vec3d &rvec,
                                     const cv::Vec3d &tvec)
    : m_id(cameraId), m_k(intrinsics), m_hasPose(true), m_rvec(rvec), m_tvec(tvec)
{
    updatePose();
}

void CameraCalibration::updatePose()
{
    m_R = LensModel::rotationOf(m_rvec);
    for (int i = 0; i < 3; ++i)
        m_t(i) = m_tvec[i];
    m_center = -m_R.transpose() * m_t;
}

LensModel CameraCalibration::lens() const
{
    LensModel l;
    l.fx = m_k.fx, l.fy = m_k.fy, l.cx = m_k.cx, l.cy = m_k.cy;
    l.k1 = m_k.k1, l.k2 = m_k.k2, l.p1 = m_k.p1, l.p2 = m_k.p2, l.k3 = m_k.k3;
    return l;
}

cv::Matx33d CameraCalibration::cameraMatrix() const
{
    return lens().cameraMatrix();
}

cv::Mat CameraCalibration::distCoeffs() const
{
    return lens().distCoeffs();
}

std::optional<CameraCalibration::ChessboardFit>
CameraCalibration::calibrateFromCorners(const std::vector<std::vector<cv::Point2f>> &views, cv::Size boardSize,
                                        double square_m, cv::Size imageSize, QString *error)
{
    std::vector<cv::Point3f> board;
    for (int r = 0; r < boardSize.height; ++r)
        for (int c = 0; c < boardSize.width; ++c)
            board.emplace_back(float(c * square_m), float(r * square_m), 0.f);
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<std::vector<cv::Point2f>> imagePoints;
    for (const auto &v : views) {
        if (v.size() != board.size())
            continue;
        objectPoints.push_back(board);
        imagePoints.push_back(v);
    }
    if (objectPoints.size() < 3) {
        if (error)
            *error = QStringLiteral("need at least 3 chessboard views with all %1 × %2 corners (have %3)")
                         .arg(boardSize.width)
                         .arg(boardSize.height)
                         .arg(objectPoints.size());
        return std::nullopt;
    }
    cv::Mat K, D;
    std::vector<cv::Mat> rvecs, tvecs;
    double rms = 0.0;
    try {
        rms = cv::calibrateCamera(objectPoints, imagePoints, imageSize, K, D, rvecs, tvecs);
    } catch (const cv::Exception &e) {
        if (error)
            *error = QStringLiteral("calibrateCamera failed: %1").arg(QString::fromStdString(e.msg));
        return std::nullopt;
    }
    ChessboardFit fit;
    fit.rms_px = rms;
    fit.views = static_cast<int>(objectPoints.size());
    Intrinsics &k = fit.intrinsics;
    k.width_px = imageSize.width;
    k.height_px = imageSize.height;
    k.fx = K.at<double>(0, 0);
    k.fy = K.at<double>(1, 1);
    k.cx = K.at<double>(0, 2);
    k.cy = K.at<double>(1, 2);
    const double *d = D.ptr<double>(0);
    k.k1 = d[0], k.k2 = d[1], k.p1 = d[2], k.p2 = d[3], k.k3 = D.total() > 4 ? d[4] : 0.0;
    return fit;
}

bool CameraCalibration::findChessboard(const cv::Mat &image, cv::Size boardSize, std::vector<cv::Point2f> &corners)
{
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else
        grey = image;
    if (!cv::findChessboardCorners(grey, boardSize, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        return false;
    cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
    return true;
}

std::optional<double> CameraCalibration::fitExtrinsics(const std::vector<Eigen::Vector3d> &field,
                                                       const std::vector<Eigen::Vector2d> &pixels, QString *error)
{
    auto fail = [&](const QString &message) -> std::optional<double> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (!hasIntrinsics())
        return fail(QStringLiteral("no intrinsics: calibrate the lens or load a calibration file first"));
    if (field.size() != pixels.size())
        return fail(QStringLiteral("%1 field points but %2 pixels").arg(field.size()).arg(pixels.size()));
    if (field.size() < 4)
        return fail(QStringLiteral("need at least 4 field points (have %1)").arg(field.size()));
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    for (std::size_t i = 0; i < field.size(); ++i) {
        obj.emplace_back(field[i].x(), field[i].y(), field[i].z());
        img.emplace_back(pixels[i].x(), pixels[i].y());
    }
    cv::Mat rvec, tvec;
    bool ok = false;
    try {
        // A planar set needs a good start: IPPE for coplanar points, then the iterative refinement.
        bool planar = true;
        for (const auto &p : field)
            planar = planar && std::abs(p.z() - field.front().z()) < 1e-9;
        ok = cv::solvePnP(obj, img, cv::Mat(cameraMatrix()), distCoeffs(), rvec, tvec, false,
                          planar ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_ITERATIVE);
        if (ok)
            ok = cv::solvePnP(obj, img, cv::Mat(cameraMatrix()), distCoeffs(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
    } catch (const cv::Exception &e) {
        return fail(QStringLiteral("solvePnP failed: %1").arg(QString::fromStdString(e.msg)));
    }
    if (!ok)
        return fail(QStringLiteral("solvePnP found no pose (are the points in a line?)"));
    const cv::Vec3d r(rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2));
    const cv::Vec3d t(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
    if (!std::isfinite(cv::norm(r)) || !std::isfinite(cv::norm(t)))
        return fail(QStringLiteral("solvePnP returned a non-finite pose"));
    std::vector<cv::Point2d> projected;
    cv::projectPoints(obj, rvec, tvec, cv::Mat(cameraMatrix()), distCoeffs(), projected);
    double sum = 0.0;
    for (std::size_t i = 0; i < img.size(); ++i)
        sum += std::pow(cv::norm(projected[i] - img[i]), 2);
    m_rvec = r;
    m_tvec = t;
    m_hasPose = true;
    updatePose();
    return std::sqrt(sum / double(img.size()));
}

Eigen::Vector2d CameraCalibration::distort(const Eigen::Vector2d &n) const
{
    return lens().distort(n);
}

Eigen::Vector2d CameraCalibration::undistort(const Eigen::Vector2d &pixel) const
{
    return lens().undistort(pixel);
}

std::optional<Eigen::Vector2d> CameraCalibration::pixelToField(const Eigen::Vector2d &pixel, double height_m) const
{
    if (!isValid())
        return std::nullopt;
    const std::optional<Eigen::Vector3d> p = lens().backProject(m_R, m_center, pixel, height_m);
    if (!p)
        return std::nullopt;
    return Eigen::Vector2d(p->x(), p->y());
}

std::optional<Eigen::Vector2d> CameraCalibration::fieldToPixel(const Eigen::Vector3d &point_m) const
{
    if (!isValid())
        return std::nullopt;
    return lens().project(m_R, m_t, point_m);
}

double CameraCalibration::pixelFootprint_m2(const Eigen::Vector2d &pixel, double height_m) const
{
    const auto p0 = pixelToField(pixel, height_m);
    const auto pu = pixelToField(pixel + Eigen::Vector2d(1.0, 0.0), height_m);
    const auto pv = pixelToField(pixel + Eigen::Vector2d(0.0, 1.0), height_m);
    if (!p0 || !pu || !pv)
        return 0.0;
    const Eigen::Vector2d a = *pu - *p0, b = *pv - *p0;
    return std::abs(a.x() * b.y() - a.y() * b.x());
}

} // namespace ssl::vision
