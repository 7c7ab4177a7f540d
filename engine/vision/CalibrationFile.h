#pragma once

#include "vision/CameraCalibration.h"

#include <QString>

#include <optional>

namespace ssl::vision {

struct CalibrationLoad
{
    std::optional<CameraCalibration> calibration;
    QString error; // names the file and the field; empty on success
};

// One camera's calibration file (one file per camera). Strict JSON:
//   { "format": "ssl-station camera calibration", "version": 1, "camera_id": 0,
//     "image": { "width_px": 780, "height_px": 580 },
//     "intrinsics": { "fx_px": …, "fy_px": …, "cx_px": …, "cy_px": …,
//                     "k1": …, "k2": …, "p1": …, "p2": …, "k3": … },
//     "extrinsics": { "rx": …, "ry": …, "rz": …, "tx_m": …, "ty_m": …, "tz_m": … } }   (optional)
// r = Rodrigues vector and t = translation of X_cam = R · X_field + t (cv::solvePnP's).
class CalibrationFile
{
public:
    static constexpr int kVersion = 1;
    static QString formatName() { return QStringLiteral("ssl-station camera calibration"); }

    static CalibrationLoad load(const QString &path);
    static CalibrationLoad parse(const QByteArray &json, const QString &sourceName);
    static QByteArray serialize(const CameraCalibration &calibration);
    static QString save(const CameraCalibration &calibration, const QString &path);
};

} // namespace ssl::vision
