#pragma once

#include "vision/CameraCalibration.h"

#include <opencv2/core.hpp>

#include <QString>
#include <QStringList>

#include <vector>

namespace ssl::vision {

// Lens calibration from chessboard photos, shared by `ssl-station calibrate`
// and the tuning panel's "Lens from chessboard images…" button: lists the
// images, finds the inner corners in each (cv::findChessboardCorners +
// cv::cornerSubPix), fits intrinsics and distortion (cv::calibrateCamera) and
// reports the RMS and per-image reprojection errors. The result has no
// extrinsics: those come from field points clicked in the tuning panel.
class ChessboardCalibrator
{
public:
    struct Options
    {
        cv::Size board{0, 0};  // inner corners, columns × rows
        double square_m = 0.0; // side of one square
        bool fitK3 = false;    // k3 is fixed at 0 unless asked for (it over-fits ordinary lenses)
    };
    struct ImageResult
    {
        QString file;
        bool readable = false;
        bool found = false;
        double error_px = -1.0; // this view's RMS reprojection error; -1 when not used
        std::vector<cv::Point2f> corners;
    };
    struct Result
    {
        bool ok = false;
        QString error; // why it failed (empty when ok)
        cv::Size imageSize{0, 0};
        CameraCalibration::Intrinsics intrinsics;
        double rms_px = -1.0;
        int views = 0; // images the board was found in
        std::vector<ImageResult> images;
        QStringList notFound() const;   // readable images without the board
        QStringList unreadable() const; // files that are not images
    };

    // "9x6" (also "9×6", "9X6") → 9 × 6 inner corners; each ≥ 2.
    static bool parseBoard(const QString &text, cv::Size &out, QString *error = nullptr);
    // A folder (its png/jpg/jpeg/bmp/tif/tiff, in name order) or a wildcard
    // pattern ("shots/cam0_*.png"). Empty list and *error when nothing matches.
    static QStringList listImages(const QString &folderOrPattern, QString *error = nullptr);

    static Result calibrate(const QStringList &files, const Options &options);
    // The same on images already in memory (names label them in the result).
    static Result calibrate(const std::vector<cv::Mat> &images, const QStringList &names, const Options &options);

    // The calibration to save: these intrinsics, no extrinsics yet.
    static CameraCalibration toCalibration(const Result &result, int cameraId);
};

} // namespace ssl::vision
