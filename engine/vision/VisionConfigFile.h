#pragma once

#include "vision/VisionConfig.h"

#include <QString>

#include <optional>

namespace ssl::vision {

struct VisionConfigLoad
{
    std::optional<VisionConfig> config;
    QString error; // names the file and the field; empty on success
};

// The pipeline's configuration (resources/vision/vision.json): which pattern
// each team wears and the geometry the identification checks. Strict JSON:
//   { "format": "ssl-station vision config", "version": 1,
//     "teams": { "blue":   { "pattern": "ssl" | "thesis", "thesis_id": 0 },
//                "yellow": { "pattern": "ssl" | "thesis", "thesis_id": 0 } },
//     "robot_height_m": 0.15, "ball_radius_m": 0.0215,
//     "thesis_front_min_m": 0.025, "thesis_front_max_m": 0.08, "marker_tolerance_m": 0.022,
//     "min_area_ratio": 0.2, "max_area_ratio": 2.5, "duplicate_distance_m": 0.12,
//     "morphology": false,
//     "online_color_update": false, "online_update_every_frames": 30 }   (these two optional)
class VisionConfigFile
{
public:
    static constexpr int kVersion = 1;
    static QString formatName() { return QStringLiteral("ssl-station vision config"); }
    static QString defaultPath() { return QStringLiteral(":/vision/vision.json"); }

    static VisionConfigLoad load(const QString &path);
    static VisionConfigLoad parse(const QByteArray &json, const QString &sourceName);
    static QByteArray serialize(const VisionConfig &config);
};

} // namespace ssl::vision
