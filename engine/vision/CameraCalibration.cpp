#include "vision/CameraCalibration.h"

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
    cv::Matx33d R;
    cv::Rodrigues(m_rvec, R);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            m_R(i, j) = R(i, j);
        m_t(i) = m_tvec[i];
    }
    m_center = -m_R.transpose() * m_t;
}

cv::Matx33d CameraCalibration::cameraMatrix() const
{
    return {m_k.fx, 0.0, m_k.cx, 0.0, m_k.fy, m_k.cy, 0.0, 0.0, 1.0};
}

cv::Mat CameraCalibration::distCoeffs() const
{
    return (cv::Mat_<double>(1, 5) << m_k.k1, m_k.k2, m_k.p1, m_k.p2, m_k.k3);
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
    const double x = n.x(), y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (m_k.k1 + r2 * (m_k.k2 + r2 * m_k.k3));
    const double xd = x * radial + 2.0 * m_k.p1 * x * y + m_k.p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + m_k.p1 * (r2 + 2.0 * y * y) + 2.0 * m_k.p2 * x * y;
    return {m_k.fx * xd + m_k.cx, m_k.fy * yd + m_k.cy};
}

Eigen::Vector2d CameraCalibration::undistort(const Eigen::Vector2d &pixel) const
{
    const double xd = (pixel.x() - m_k.cx) / m_k.fx, yd = (pixel.y() - m_k.cy) / m_k.fy;
    double x = xd, y = yd;
    for (int i = 0; i < 20; ++i) { // fixed point, as cv::undistortPoints
        const double r2 = x * x + y * y;
        const double radial = 1.0 + r2 * (m_k.k1 + r2 * (m_k.k2 + r2 * m_k.k3));
        const double dx = 2.0 * m_k.p1 * x * y + m_k.p2 * (r2 + 2.0 * x * x);
        const double dy = m_k.p1 * (r2 + 2.0 * y * y) + 2.0 * m_k.p2 * x * y;
        x = (xd - dx) / radial;
        y = (yd - dy) / radial;
    }
    // Newton on the forward model with a numeric Jacobian polishes the rest.
    Eigen::Vector2d n(x, y);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d f = distort(n) - pixel;
        if (f.norm() < 1e-10)
            break;
        constexpr double h = 1e-7;
        Eigen::Matrix2d J;
        J.col(0) = (distort(n + Eigen::Vector2d(h, 0.0)) - distort(n - Eigen::Vector2d(h, 0.0))) / (2 * h);
        J.col(1) = (distort(n + Eigen::Vector2d(0.0, h)) - distort(n - Eigen::Vector2d(0.0, h))) / (2 * h);
        n -= J.inverse() * f;
    }
    return n;
}

std::optional<Eigen::Vector2d> CameraCalibration::pixelToField(const Eigen::Vector2d &pixel, double height_m) const
{
    if (!isValid())
        return std::nullopt;
    const Eigen::Vector2d n = undistort(pixel);
    const Eigen::Vector3d dir = m_R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0); // ray in the field frame
    if (std::abs(dir.z()) < 1e-12)
        return std::nullopt;
    const double s = (height_m - m_center.z()) / dir.z();
    if (!(s > 0.0))
        return std::nullopt;
    const Eigen::Vector3d p = m_center + s * dir;
    return Eigen::Vector2d(p.x(), p.y());
}

std::optional<Eigen::Vector2d> CameraCalibration::fieldToPixel(const Eigen::Vector3d &point_m) const
{
    if (!isValid())
        return std::nullopt;
    const Eigen::Vector3d c = m_R * point_m + m_t;
    if (!(c.z() > 1e-9))
        return std::nullopt;
    return distort({c.x() / c.z(), c.y() / c.z()});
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
