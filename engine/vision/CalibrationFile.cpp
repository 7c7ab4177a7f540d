#include "vision/CalibrationFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::vision {

namespace {
constexpr double kMaxFocal_px = 1e6;
constexpr double kMaxDistortion = 100.0;
constexpr double kMaxRotation_rad = 10.0;
constexpr double kMaxTranslation_m = 1000.0;
constexpr int kMaxSize_px = 100000;
} // namespace

CalibrationLoad CalibrationFile::load(const QString &path)
{
    return StrictJsonFile::load<CalibrationLoad>(path, &CalibrationFile::parse);
}

CalibrationLoad CalibrationFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson json(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(json, text, root, formatName(), kVersion,
                                {QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("camera_id"),
                                 QStringLiteral("image"), QStringLiteral("intrinsics"), QStringLiteral("extrinsics")}))
        return {std::nullopt, json.error()};
    const int id = json.integer(root, QString(), QStringLiteral("camera_id"), 0, 1000);
    const QJsonObject image = json.object(root, QString(), QStringLiteral("image"));
    json.allowOnly(image, QStringLiteral("image"), {QStringLiteral("width_px"), QStringLiteral("height_px")});
    CameraCalibration::Intrinsics k;
    k.width_px = json.integer(image, QStringLiteral("image"), QStringLiteral("width_px"), 2, kMaxSize_px);
    k.height_px = json.integer(image, QStringLiteral("image"), QStringLiteral("height_px"), 2, kMaxSize_px);
    const QString ip = QStringLiteral("intrinsics");
    const QJsonObject in = json.object(root, QString(), ip);
    json.allowOnly(in, ip,
                   {QStringLiteral("fx_px"), QStringLiteral("fy_px"), QStringLiteral("cx_px"), QStringLiteral("cy_px"),
                    QStringLiteral("k1"), QStringLiteral("k2"), QStringLiteral("p1"), QStringLiteral("p2"),
                    QStringLiteral("k3")});
    k.fx = json.number(in, ip, QStringLiteral("fx_px"), 0.0, kMaxFocal_px, true);
    k.fy = json.number(in, ip, QStringLiteral("fy_px"), 0.0, kMaxFocal_px, true);
    k.cx = json.number(in, ip, QStringLiteral("cx_px"), -double(kMaxSize_px), double(kMaxSize_px));
    k.cy = json.number(in, ip, QStringLiteral("cy_px"), -double(kMaxSize_px), double(kMaxSize_px));
    k.k1 = json.number(in, ip, QStringLiteral("k1"), -kMaxDistortion, kMaxDistortion);
    k.k2 = json.number(in, ip, QStringLiteral("k2"), -kMaxDistortion, kMaxDistortion);
    k.p1 = json.number(in, ip, QStringLiteral("p1"), -kMaxDistortion, kMaxDistortion);
    k.p2 = json.number(in, ip, QStringLiteral("p2"), -kMaxDistortion, kMaxDistortion);
    k.k3 = json.number(in, ip, QStringLiteral("k3"), -kMaxDistortion, kMaxDistortion);
    if (!json.ok())
        return {std::nullopt, json.error()};
    if (!root.contains(QStringLiteral("extrinsics")))
        return {CameraCalibration(id, k), QString()};
    const QString ep = QStringLiteral("extrinsics");
    const QJsonObject ex = json.object(root, QString(), ep);
    json.allowOnly(ex, ep,
                   {QStringLiteral("rx"), QStringLiteral("ry"), QStringLiteral("rz"), QStringLiteral("tx_m"),
                    QStringLiteral("ty_m"), QStringLiteral("tz_m")});
    cv::Vec3d r, t;
    const char *const rk[3] = {"rx", "ry", "rz"};
    const char *const tk[3] = {"tx_m", "ty_m", "tz_m"};
    for (int i = 0; i < 3; ++i) {
        r[i] = json.number(ex, ep, QLatin1String(rk[i]), -kMaxRotation_rad, kMaxRotation_rad);
        t[i] = json.number(ex, ep, QLatin1String(tk[i]), -kMaxTranslation_m, kMaxTranslation_m);
    }
    if (!json.ok())
        return {std::nullopt, json.error()};
    return {CameraCalibration(id, k, r, t), QString()};
}

QByteArray CalibrationFile::serialize(const CameraCalibration &c)
{
    const CameraCalibration::Intrinsics &k = c.intrinsics();
    QJsonObject root{{"format", formatName()},
                     {"version", kVersion},
                     {"camera_id", c.cameraId()},
                     {"image", QJsonObject{{"width_px", k.width_px}, {"height_px", k.height_px}}},
                     {"intrinsics", QJsonObject{{"fx_px", k.fx},
                                                {"fy_px", k.fy},
                                                {"cx_px", k.cx},
                                                {"cy_px", k.cy},
                                                {"k1", k.k1},
                                                {"k2", k.k2},
                                                {"p1", k.p1},
                                                {"p2", k.p2},
                                                {"k3", k.k3}}}};
    if (c.hasExtrinsics())
        root.insert(QStringLiteral("extrinsics"), QJsonObject{{"rx", c.rvec()[0]},
                                                              {"ry", c.rvec()[1]},
                                                              {"rz", c.rvec()[2]},
                                                              {"tx_m", c.tvec()[0]},
                                                              {"ty_m", c.tvec()[1]},
                                                              {"tz_m", c.tvec()[2]}});
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString CalibrationFile::save(const CameraCalibration &calibration, const QString &path)
{
    return StrictJsonFile::write(path, serialize(calibration));
}

} // namespace ssl::vision
