#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>

namespace ssl::vision {

// The one camera model of the station — pinhole intrinsics with OpenCV's
// 5-coefficient lens distortion (k1 k2 p1 p2 k3, the model of
// cv::projectPoints / cv::calibrateCamera / cv::undistortPoints) and a pose
// X_cam = R · X_field + t. Used by vision's calibration (CameraCalibration)
// and the simulator's camera (sim::CameraModel) alike, so the camera that
// renders and the vision that measures cannot disagree. Pixel (0, 0) is the
// centre of the top-left pixel, as in OpenCV.
struct LensModel
{
    double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
    double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

    struct Distorted
    {
        Eigen::Vector2d value;    // distorted normalised coordinates
        Eigen::Matrix2d jacobian; // d value / d normalised
    };
    // The lens alone on normalised coordinates (x/z, y/z), with its Jacobian.
    Distorted distortNormalized(const Eigen::Vector2d &normalized) const;
    // Normalised coordinates → pixel.
    Eigen::Vector2d distort(const Eigen::Vector2d &normalized) const;
    // Pixel → undistorted normalised coordinates: cv::undistortPoints' fixed
    // point, then Newton on the forward model (its fixed point converges
    // slowly in the corners of a wide-angle lens); exact to ~1e-12 where the
    // lens does not fold back. Not finite where it cannot be inverted.
    Eigen::Vector2d undistort(const Eigen::Vector2d &pixel) const;

    // Pixel of a point in the camera frame; nullopt behind the camera.
    std::optional<Eigen::Vector2d> projectCamera(const Eigen::Vector3d &cameraPoint) const;
    // Pixel of a field point seen by a camera at pose (R, t).
    std::optional<Eigen::Vector2d> project(const Eigen::Matrix3d &R, const Eigen::Vector3d &t,
                                           const Eigen::Vector3d &fieldPoint) const
    {
        return projectCamera(R * fieldPoint + t);
    }
    // Where the ray of a pixel meets the plane z = height (field frame) for
    // a camera at pose R with optical centre `center`; nullopt when it does
    // not meet it in front of the camera.
    std::optional<Eigen::Vector3d> backProject(const Eigen::Matrix3d &R, const Eigen::Vector3d &center,
                                               const Eigen::Vector2d &pixel, double height_m) const;

    // OpenCV views.
    cv::Matx33d cameraMatrix() const { return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0}; }
    cv::Mat distCoeffs() const { return (cv::Mat_<double>(1, 5) << k1, k2, p1, p2, k3); } // 1×5 CV_64F
    // Rotation matrix ↔ Rodrigues vector (cv::Rodrigues).
    static Eigen::Matrix3d rotationOf(const cv::Vec3d &rvec);
    static cv::Vec3d rodriguesOf(const Eigen::Matrix3d &R);
};

} // namespace ssl::vision
