#include "core/StrictJsonFile.h"

#include "core/Resources.h"

#include <QFile>
#include <QSaveFile>

namespace ssl {

namespace {
// "version" values outside this range are not even a version number.
constexpr int kMaxVersion = 1000;
} // namespace

std::optional<QByteArray> StrictJsonFile::read(const QString &path, QString &error, qint64 maxBytes)
{
    if (path.startsWith(QLatin1Char(':')))
        ensureResources();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error = QStringLiteral("%1: cannot open (%2)").arg(path, file.errorString());
        return std::nullopt;
    }
    // size() is 0 for pipes and some special files: read one byte past the
    // limit instead of trusting it.
    QByteArray text = file.read(maxBytes + 1);
    if (text.size() > maxBytes) {
        error = QStringLiteral("%1: too large (more than %2 bytes)").arg(path).arg(maxBytes);
        return std::nullopt;
    }
    if (file.error() != QFileDevice::NoError) {
        error = QStringLiteral("%1: cannot read (%2)").arg(path, file.errorString());
        return std::nullopt;
    }
    return text;
}

QString StrictJsonFile::write(const QString &path, const QByteArray &text)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit())
        return QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString());
    return QString();
}

bool StrictJsonFile::header(StrictJson &json, const QByteArray &text, QJsonObject &root, const QString &format,
                            int version, const QStringList &keys)
{
    if (!json.parse(text, root))
        return false;
    json.allowOnly(root, QString(), keys);
    if (json.ok() && json.string(root, QString(), QStringLiteral("format")) != format)
        json.fail(QStringLiteral("format"), QStringLiteral("must be \"%1\"").arg(format));
    const int found = json.ok() ? json.integer(root, QString(), QStringLiteral("version"), 1, kMaxVersion) : version;
    if (json.ok() && found != version)
        json.fail(QStringLiteral("version"),
                  QStringLiteral("%1 is not supported (this build reads %2)").arg(found).arg(version));
    return true;
}

} // namespace ssl
