#pragma once

#include "sim/camera/CameraIntrinsics.h"
#include "vision/LensModel.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>

namespace ssl::sim {

// One calibrated camera: intrinsics + distortion (OpenCV model) and the
// extrinsics of its mount above the field. World = field frame (x along the
// field, y across, z up, metres). A camera point is X_c = R · X_w + t, as in
// cv::projectPoints (R from rvec by Rodrigues).
//
// The projection, distortion and undistortion are vision::LensModel's, the
// model vision's calibration uses: project() is cv::projectPoints' formula
// (written out so it is cheap per point); backProject() inverts it on the
// plane z = height (fixed point + Newton), so the round trip is < 1e-6 px.
class CameraModel
{
public:
    // Throws std::invalid_argument on a bad model: resolution below 2×2 or
    // odd (YUYV and Bayer need even sizes), non-positive focal lengths,
    // a lens whose distortion folds back inside the image, a camera that
    // does not look down onto the field with every pixel.
    CameraModel(const CameraIntrinsics &intrinsics, const Eigen::Matrix3d &worldToCamera,
                const Eigen::Vector3d &translation);

    // A camera at position_m looking straight down, rotated about the
    // vertical so that the image's right (+u) points along field direction
    // yaw_rad (0 = +x), then tilted by tiltX/tiltY (small mount errors, rad)
    // about its own x / y axes.
    static CameraModel overhead(const CameraIntrinsics &intrinsics,
                                const Eigen::Vector3d &position_m, double yaw_rad,
                                double tiltX_rad = 0.0, double tiltY_rad = 0.0);

    const CameraIntrinsics &intrinsics() const { return m_k; }
    const vision::LensModel &lens() const { return m_lens; }
    int width() const { return m_k.width_px; }
    int height() const { return m_k.height_px; }
    const Eigen::Matrix3d &rotation() const { return m_R; }
    const Eigen::Vector3d &translation() const { return m_t; }
    // Optical centre in the field frame.
    const Eigen::Vector3d &position() const { return m_center; }

    // OpenCV views of the model (for cv::projectPoints / solvePnP / tests).
    cv::Matx33d cameraMatrix() const;
    cv::Mat distCoeffs() const;        // 1×5 CV_64F: k1 k2 p1 p2 k3
    cv::Vec3d rvec() const;            // Rodrigues of rotation()
    cv::Vec3d tvec() const;

    // Pixel of a field point. nullopt when the point is behind the camera or
    // so far outside the image that the distortion polynomial is no longer
    // valid there (it would fold back). The pixel may lie outside the image.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d &fieldPoint_m) const;
    bool inImage(const Eigen::Vector2d &pixel) const;

    // Undistorted normalised image coordinates (x/z, y/z in the camera) of a
    // pixel, and the field point where its ray meets the plane z = height_m.
    Eigen::Vector2d undistort(const Eigen::Vector2d &pixel) const;
    std::optional<Eigen::Vector3d> backProject(const Eigen::Vector2d &pixel, double height_m) const;

    // Distort normalised coordinates to a pixel (the lens model alone).
    Eigen::Vector2d distort(const Eigen::Vector2d &normalized) const;
    // Largest normalised radius for which the model is trusted (a little
    // beyond the image corners).
    double maxNormalizedRadius() const { return m_maxRadius; }

    // Per-pixel ray map, for rendering: for every pixel the ray's direction
    // in the field frame scaled to dz = −1, so the pixel sees the point
    //   position().xy + (position().z − h) · map(u, v)  on the plane z = h.
    // CV_32FC2, computed once (lazily, on the first call: not thread-safe
    // then) per camera.
    const cv::Mat &rayMap() const;

private:
    void validate();
    Eigen::Vector2d undistortIterated(const Eigen::Vector2d &pixel) const;

    CameraIntrinsics m_k;
    vision::LensModel m_lens;
    Eigen::Matrix3d m_R;
    Eigen::Vector3d m_t;
    Eigen::Vector3d m_center;
    double m_maxRadius = 0.0;
    mutable cv::Mat m_rayMap;
};

} // namespace ssl::sim
