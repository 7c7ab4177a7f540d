#include "vision/AutoCalibrationReport.h"

#include "vision/ThresholdsFile.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace ssl::vision {

namespace {
QJsonArray triple(const std::array<double, 3> &v) { return QJsonArray{v[0], v[1], v[2]}; }
} // namespace

QJsonObject AutoCalibrationReport::toJson() const
{
    QJsonArray cls;
    for (const ClassReport &c : classes) {
        QJsonArray regions;
        for (std::int64_t r : c.regionPixels)
            regions.append(static_cast<qint64>(r));
        QJsonObject o{{"name", c.name},
                      {"pixels", static_cast<qint64>(c.pixels)},
                      {"blobs", c.blobs},
                      {"mean_ycrcb", triple(c.mean)},
                      {"spread_ycrcb", triple(c.spread)},
                      {"carpet_separation", c.carpetSeparation},
                      {"nearest_class", c.nearestClass},
                      {"nearest_separation", c.nearestSeparation},
                      {"carpet_inside", c.carpetInside},
                      {"samples_inside", c.samplesInside},
                      {"region_pixels", regions}};
        if (thresholds)
            if (const ColorClass *t = thresholds->find(c.name))
                o.insert(QStringLiteral("box"), QJsonObject{{"y", QJsonArray{t->low[0], t->high[0]}},
                                                            {"cr", QJsonArray{t->low[1], t->high[1]}},
                                                            {"cb", QJsonArray{t->low[2], t->high[2]}}});
        cls.append(o);
    }
    QJsonObject root{{"ok", thresholds.has_value()},
                     {"frames", frames},
                     {"candidate_blobs", static_cast<qint64>(candidateBlobs)},
                     {"patterns", patterns},
                     {"balls", balls},
                     {"seeds", seeds},
                     {"brightness_gain", QJsonArray{brightnessLow, brightnessHigh}},
                     {"carpet", QJsonObject{{"mean_ycrcb", triple(carpetMean)}, {"spread_ycrcb", triple(carpetSpread)}}},
                     {"classes", cls},
                     {"warnings", QJsonArray::fromStringList(warnings)}};
    if (!error.isEmpty())
        root.insert(QStringLiteral("error"), error);
    return root;
}

QString AutoCalibrationReport::summaryText() const
{
    QString s;
    if (!thresholds)
        return QStringLiteral("auto-calibration failed: %1\n").arg(error);
    s += QStringLiteral("%1 frames, %2 candidate blobs, %3 patterns confirmed, %4 ball samples; carpet YCrCb %5/%6/%7\n")
             .arg(frames)
             .arg(candidateBlobs)
             .arg(patterns)
             .arg(balls)
             .arg(carpetMean[0], 0, 'f', 0)
             .arg(carpetMean[1], 0, 'f', 0)
             .arg(carpetMean[2], 0, 'f', 0);
    if (seeds > 0)
        s += QStringLiteral("%1 seed(s) clicked by the operator\n").arg(seeds);
    s += QStringLiteral("brightness over the image %1–%2 × typical (normalised before classification)\n")
             .arg(brightnessLow, 0, 'f', 2)
             .arg(brightnessHigh, 0, 'f', 2);
    for (const ClassReport &c : classes)
        s += QStringLiteral("  %1: %2 px in %3 blobs, spread %4/%5/%6, separation carpet %7, nearest %8 %9\n")
                 .arg(c.name, -7)
                 .arg(c.pixels)
                 .arg(c.blobs)
                 .arg(c.spread[0], 0, 'f', 1)
                 .arg(c.spread[1], 0, 'f', 1)
                 .arg(c.spread[2], 0, 'f', 1)
                 .arg(c.carpetSeparation, 0, 'f', 1)
                 .arg(c.nearestClass)
                 .arg(c.nearestSeparation, 0, 'f', 1);
    for (const QString &w : warnings)
        s += QStringLiteral("  warning: %1\n").arg(w);
    return s;
}

} // namespace ssl::vision
