#include "vision/ThresholdsFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>

#include <cmath>

namespace ssl::vision {

namespace {

const QStringList kTopKeys{QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("classes"),
                           QStringLiteral("brightness")};
const QStringList kBrightnessKeys{QStringLiteral("width"), QStringLiteral("height"), QStringLiteral("coefficients")};
const QStringList kClassKeys{QStringLiteral("name"),        QStringLiteral("y"),           QStringLiteral("cr"),
                             QStringLiteral("cb"),          QStringLiteral("min_area_px"), QStringLiteral("max_area_px"),
                             QStringLiteral("display")};
const char *const kChannelKeys[3] = {"y", "cr", "cb"};

// [lo, hi] with whole numbers 0–255 and lo ≤ hi.
bool readRange(StrictJson &json, const QJsonObject &o, const QString &path, const QString &key, std::uint8_t &lo,
               std::uint8_t &hi)
{
    const QString where = path + QLatin1Char('.') + key;
    const auto it = o.find(key);
    if (it == o.end()) {
        json.fail(where, QStringLiteral("missing"));
        return false;
    }
    if (!it.value().isArray() || it.value().toArray().size() != 2) {
        json.fail(where, QStringLiteral("must be an array [low, high]"));
        return false;
    }
    const QJsonArray a = it.value().toArray();
    int v[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        const QJsonValue e = a.at(i);
        const double d = e.toDouble(-1.0);
        if (!e.isDouble() || d < 0.0 || d > 255.0 || d != static_cast<double>(static_cast<int>(d))) {
            json.fail(where, QStringLiteral("%1 must be a whole number 0–255").arg(i == 0 ? "low" : "high"));
            return false;
        }
        v[i] = static_cast<int>(d);
    }
    if (v[0] > v[1]) {
        json.fail(where, QStringLiteral("low %1 is above high %2").arg(v[0]).arg(v[1]));
        return false;
    }
    lo = static_cast<std::uint8_t>(v[0]);
    hi = static_cast<std::uint8_t>(v[1]);
    return true;
}

QString hexColor(const std::array<std::uint8_t, 3> &rgb)
{
    return QStringLiteral("#%1%2%3")
        .arg(rgb[0], 2, 16, QLatin1Char('0'))
        .arg(rgb[1], 2, 16, QLatin1Char('0'))
        .arg(rgb[2], 2, 16, QLatin1Char('0'));
}

} // namespace

ThresholdsLoad ThresholdsFile::load(const QString &path)
{
    return StrictJsonFile::load<ThresholdsLoad>(path, &ThresholdsFile::parse);
}

ThresholdsLoad ThresholdsFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson json(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(json, text, root, formatName(), kVersion, kTopKeys))
        return {std::nullopt, json.error()};
    if (!json.ok())
        return {std::nullopt, json.error()};
    const auto classesIt = root.find(QStringLiteral("classes"));
    if (classesIt == root.end() || !classesIt.value().isArray()) {
        json.fail(QStringLiteral("classes"), classesIt == root.end() ? QStringLiteral("missing")
                                                                      : QStringLiteral("must be an array"));
        return {std::nullopt, json.error()};
    }
    const QJsonArray array = classesIt.value().toArray();
    if (array.isEmpty() || array.size() > ColorThresholds::kMaxClasses) {
        json.fail(QStringLiteral("classes"),
                  QStringLiteral("must hold 1 to %1 classes (has %2)").arg(ColorThresholds::kMaxClasses).arg(array.size()));
        return {std::nullopt, json.error()};
    }
    static const QRegularExpression namePattern(QStringLiteral("^[A-Za-z0-9_-]{1,32}$"));
    static const QRegularExpression colorPattern(QStringLiteral("^#[0-9A-Fa-f]{6}$"));
    ColorThresholds out;
    QSet<QString> names;
    for (int i = 0; i < array.size() && json.ok(); ++i) {
        QString path = QStringLiteral("classes[%1]").arg(i);
        if (!array.at(i).isObject()) {
            json.fail(path, QStringLiteral("must be an object"));
            break;
        }
        const QJsonObject o = array.at(i).toObject();
        // Name the class in every later message, so the user finds it.
        const QString name = o.value(QStringLiteral("name")).toString();
        if (!name.isEmpty())
            path += QStringLiteral(" (%1)").arg(name);
        json.allowOnly(o, path, kClassKeys);
        ColorClass c;
        c.name = json.string(o, path, QStringLiteral("name"));
        if (json.ok() && !namePattern.match(c.name).hasMatch())
            json.fail(path + QStringLiteral(".name"),
                      QStringLiteral("\"%1\" must be 1–32 letters, digits, '-' or '_'").arg(c.name));
        if (json.ok() && names.contains(c.name))
            json.fail(path + QStringLiteral(".name"), QStringLiteral("\"%1\" is used by an earlier class").arg(c.name));
        names.insert(c.name);
        for (int ch = 0; ch < 3 && json.ok(); ++ch)
            readRange(json, o, path, QLatin1String(kChannelKeys[ch]), c.low[static_cast<std::size_t>(ch)],
                      c.high[static_cast<std::size_t>(ch)]);
        c.minArea_px = json.integer(o, path, QStringLiteral("min_area_px"), 1, 10'000'000);
        c.maxArea_px = json.integer(o, path, QStringLiteral("max_area_px"), 1, 10'000'000);
        if (json.ok() && c.maxArea_px < c.minArea_px)
            json.fail(path + QStringLiteral(".max_area_px"),
                      QStringLiteral("%1 is below min_area_px %2").arg(c.maxArea_px).arg(c.minArea_px));
        const QString display = json.string(o, path, QStringLiteral("display"));
        if (json.ok() && !colorPattern.match(display).hasMatch())
            json.fail(path + QStringLiteral(".display"), QStringLiteral("\"%1\" must look like #ff8000").arg(display));
        if (json.ok())
            for (int k = 0; k < 3; ++k)
                c.displayRgb[static_cast<std::size_t>(k)] =
                    static_cast<std::uint8_t>(display.mid(1 + 2 * k, 2).toInt(nullptr, 16));
        out.classes.push_back(c);
    }
    const auto brightIt = root.find(QStringLiteral("brightness"));
    if (json.ok() && brightIt != root.end()) {
        const QString path = QStringLiteral("brightness");
        if (!brightIt.value().isObject()) {
            json.fail(path, QStringLiteral("must be an object"));
        } else {
            const QJsonObject o = brightIt.value().toObject();
            json.allowOnly(o, path, kBrightnessKeys);
            const int w = json.integer(o, path, QStringLiteral("width"), 1, 100'000);
            const int h = json.integer(o, path, QStringLiteral("height"), 1, 100'000);
            const QJsonValue c = o.value(QStringLiteral("coefficients"));
            std::array<double, BrightnessModel::kTerms> coeff{};
            if (json.ok() && (!c.isArray() || c.toArray().size() != BrightnessModel::kTerms))
                json.fail(path + QStringLiteral(".coefficients"),
                          QStringLiteral("must be an array of %1 numbers").arg(BrightnessModel::kTerms));
            for (int k = 0; json.ok() && k < BrightnessModel::kTerms; ++k) {
                const QJsonValue e = c.toArray().at(k);
                if (!e.isDouble() || !std::isfinite(e.toDouble()))
                    json.fail(path + QStringLiteral(".coefficients[%1]").arg(k), QStringLiteral("must be a number"));
                coeff[std::size_t(k)] = e.toDouble();
            }
            if (json.ok())
                out.brightness = BrightnessModel::fromCoefficients(coeff, w, h);
        }
    }
    if (!json.ok())
        return {std::nullopt, json.error()};
    return {out, QString()};
}

QByteArray ThresholdsFile::serialize(const ColorThresholds &thresholds)
{
    QJsonArray classes;
    for (const ColorClass &c : thresholds.classes) {
        QJsonObject o{{"name", c.name},
                      {"min_area_px", c.minArea_px},
                      {"max_area_px", c.maxArea_px},
                      {"display", hexColor(c.displayRgb)}};
        for (std::size_t ch = 0; ch < 3; ++ch)
            o.insert(QLatin1String(kChannelKeys[ch]), QJsonArray{c.low[ch], c.high[ch]});
        classes.append(o);
    }
    QJsonObject root{{"format", formatName()}, {"version", kVersion}, {"classes", classes}};
    if (!thresholds.brightness.isIdentity()) {
        QJsonArray c;
        for (double v : thresholds.brightness.coefficients())
            c.append(v);
        root.insert(QStringLiteral("brightness"), QJsonObject{{"width", thresholds.brightness.width()},
                                                             {"height", thresholds.brightness.height()},
                                                             {"coefficients", c}});
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString ThresholdsFile::save(const ColorThresholds &thresholds, const QString &path)
{
    return StrictJsonFile::write(path, serialize(thresholds));
}

} // namespace ssl::vision
