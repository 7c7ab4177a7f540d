#pragma once

#include "vision/LensModel.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <QString>

#include <optional>
#include <vector>

namespace ssl::vision {

// One camera's calibration: intrinsics + OpenCV's 5-coefficient distortion
// (k1 k2 p1 p2 k3) and the pose over the field (X_cam = R · X_field + t, R by
// Rodrigues from rvec, as cv::solvePnP returns it). Field frame: x along the
// field, y across, z up, metres.
//
// pixelToField() maps a pixel to the point where its ray meets the plane
// z = height: robot tops (≈ 0.15 m) and the ball's centre (0.0215 m) lie on
// different planes, and a camera 4 m up sees a top 0.15 m high up to
// 0.15/4 of its distance from the nadir away from where a floor-plane
// mapping would put it — that parallax is what the height corrects.
class CameraCalibration
{
public:
    struct Intrinsics
    {
        int width_px = 0, height_px = 0;
        double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
        double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
    };
    struct ChessboardFit
    {
        Intrinsics intrinsics;
        double rms_px = 0.0; // reprojection error of the fit
        int views = 0;
    };

    CameraCalibration() = default;
    CameraCalibration(int cameraId, const Intrinsics &intrinsics) : m_id(cameraId), m_k(intrinsics) {}
    CameraCalibration(int cameraId, const Intrinsics &intrinsics, const cv::Vec3d &rvec, const cv::Vec3d &tvec);

    int cameraId() const { return m_id; }
    void setCameraId(int id) { m_id = id; }
    const Intrinsics &intrinsics() const { return m_k; }
    bool hasIntrinsics() const { return m_k.fx > 0.0 && m_k.fy > 0.0 && m_k.width_px > 0 && m_k.height_px > 0; }
    bool hasExtrinsics() const { return m_hasPose; }
    bool isValid() const { return hasIntrinsics() && hasExtrinsics(); }
    const cv::Vec3d &rvec() const { return m_rvec; }
    const cv::Vec3d &tvec() const { return m_tvec; }
    // The lens and its projection: the station's one camera model (vision::LensModel).
    LensModel lens() const;
    cv::Matx33d cameraMatrix() const;
    cv::Mat distCoeffs() const; // 1×5 CV_64F
    // Optical centre in the field frame.
    Eigen::Vector3d cameraPosition() const { return m_center; }

    // Intrinsics from chessboard views: inner corners per view as
    // cv::findChessboardCorners finds them (boardSize inner corners,
    // square_m apart). nullopt (and *error) with fewer than 3 usable views.
    static std::optional<ChessboardFit> calibrateFromCorners(const std::vector<std::vector<cv::Point2f>> &views,
                                                            cv::Size boardSize, double square_m, cv::Size imageSize,
                                                            QString *error = nullptr);
    // Finds a chessboard's inner corners in an image (BGR or grey), refined to sub-pixel.
    static bool findChessboard(const cv::Mat &image, cv::Size boardSize, std::vector<cv::Point2f> &corners);

    // Extrinsics from ≥ 4 field points (metres; z = their height) and the
    // pixels where they were clicked (cv::solvePnP, iterative). Returns the
    // RMS reprojection error in pixels, or nullopt (and *error) when the fit
    // is impossible (too few points, no intrinsics, degenerate layout).
    std::optional<double> fitExtrinsics(const std::vector<Eigen::Vector3d> &field,
                                        const std::vector<Eigen::Vector2d> &pixels, QString *error = nullptr);

    // Field point (x, y) on the plane z = height_m seen at `pixel`; nullopt
    // without a valid calibration or when the ray does not meet the plane
    // in front of the camera.
    std::optional<Eigen::Vector2d> pixelToField(const Eigen::Vector2d &pixel, double height_m) const;
    // Pixel of a field point (cv::projectPoints' model); nullopt behind the camera.
    std::optional<Eigen::Vector2d> fieldToPixel(const Eigen::Vector3d &point_m) const;
    // Area on the plane z = height_m that one pixel around `pixel` covers, m².
    double pixelFootprint_m2(const Eigen::Vector2d &pixel, double height_m) const;

    // Normalised undistorted coordinates of a pixel (LensModel::undistort:
    // fixed-point iteration, then Newton on the forward model; exact to
    // ~1e-12 inside the image).
    Eigen::Vector2d undistort(const Eigen::Vector2d &pixel) const;
    Eigen::Vector2d distort(const Eigen::Vector2d &normalized) const;

private:
    void updatePose();

    int m_id = 0;
    Intrinsics m_k;
    bool m_hasPose = false;
    cv::Vec3d m_rvec{0, 0, 0}, m_tvec{0, 0, 0};
    Eigen::Matrix3d m_R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d m_t = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_center = Eigen::Vector3d::Zero();
};

} // namespace ssl::vision
