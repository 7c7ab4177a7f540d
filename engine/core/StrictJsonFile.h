#pragma once

#include "core/StrictJson.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <utility>

namespace ssl {

// What every strict configuration reader (colour thresholds, vision config,
// calibration, network, scenario, tracker, wheel motor, formation template)
// does around its own fields, written once:
//  - read(): the whole file, at most kMaxBytes (a config file is a few kB; a
//    wrong path to a video must not be read into memory); paths starting
//    with ':' come from the engine's built-in resources. Errors name the path:
//    "PATH: cannot open (why)", "PATH: too large (more than M bytes)".
//  - load<Load>(path, parse): read() and hand the text to parse(text, path);
//    for readers whose result is { std::optional<T>, QString error }.
//  - write(): the other way, atomically (QSaveFile: a crash mid-write keeps
//    the old file); "PATH: cannot write (why)", empty when saved.
//  - header(): parse the document into its root object, allow only `keys` at
//    the top, and check "format" (must equal `format`) and "version" (an
//    integer; only `version` is read): the first lines of every parse().
class StrictJsonFile
{
public:
    static constexpr qint64 kMaxBytes = 16 * 1024 * 1024;

    static std::optional<QByteArray> read(const QString &path, QString &error, qint64 maxBytes = kMaxBytes);

    template <class Load, class Parse>
    static Load load(const QString &path, Parse &&parse)
    {
        QString error;
        const std::optional<QByteArray> text = read(path, error);
        if (!text)
            return Load{std::nullopt, error};
        return std::forward<Parse>(parse)(*text, path);
    }

    static QString write(const QString &path, const QByteArray &text);

    // False when the text is not a JSON object (nothing more can be read);
    // otherwise true, with any problem of the header in json.error().
    static bool header(StrictJson &json, const QByteArray &text, QJsonObject &root, const QString &format,
                       int version, const QStringList &keys);
};

} // namespace ssl
