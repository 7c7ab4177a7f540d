#pragma once

#include "tracking/TrackerConfig.h"

#include <QString>

#include <optional>

namespace ssl::tracking {

// Strict JSON for TrackerConfig (unknown keys are errors; messages name the
// dotted path). Every key is optional and defaults to TrackerConfig{}.
class TrackerConfigFile
{
public:
    static std::optional<TrackerConfig> parse(const QByteArray &json, QString *error);
    static std::optional<TrackerConfig> load(const QString &path, QString *error);
    static QByteArray serialize(const TrackerConfig &config);
};

} // namespace ssl::tracking
