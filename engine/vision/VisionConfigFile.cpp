#include "vision/VisionConfigFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::vision {

namespace {

const QStringList kKeys{QStringLiteral("format"),           QStringLiteral("version"),
                        QStringLiteral("teams"),            QStringLiteral("robot_height_m"),
                        QStringLiteral("ball_radius_m"),    QStringLiteral("thesis_front_min_m"),
                        QStringLiteral("thesis_front_max_m"), QStringLiteral("marker_tolerance_m"),
                        QStringLiteral("min_area_ratio"),   QStringLiteral("max_area_ratio"),
                        QStringLiteral("duplicate_distance_m"), QStringLiteral("morphology"),
                        QStringLiteral("online_color_update"), QStringLiteral("online_update_every_frames"),
                        QStringLiteral("auto_exposure")};
constexpr int kMaxOnlineEvery_frames = 100000;

void readTeam(StrictJson &json, const QJsonObject &teams, const QString &name, PatternScheme &scheme, int &thesisId)
{
    const QString path = QStringLiteral("teams.") + name;
    const QJsonObject t = json.object(teams, QStringLiteral("teams"), name);
    json.allowOnly(t, path, {QStringLiteral("pattern"), QStringLiteral("thesis_id")});
    const QString pattern = json.string(t, path, QStringLiteral("pattern"));
    if (json.ok()) {
        if (pattern == QLatin1String("ssl"))
            scheme = PatternScheme::SslStandard;
        else if (pattern == QLatin1String("thesis"))
            scheme = PatternScheme::Thesis;
        else
            json.fail(path + QStringLiteral(".pattern"), QStringLiteral("\"%1\" must be \"ssl\" or \"thesis\"").arg(pattern));
    }
    thesisId = json.integer(t, path, QStringLiteral("thesis_id"), 0, 15);
}

} // namespace

VisionConfigLoad VisionConfigFile::load(const QString &path)
{
    return StrictJsonFile::load<VisionConfigLoad>(path, &VisionConfigFile::parse);
}

VisionConfigLoad VisionConfigFile::parse(const QByteArray &text, const QString &sourceName)
{
    StrictJson json(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(json, text, root, formatName(), kVersion, kKeys))
        return {std::nullopt, json.error()};
    VisionConfig c;
    const QJsonObject teams = json.object(root, QString(), QStringLiteral("teams"));
    json.allowOnly(teams, QStringLiteral("teams"), {QStringLiteral("blue"), QStringLiteral("yellow")});
    readTeam(json, teams, QStringLiteral("blue"), c.blueScheme, c.thesisBlueId);
    readTeam(json, teams, QStringLiteral("yellow"), c.yellowScheme, c.thesisYellowId);
    c.robotHeight_m = json.number(root, QString(), QStringLiteral("robot_height_m"), 0.0, 1.0, true);
    c.ballRadius_m = json.number(root, QString(), QStringLiteral("ball_radius_m"), 0.0, 0.2, true);
    c.thesisFrontMin_m = json.number(root, QString(), QStringLiteral("thesis_front_min_m"), 0.0, 0.2);
    c.thesisFrontMax_m = json.number(root, QString(), QStringLiteral("thesis_front_max_m"), 0.0, 0.2, true);
    if (json.ok() && c.thesisFrontMax_m <= c.thesisFrontMin_m)
        json.fail(QStringLiteral("thesis_front_max_m"), QStringLiteral("must be above thesis_front_min_m"));
    c.markerTolerance_m = json.number(root, QString(), QStringLiteral("marker_tolerance_m"), 0.0, 0.05, true);
    c.minAreaRatio = json.number(root, QString(), QStringLiteral("min_area_ratio"), 0.0, 1.0);
    c.maxAreaRatio = json.number(root, QString(), QStringLiteral("max_area_ratio"), 1.0, 100.0);
    c.duplicateDistance_m = json.number(root, QString(), QStringLiteral("duplicate_distance_m"), 0.0, 1.0);
    c.morphology = json.boolean(root, QString(), QStringLiteral("morphology"));
    // Optional (issue 17's online colour update; files from before it leave it off).
    if (root.contains(QStringLiteral("online_color_update")))
        c.onlineColorUpdate = json.boolean(root, QString(), QStringLiteral("online_color_update"));
    if (root.contains(QStringLiteral("online_update_every_frames")))
        c.onlineUpdateEvery_frames =
            json.integer(root, QString(), QStringLiteral("online_update_every_frames"), 1, kMaxOnlineEvery_frames);
    if (root.contains(QStringLiteral("auto_exposure")))
        c.autoExposure = json.boolean(root, QString(), QStringLiteral("auto_exposure"));
    if (!json.ok())
        return {std::nullopt, json.error()};
    return {c, QString()};
}

QByteArray VisionConfigFile::serialize(const VisionConfig &c)
{
    auto team = [](PatternScheme s, int id) {
        return QJsonObject{{"pattern", s == PatternScheme::Thesis ? "thesis" : "ssl"}, {"thesis_id", id}};
    };
    const QJsonObject root{{"format", formatName()},
                           {"version", kVersion},
                           {"teams", QJsonObject{{"blue", team(c.blueScheme, c.thesisBlueId)},
                                                 {"yellow", team(c.yellowScheme, c.thesisYellowId)}}},
                           {"robot_height_m", c.robotHeight_m},
                           {"ball_radius_m", c.ballRadius_m},
                           {"thesis_front_min_m", c.thesisFrontMin_m},
                           {"thesis_front_max_m", c.thesisFrontMax_m},
                           {"marker_tolerance_m", c.markerTolerance_m},
                           {"min_area_ratio", c.minAreaRatio},
                           {"max_area_ratio", c.maxAreaRatio},
                           {"duplicate_distance_m", c.duplicateDistance_m},
                           {"morphology", c.morphology},
                           {"online_color_update", c.onlineColorUpdate},
                           {"online_update_every_frames", c.onlineUpdateEvery_frames},
                           {"auto_exposure", c.autoExposure}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace ssl::vision
