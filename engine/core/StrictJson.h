#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <limits>

namespace ssl {

// Reads a JSON object strictly, for configuration files: every key must be
// known, present and of the right type and range. The first problem is kept,
// named by its dotted path ("plant.motor_tau_s: must be > 0"), and later reads
// return the fallback so the caller can stop at the end and report once.
class StrictJson
{
public:
    explicit StrictJson(QString context = {}) : m_context(std::move(context)) {}

    bool ok() const { return m_error.isEmpty(); }
    const QString &error() const { return m_error; }
    void fail(const QString &path, const QString &message);

    // Parses a whole document; the root must be an object.
    bool parse(const QByteArray &text, QJsonObject &root);

    // Fails on keys of `object` (at `path`) that are not in `known`.
    void allowOnly(const QJsonObject &object, const QString &path, const QStringList &known);

    QJsonObject object(const QJsonObject &parent, const QString &path, const QString &key);
    // A finite number with min < value ≤ max when exclusiveMin, else min ≤ value ≤ max.
    double number(const QJsonObject &parent, const QString &path, const QString &key, double min = -kInf,
                  double max = kInf, bool exclusiveMin = false);
    int integer(const QJsonObject &parent, const QString &path, const QString &key, int min, int max);
    bool boolean(const QJsonObject &parent, const QString &path, const QString &key);
    QString string(const QJsonObject &parent, const QString &path, const QString &key);

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    QJsonValue require(const QJsonObject &parent, const QString &path, const QString &key);
    static QString join(const QString &path, const QString &key);

    QString m_context;
    QString m_error;
};

} // namespace ssl
