#pragma once

#include "vision/ColorThresholds.h"

#include <QString>

#include <optional>

namespace ssl::vision {

struct ThresholdsLoad
{
    std::optional<ColorThresholds> thresholds;
    QString error; // names the file, the class and the field; empty on success
};

// Colour threshold files (resources/vision/thresholds.json; thesis 4.2.1:
// "we determine the thresholds in a separate program and save them in a text
// file"). Strict JSON:
//   { "format": "ssl-station colour thresholds", "version": 1,
//     "classes": [ { "name": "orange", "y": [lo, hi], "cr": [lo, hi], "cb": [lo, hi],
//                    "min_area_px": 4, "max_area_px": 2000, "display": "#ff8000" }, … ] }
// Optional (auto-calibrated files, issue 17): "brightness": { "width": W,
// "height": H, "coefficients": [10 numbers] }, the camera's BrightnessModel.
// Channel bounds are whole numbers 0–255 with lo ≤ hi; names are unique and
// non-empty; at most ColorThresholds::kMaxClasses classes. Every key is
// required and unknown keys are errors.
class ThresholdsFile
{
public:
    static constexpr int kVersion = 1;
    static QString formatName() { return QStringLiteral("ssl-station colour thresholds"); }
    // The built-in default, compiled into the binary.
    static QString defaultPath() { return QStringLiteral(":/vision/thresholds.json"); }

    static ThresholdsLoad load(const QString &path);
    static ThresholdsLoad parse(const QByteArray &json, const QString &sourceName);
    static QByteArray serialize(const ColorThresholds &thresholds);
    // Writes atomically (QSaveFile); returns an error message or empty.
    static QString save(const ColorThresholds &thresholds, const QString &path);
};

} // namespace ssl::vision
