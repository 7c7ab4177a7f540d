#pragma once

#include "lti/WheelMotorConfig.h"

#include <QString>

#include <optional>

namespace ssl::lti {

// resources/control/thesis-motor.json and files like it. Loading is strict:
// a missing, unknown, mistyped or out-of-range field is an error naming it,
// and the caller keeps its last good configuration.
struct WheelMotorConfigLoad
{
    std::optional<WheelMotorConfig> config;
    QString error; // empty on success
};

class WheelMotorConfigFile
{
public:
    static constexpr int kVersion = 1;
    // The built-in default (the thesis's wheel), compiled into the binary.
    static QString defaultPath() { return QStringLiteral(":/control/thesis-motor.json"); }

    static WheelMotorConfigLoad load(const QString &path);
    static WheelMotorConfigLoad parse(const QByteArray &json, const QString &sourceName);
    static QByteArray serialize(const WheelMotorConfig &config);
    // Writes atomically (QSaveFile); returns an error message or empty.
    static QString save(const WheelMotorConfig &config, const QString &path);
};

} // namespace ssl::lti
