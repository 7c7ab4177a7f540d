#include "FormationTemplateFile.h"

#include "core/Resources.h"
#include "core/StrictJson.h"

#include <QFile>
#include <QJsonArray>

#include <cmath>

namespace ssl::ai {

FormationTemplateLoad FormationTemplateFile::load(const QString &path)
{
    ensureResources();
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {std::nullopt, QStringLiteral("%1: cannot open (%2)").arg(path, f.errorString())};
    return parse(f.readAll(), path);
}

QString FormationTemplateFile::builtInPath(const QString &name) { return QStringLiteral(":/formations/%1.json").arg(name); }

FormationTemplateLoad FormationTemplateFile::parse(const QByteArray &json, const QString &sourceName)
{
    StrictJson j(sourceName);
    QJsonObject root;
    if (!j.parse(json, root))
        return {std::nullopt, j.error()};
    j.allowOnly(root, {}, {"format", "version", "name", "description", "points_m", "scaling"});
    if (j.string(root, {}, "format") != QLatin1String("ssl-station formation template") && j.ok())
        j.fail("format", "must be \"ssl-station formation template\"");
    j.integer(root, {}, "version", 1, 1);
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
