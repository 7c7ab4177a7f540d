#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station calibrate`: lens intrinsics and distortion from chessboard
// photos (vision::ChessboardCalibrator: cv::findChessboardCorners +
// cv::cornerSubPix, cv::calibrateCamera). Prints the RMS and per-image
// reprojection errors, the intrinsics and the images without a board, and
// writes the camera's calibration file without extrinsics (the tuning
// panel's calibration mode adds them from clicked field points).
class CalibrateCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("calibrate"); }
    QString summary() const override { return QStringLiteral("Lens calibration of a camera from chessboard images"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
