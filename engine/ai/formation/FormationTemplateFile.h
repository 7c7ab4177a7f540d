#pragma once

#include "FormationResult.h"

#include <QString>

#include <optional>

namespace ssl::ai {

struct FormationTemplate
{
    QString name;
    Points2 points; // m, in the template's own frame
    bool scaling = true; // may the fit scale it
};

struct FormationTemplateLoad
{
    std::optional<FormationTemplate> formation;
    QString error; // names the file and the field
};

// Formation template files (resources/formations/), strict JSON:
//   { "format": "ssl-station formation template", "version": 1, "name": "…",
//     "description": "…", "points_m": [[x, y], …], "scaling": true }
class FormationTemplateFile
{
public:
    static FormationTemplateLoad load(const QString &path);
    static FormationTemplateLoad parse(const QByteArray &json, const QString &sourceName);
    // A built-in template: ":/formations/<name>.json".
    static QString builtInPath(const QString &name);
};

} // namespace ssl::ai
