#include "sim/camera/CameraModel.h"

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssl::sim {

namespace {

constexpr int kMinImageSize_px = 2;
// The model is trusted a little beyond the image border, so objects whose
// centre is just outside the image still get a valid pixel (partial draws).
constexpr double kValidRadiusMargin = 1.25;
constexpr int kMonotonicitySamples = 400;
constexpr int kNewtonPolishSteps = 3;

// The lens, in the one model vision's calibration uses too.
vision::LensModel lensOf(const CameraIntrinsics &k)
{
    vision::LensModel l;
    l.fx = k.fx_px, l.fy = k.fy_px, l.cx = k.cx_px, l.cy = k.cy_px;
    l.k1 = k.k1, l.k2 = k.k2, l.p1 = k.p1, l.p2 = k.p2, l.k3 = k.k3;
    return l;
}

} // namespace

CameraModel::CameraModel(const CameraIntrinsics &intrinsics, const Eigen::Matrix3d &worldToCamera,
                         const Eigen::Vector3d &translation)
    : m_k(intrinsics), m_lens(lensOf(intrinsics)), m_R(worldToCamera), m_t(translation)
{
    m_center = -m_R.transpose() * m_t;
    validate();
}

CameraModel CameraModel::overhead(const CameraIntrinsics &intrinsics, const Eigen::Vector3d &position_m,
                                  double yaw_rad, double tiltX_rad, double tiltY_rad)
{
    // Camera axes in the field frame for a straight-down view: x_c (image
    // right) along yaw, z_c (optical axis) down, y_c = z_c × x_c (image down).
    const Eigen::Vector3d xc(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
    const Eigen::Vector3d zc(0.0, 0.0, -1.0);
    const Eigen::Vector3d yc = zc.cross(xc);
    Eigen::Matrix3d cameraToWorld;
    cameraToWorld.col(0) = xc;
    cameraToWorld.col(1) = yc;
    cameraToWorld.col(2) = zc;
    // Mount error: rotate the camera about its own axes.
    const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(tiltX_rad, Eigen::Vector3d::UnitX())
                                  * Eigen::AngleAxisd(tiltY_rad, Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    const Eigen::Matrix3d R = (cameraToWorld * tilt).transpose();
    return CameraModel(intrinsics, R, -R * position_m);
}

void CameraModel::validate()
{
    const CameraIntrinsics &k = m_k;
    if (k.width_px < kMinImageSize_px || k.height_px < kMinImageSize_px)
        throw std::invalid_argument("camera resolution " + std::to_string(k.width_px) + "x"
                                    + std::to_string(k.height_px) + " is below 2x2");
    if (k.width_px % 2 != 0 || k.height_px % 2 != 0)
        throw std::invalid_argument("camera resolution " + std::to_string(k.width_px) + "x"
                                    + std::to_string(k.height_px)
                                    + " must be even in both directions (YUYV, Bayer)");
    if (!(k.fx_px > 0.0) || !(k.fy_px > 0.0) || !std::isfinite(k.fx_px) || !std::isfinite(k.fy_px))
        throw std::invalid_argument("camera focal lengths must be positive and finite");
    for (double c : {k.cx_px, k.cy_px, k.k1, k.k2, k.p1, k.p2, k.k3})
        if (!std::isfinite(c))
            throw std::invalid_argument("camera intrinsics must be finite");
    if (!m_R.allFinite() || !m_t.allFinite()
        || (m_R * m_R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6)
        throw std::invalid_argument("camera rotation must be a finite rotation matrix");

    // Undistorted radius of the image border (with the undistortion that
    // works for a sane lens), then require the radial map to be monotonic
    // up to a margin beyond it: otherwise projection would fold back.
    double borderRadius = 0.0;
    const int steps = 32;
    for (int i = 0; i <= steps; ++i) {
        const double s = double(i) / steps;
        const double u = s * (k.width_px - 1), v = s * (k.height_px - 1);
        for (const Eigen::Vector2d &p :
             {Eigen::Vector2d(u, 0.0), Eigen::Vector2d(u, k.height_px - 1.0), Eigen::Vector2d(0.0, v),
              Eigen::Vector2d(k.width_px - 1.0, v)}) {
            const Eigen::Vector2d n = undistortIterated(p);
            if (!n.allFinite())
                throw std::invalid_argument("camera distortion cannot be inverted at the image border");
            borderRadius = std::max(borderRadius, n.norm());
        }
    }
    m_maxRadius = kValidRadiusMargin * borderRadius;
    for (int i = 0; i <= kMonotonicitySamples; ++i) {
        const double r = m_maxRadius * i / kMonotonicitySamples;
        // Along every direction the distortion's Jacobian must stay invertible
        // with positive determinant (no fold).
        for (int a = 0; a < 8; ++a) {
            const double phi = a * M_PI / 4.0;
            const auto d = m_lens.distortNormalized({r * std::cos(phi), r * std::sin(phi)});
            if (!(d.jacobian.determinant() > 0.0))
                throw std::invalid_argument("camera distortion folds back inside the image "
                                            "(k1/k2/k3 too strong for this field of view)");
        }
    }
    // Every pixel must look down onto the field (so it meets each plane z = h
    // below the camera).
    for (const Eigen::Vector2d &p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(k.width_px - 1, 0),
                                     Eigen::Vector2d(0, k.height_px - 1),
                                     Eigen::Vector2d(k.width_px - 1, k.height_px - 1)}) {
        const Eigen::Vector2d n = undistortIterated(p);
        const Eigen::Vector3d d = m_R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
        if (!(d.z() < -1e-3))
            throw std::invalid_argument("camera does not look down onto the field with every pixel");
    }
}

cv::Matx33d CameraModel::cameraMatrix() const { return m_lens.cameraMatrix(); }

cv::Mat CameraModel::distCoeffs() const { return m_lens.distCoeffs(); }

cv::Vec3d CameraModel::rvec() const { return vision::LensModel::rodriguesOf(m_R); }

cv::Vec3d CameraModel::tvec() const { return {m_t.x(), m_t.y(), m_t.z()}; }

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d &n) const { return m_lens.distort(n); }

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d &p) const
{
    const Eigen::Vector3d c = m_R * p + m_t;
    if (!(c.z() > 1e-9) || !p.allFinite())
        return std::nullopt;
    const Eigen::Vector2d n(c.x() / c.z(), c.y() / c.z());
    if (n.norm() > m_maxRadius)
        return std::nullopt;
    return distort(n);
}

bool CameraModel::inImage(const Eigen::Vector2d &px) const
{
    // Pixel centres are at integers: the image spans [−0.5, size − 0.5).
    return px.x() >= -0.5 && px.y() >= -0.5 && px.x() < m_k.width_px - 0.5
           && px.y() < m_k.height_px - 0.5;
}

Eigen::Vector2d CameraModel::undistortIterated(const Eigen::Vector2d &pixel) const
{
    return m_lens.undistort(pixel);
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d &pixel) const
{
    return m_lens.undistort(pixel);
}

std::optional<Eigen::Vector3d> CameraModel::backProject(const Eigen::Vector2d &pixel, double height_m) const
{
    if (!(height_m < m_center.z()))
        return std::nullopt;
    return m_lens.backProject(m_R, m_center, pixel, height_m);
}

const cv::Mat &CameraModel::rayMap() const
{
    if (!m_rayMap.empty())
        return m_rayMap;
    const int w = m_k.width_px, h = m_k.height_px;
    cv::Mat pixels(w * h, 1, CV_64FC2);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
            pixels.at<cv::Vec2d>(v * w + u) = cv::Vec2d(u, v);
    cv::Mat normalized;
    cv::undistortPoints(pixels, normalized, cameraMatrix(), distCoeffs(), cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6));
    m_rayMap.create(h, w, CV_32FC2);
    const Eigen::Matrix3d Rt = m_R.transpose();
    for (int v = 0; v < h; ++v) {
        auto *row = m_rayMap.ptr<cv::Vec2f>(v);
        for (int u = 0; u < w; ++u) {
            const cv::Vec2d c = normalized.at<cv::Vec2d>(v * w + u);
            Eigen::Vector2d n(c[0], c[1]);
            const Eigen::Vector2d target((u - m_k.cx_px) / m_k.fx_px, (v - m_k.cy_px) / m_k.fy_px);
            for (int i = 0; i < kNewtonPolishSteps; ++i) {
                const auto d = m_lens.distortNormalized(n);
                n -= d.jacobian.inverse() * (d.value - target);
            }
            const Eigen::Vector3d d = Rt * Eigen::Vector3d(n.x(), n.y(), 1.0);
            row[u] = cv::Vec2f(float(d.x() / -d.z()), float(d.y() / -d.z()));
        }
    }
    return m_rayMap;
}

} // namespace ssl::sim
