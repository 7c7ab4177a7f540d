#pragma once

#include "lti/TimeSeries.h"

#include <QString>

#include <optional>

namespace ssl::lti {

// Reads measured step responses: two columns, time and value, one sample per
// line. Separators: comma, semicolon, tab or spaces. Lines starting with '#'
// are comments. An optional header row names the columns; a time column
// named "…ms…" (e.g. "t_ms") is read in milliseconds, otherwise seconds.
// This is also the format the firmware's step-test export writes.
struct StepCsvRead
{
    std::optional<TimeSeries> series;
    QString error; // names the file and line
};

class StepCsv
{
public:
    static StepCsvRead read(const QString &path);
    static StepCsvRead parse(const QByteArray &text, const QString &sourceName);
    static QByteArray format(const TimeSeries &series, const QString &valueName = QStringLiteral("value"));
};

} // namespace ssl::lti
