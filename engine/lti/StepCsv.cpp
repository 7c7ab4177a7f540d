#include "lti/StepCsv.h"

#include <QFile>
#include <QRegularExpression>

#include <cmath>

namespace ssl::lti {

StepCsvRead StepCsv::read(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {std::nullopt, QStringLiteral("%1: cannot open: %2").arg(path, file.errorString())};
    return parse(file.readAll(), path);
}

StepCsvRead StepCsv::parse(const QByteArray &text, const QString &name)
{
    static const QRegularExpression separators(QStringLiteral("[,;\\t ]+"));
    TimeSeries series;
    double timeScale = 1.0;
    bool sawData = false;
    bool sawHeader = false;
    const QList<QByteArray> lines = text.split('\n');
    for (int i = 0; i < lines.size(); ++i) {
        const QString line = QString::fromUtf8(lines[i]).trimmed();
        const int lineNo = i + 1;
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList fields = line.split(separators, Qt::SkipEmptyParts);
        bool okT = false, okV = false;
        const double t = fields.size() >= 1 ? fields[0].toDouble(&okT) : 0.0;
        const double v = fields.size() >= 2 ? fields[1].toDouble(&okV) : 0.0;
        if (!okT || !okV) {
            if (!sawData && !sawHeader && fields.size() >= 2) {
                sawHeader = true; // column names
                if (fields[0].contains(QStringLiteral("ms"), Qt::CaseInsensitive))
                    timeScale = 1e-3;
                continue;
            }
            return {std::nullopt, QStringLiteral("%1: line %2: expected two numbers (time, value), got \"%3\"")
                                      .arg(name)
                                      .arg(lineNo)
                                      .arg(line.left(60))};
        }
        if (fields.size() > 2)
            return {std::nullopt,
                    QStringLiteral("%1: line %2: expected two columns, got %3").arg(name).arg(lineNo).arg(fields.size())};
        if (!std::isfinite(t) || !std::isfinite(v))
            return {std::nullopt, QStringLiteral("%1: line %2: value is not finite").arg(name).arg(lineNo)};
        const double ts = t * timeScale;
        if (!series.empty() && !(ts > series.t.back()))
            return {std::nullopt,
                    QStringLiteral("%1: line %2: time %3 does not increase").arg(name).arg(lineNo).arg(t)};
        series.append(ts, v);
        sawData = true;
    }
    if (series.empty())
        return {std::nullopt, QStringLiteral("%1: no samples").arg(name)};
    return {series, {}};
}

QByteArray StepCsv::format(const TimeSeries &series, const QString &valueName)
{
    QByteArray out = "t_s," + valueName.toUtf8() + "\n";
    for (size_t i = 0; i < series.size(); ++i)
        out += QByteArray::number(series.t[i], 'g', 10) + ',' + QByteArray::number(series.value[i], 'g', 10) + '\n';
    return out;
}

} // namespace ssl::lti
