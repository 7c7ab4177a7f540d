#include "core/StrictJson.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace ssl {

void StrictJson::fail(const QString &path, const QString &message)
{
    if (!m_error.isEmpty())
        return;
    const QString where = path.isEmpty() ? QString() : path + QStringLiteral(": ");
    m_error = (m_context.isEmpty() ? QString() : m_context + QStringLiteral(": ")) + where + message;
}

bool StrictJson::parse(const QByteArray &text, QJsonObject &root)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &err);
    if (err.error != QJsonParseError::NoError) {
        // Report a line number: offsets mean little to a person editing the file.
        const int line = static_cast<int>(text.left(err.offset).count('\n')) + 1;
        fail(QString(), QStringLiteral("invalid JSON at line %1: %2").arg(line).arg(err.errorString()));
        return false;
    }
    if (!doc.isObject()) {
        fail(QString(), QStringLiteral("the top level must be a JSON object"));
        return false;
    }
    root = doc.object();
    return true;
}

void StrictJson::allowOnly(const QJsonObject &object, const QString &path, const QStringList &known)
{
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (!known.contains(it.key())) {
            fail(join(path, it.key()),
                 QStringLiteral("unknown key (expected one of: %1)").arg(known.join(QStringLiteral(", "))));
            return;
        }
    }
}

QJsonValue StrictJson::require(const QJsonObject &parent, const QString &path, const QString &key)
{
    const auto it = parent.find(key);
    if (it == parent.end()) {
        fail(join(path, key), QStringLiteral("missing"));
        return {};
    }
    return it.value();
}

QJsonObject StrictJson::object(const QJsonObject &parent, const QString &path, const QString &key)
{
    const QJsonValue v = require(parent, path, key);
    if (ok() && !v.isObject())
        fail(join(path, key), QStringLiteral("must be an object"));
    return v.toObject();
}

double StrictJson::number(const QJsonObject &parent, const QString &path, const QString &key, double min,
                          double max, bool exclusiveMin)
{
    const QJsonValue v = require(parent, path, key);
    if (!ok())
        return 0.0;
    if (!v.isDouble()) {
        fail(join(path, key), QStringLiteral("must be a number"));
        return 0.0;
    }
    const double d = v.toDouble();
    const bool belowMin = exclusiveMin ? !(d > min) : !(d >= min);
    if (!std::isfinite(d) || belowMin || d > max) {
        const QString low = std::isfinite(min) ? QStringLiteral("%1 %2").arg(exclusiveMin ? ">" : ">=").arg(min)
                                               : QString();
        const QString high = std::isfinite(max) ? QStringLiteral("<= %1").arg(max) : QString();
        const QString range = low.isEmpty() ? high : (high.isEmpty() ? low : low + QStringLiteral(" and ") + high);
        fail(join(path, key), QStringLiteral("%1 is out of range (must be %2)").arg(d).arg(range));
        return 0.0;
    }
    return d;
}

int StrictJson::integer(const QJsonObject &parent, const QString &path, const QString &key, int min, int max)
{
    const double d = number(parent, path, key, min, max);
    if (ok() && std::floor(d) != d) {
        fail(join(path, key), QStringLiteral("must be a whole number"));
        return 0;
    }
    return static_cast<int>(d);
}

bool StrictJson::boolean(const QJsonObject &parent, const QString &path, const QString &key)
{
    const QJsonValue v = require(parent, path, key);
    if (ok() && !v.isBool())
        fail(join(path, key), QStringLiteral("must be true or false"));
    return v.toBool();
}

QString StrictJson::string(const QJsonObject &parent, const QString &path, const QString &key)
{
    const QJsonValue v = require(parent, path, key);
    if (ok() && !v.isString())
        fail(join(path, key), QStringLiteral("must be a string"));
    return v.toString();
}

QString StrictJson::join(const QString &path, const QString &key)
{
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

} // namespace ssl
