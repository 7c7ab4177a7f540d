#include "FormationTemplateFile.h"

#include "core/StrictJsonFile.h"

#include <QJsonArray>

#include <cmath>

namespace ssl::ai {

FormationTemplateLoad FormationTemplateFile::load(const QString &path)
{
    return StrictJsonFile::load<FormationTemplateLoad>(path, &FormationTemplateFile::parse);
}

QString FormationTemplateFile::builtInPath(const QString &name) { return QStringLiteral(":/formations/%1.json").arg(name); }

FormationTemplateLoad FormationTemplateFile::parse(const QByteArray &json, const QString &sourceName)
{
    StrictJson j(sourceName);
    QJsonObject root;
    if (!StrictJsonFile::header(j, json, root, QStringLiteral("ssl-station formation template"), 1,
                                {"format", "version", "name", "description", "points_m", "scaling"}))
        return {std::nullopt, j.error()};
    FormationTemplate t;
    t.name = j.string(root, {}, "name");
    j.string(root, {}, "description");
    t.scaling = j.boolean(root, {}, "scaling");
    if (!j.ok())
        return {std::nullopt, j.error()};
    const QJsonValue pts = root.value("points_m");
    if (!pts.isArray()) {
        j.fail("points_m", "must be an array of [x, y]");
        return {std::nullopt, j.error()};
    }
    const QJsonArray a = pts.toArray();
    for (int i = 0; i < a.size(); ++i) {
        const QJsonArray p = a[i].toArray();
        if (!a[i].isArray() || p.size() != 2 || !p[0].isDouble() || !p[1].isDouble() ||
            !std::isfinite(p[0].toDouble()) || !std::isfinite(p[1].toDouble())) {
            j.fail(QStringLiteral("points_m[%1]").arg(i), "must be [x, y] with two finite numbers");
            return {std::nullopt, j.error()};
        }
        t.points.emplace_back(p[0].toDouble(), p[1].toDouble());
    }
    if (t.points.size() < 2) {
        j.fail("points_m", "needs at least 2 points");
        return {std::nullopt, j.error()};
    }
    for (size_t i = 0; i < t.points.size(); ++i)
        for (size_t k = i + 1; k < t.points.size(); ++k)
            if ((t.points[i] - t.points[k]).norm() < 1e-9) {
                j.fail(QStringLiteral("points_m[%1]").arg(k), QStringLiteral("repeats points_m[%1]").arg(i));
                return {std::nullopt, j.error()};
            }
    return {t, {}};
}

} // namespace ssl::ai
