#include "tracking/TrackerConfigFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::tracking {

namespace {
struct NumberField
{
    const char *key;
    double TrackerConfig::*member;
    double min;
    double max;
};
struct IntegerField
{
    const char *key;
    int TrackerConfig::*member;
    int min;
    int max;
};
// Ranges keep a hand-edited file physically sensible: a zero noise would make
// the filter trust one detection absolutely.
const NumberField kNumbers[] = {
    {"robot_position_noise_m", &TrackerConfig::robotPositionNoise_m, 1e-5, 1.0},
    {"robot_orientation_noise_rad", &TrackerConfig::robotOrientationNoise_rad, 1e-5, 3.0},
    {"ball_position_noise_m", &TrackerConfig::ballPositionNoise_m, 1e-5, 1.0},
    {"robot_acceleration_noise", &TrackerConfig::robotAccelerationNoise, 1e-6, 1e6},
    {"robot_angular_acceleration_noise", &TrackerConfig::robotAngularAccelerationNoise, 1e-6, 1e6},
    {"ball_acceleration_noise", &TrackerConfig::ballAccelerationNoise, 1e-6, 1e6},
    {"robot_gate_m", &TrackerConfig::robotGate_m, 0.01, 20.0},
    {"ball_gate_m", &TrackerConfig::ballGate_m, 0.01, 20.0},
    {"min_confidence", &TrackerConfig::minConfidence, 0.0, 1.0},
    {"robot_timeout_s", &TrackerConfig::robotTimeout_s, 0.01, 60.0},
    {"ball_timeout_s", &TrackerConfig::ballTimeout_s, 0.01, 60.0},
    {"visible_within_s", &TrackerConfig::visibleWithin_s, 0.001, 10.0},
};
const IntegerField kIntegers[] = {
    {"outliers_to_reset", &TrackerConfig::outliersToReset, 1, 1000},
    {"ball_hits_to_confirm", &TrackerConfig::ballHitsToConfirm, 1, 1000},
};
} // namespace

std::optional<TrackerConfig> TrackerConfigFile::parse(const QByteArray &json, QString *error)
{
    StrictJson in(QStringLiteral("tracker config"));
    QJsonObject root;
    if (!in.parse(json, root)) {
        if (error)
            *error = in.error();
        return std::nullopt;
    }
    QStringList known;
    for (const auto &f : kNumbers)
        known << QLatin1String(f.key);
    for (const auto &f : kIntegers)
        known << QLatin1String(f.key);
    in.allowOnly(root, {}, known);
    TrackerConfig c;
    for (const auto &f : kNumbers)
        if (root.contains(QLatin1String(f.key)))
            c.*f.member = in.number(root, {}, QLatin1String(f.key), f.min, f.max);
    for (const auto &f : kIntegers)
        if (root.contains(QLatin1String(f.key)))
            c.*f.member = in.integer(root, {}, QLatin1String(f.key), f.min, f.max);
    if (!in.ok()) {
        if (error)
            *error = in.error();
        return std::nullopt;
    }
    return c;
}

std::optional<TrackerConfig> TrackerConfigFile::load(const QString &path, QString *error)
{
    QString e;
    const std::optional<QByteArray> text = StrictJsonFile::read(path, e);
    if (!text) {
        if (error)
            *error = e;
        return std::nullopt;
    }
    auto c = parse(*text, &e);
    if (!c && error)
        *error = QStringLiteral("%1: %2").arg(path, e);
    return c;
}

QByteArray TrackerConfigFile::serialize(const TrackerConfig &config)
{
    QJsonObject o;
    for (const auto &f : kNumbers)
        o.insert(QLatin1String(f.key), config.*f.member);
    for (const auto &f : kIntegers)
        o.insert(QLatin1String(f.key), config.*f.member);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

} // namespace ssl::tracking
