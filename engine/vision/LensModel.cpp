#include "vision/LensModel.h"

#include <Eigen/LU>
#include <opencv2/calib3d.hpp>

#include <cmath>

namespace ssl::vision {

namespace {
// cv::undistortPoints' default fixed-point iterations; ours stops earlier
// once a step changes less than kFixedPointEps.
constexpr int kFixedPointIterations = 20;
constexpr double kFixedPointEps = 1e-14;
constexpr int kNewtonSteps = 5;
constexpr double kNewtonEps = 1e-15; // normalised units
constexpr double kMinDeterminant = 1e-12;
constexpr double kMinDepth = 1e-9;
} // namespace

LensModel::Distorted LensModel::distortNormalized(const Eigen::Vector2d &n) const
{
    const double x = n.x(), y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double g = 2.0 * k1 + r2 * (4.0 * k2 + 6.0 * k3 * r2); // d radial / d(r²) · 2
    Distorted d;
    d.value = {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
               y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
    d.jacobian << radial + g * x * x + 2.0 * p1 * y + 6.0 * p2 * x, g * x * y + 2.0 * p1 * x + 2.0 * p2 * y,
        g * x * y + 2.0 * p1 * x + 2.0 * p2 * y, radial + g * y * y + 6.0 * p1 * y + 2.0 * p2 * x;
    return d;
}

Eigen::Vector2d LensModel::distort(const Eigen::Vector2d &n) const
{
    const Eigen::Vector2d d = distortNormalized(n).value;
    return {fx * d.x() + cx, fy * d.y() + cy};
}

Eigen::Vector2d LensModel::undistort(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d target((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
    double x = target.x(), y = target.y();
    for (int i = 0; i < kFixedPointIterations; ++i) { // cv::undistortPoints' iteration
        const double r2 = x * x + y * y;
        const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
        const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
        const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
        const double nx = (target.x() - dx) / radial, ny = (target.y() - dy) / radial;
        const bool done = std::abs(nx - x) < kFixedPointEps && std::abs(ny - y) < kFixedPointEps;
        x = nx;
        y = ny;
        if (done || !std::isfinite(x) || !std::isfinite(y))
            break;
    }
    Eigen::Vector2d n(x, y);
    for (int i = 0; i < kNewtonSteps && n.allFinite(); ++i) {
        const Distorted d = distortNormalized(n);
        const Eigen::Vector2d f = d.value - target;
        if (f.norm() < kNewtonEps)
            break;
        if (!(std::abs(d.jacobian.determinant()) > kMinDeterminant))
            break;
        n -= d.jacobian.inverse() * f;
    }
    return n;
}

std::optional<Eigen::Vector2d> LensModel::projectCamera(const Eigen::Vector3d &c) const
{
    if (!(c.z() > kMinDepth) || !c.allFinite())
        return std::nullopt;
    return distort({c.x() / c.z(), c.y() / c.z()});
}

std::optional<Eigen::Vector3d> LensModel::backProject(const Eigen::Matrix3d &R, const Eigen::Vector3d &center,
                                                      const Eigen::Vector2d &pixel, double height_m) const
{
    if (!pixel.allFinite() || !std::isfinite(height_m))
        return std::nullopt;
    const Eigen::Vector2d n = undistort(pixel);
    if (!n.allFinite())
        return std::nullopt;
    const Eigen::Vector3d dir = R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0); // the ray in the field frame
    if (std::abs(dir.z()) < kMinDeterminant)
        return std::nullopt;
    const double s = (height_m - center.z()) / dir.z();
    if (!(s > 0.0))
        return std::nullopt;
    return center + s * dir;
}

Eigen::Matrix3d LensModel::rotationOf(const cv::Vec3d &rvec)
{
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    Eigen::Matrix3d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = R(i, j);
    return out;
}

cv::Vec3d LensModel::rodriguesOf(const Eigen::Matrix3d &R)
{
    cv::Matx33d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = R(i, j);
    cv::Vec3d rv;
    cv::Rodrigues(m, rv);
    return rv;
}

} // namespace ssl::vision
