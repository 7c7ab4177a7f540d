#include "FormationCommand.h"

#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTemplateFile.h"
#include "sim/ScenarioFile.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace ssl::app {

using namespace ssl::ai;

namespace {

bool parsePositions(const QString &text, Points2 &out, QString &error)
{
    for (const QString &pair : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const QStringList xy = pair.split(QLatin1Char(','));
        bool okX = false, okY = false;
        const double x = xy.size() == 2 ? xy[0].trimmed().toDouble(&okX) : 0.0;
        const double y = xy.size() == 2 ? xy[1].trimmed().toDouble(&okY) : 0.0;
        if (!okX || !okY) {
            error = QStringLiteral("--positions: \"%1\" is not \"x,y\"").arg(pair.trimmed());
            return false;
        }
        out.emplace_back(x, y);
    }
    return true;
}

QJsonObject toJson(const FormationResult &r)
{
    QJsonArray targets;
    for (const auto &t : r.targets)
        targets.append(QJsonArray{t.x(), t.y()});
    return QJsonObject{{"method", QString::fromStdString(r.method)},
                       {"targets", targets},
                       {"total_displacement", r.totalDisplacement},
                       {"max_displacement", r.maxDisplacement},
                       {"min_spacing", r.minSpacing},
                       {"time_us", r.time_us},
                       {"description", QString::fromStdString(r.description)}};
}

struct ThesisRow
{
    const char *method;
    double total;  // thesis units
    double timeMs; // thesis execution time
};

QString fmt(double v, int precision = 1) { return QString::number(v, 'f', precision); }

int thesisReport(bool json, QTextStream &out, QTextStream &err)
{
    const sim::ScenarioLoad load = sim::ScenarioFile::load(sim::ScenarioFile::builtInPath("thesis-table-5-2"));
    if (!load.scenario) {
        err << "ssl-station formation: " << load.error << "\n";
        return 1;
    }
    // The scenario holds Table 5.2 in metres, centred on the field: (x, y)·100 + (375, 303.5)
    // gives the thesis's numbers back. The thesis calls them "units"; the scenario reads them
    // as centimetres. Every figure below is in those units.
    constexpr double kUnitsPerMetre = 100.0;
    const Eigen::Vector2d kOffset(375.0, 303.5);
    Points2 units;
    for (const auto &r : load.scenario->robots)
        units.push_back(r.position_m * kUnitsPerMetre + kOffset);
    FormationRequest request;
    request.positions = units;
    request.minSpacing = FormationRequest::kDefaultMinSpacing_m * kUnitsPerMetre; // 22 units = 2R + margin

    const std::vector<ThesisRow> line{{"heuristic", 427, 25}, {"brute_force", 304, 17}, {"least_squares", 309, 10}};
    const std::vector<ThesisRow> circle{{"heuristic", 882, 160}, {"brute_force", 434, 22800}};
    QJsonObject report;
    QString text;
    QTextStream t(&text);
    t << "Thesis Table 5.2 (units = cm): ";
    for (size_t i = 0; i < units.size(); ++i)
        t << "R" << i + 1 << " (" << units[i].x() << ", " << units[i].y() << ")" << (i + 1 < units.size() ? ", " : "\n");
    t << "Ours: minimum spacing " << request.minSpacing << " units (2R + margin = 0.22 m) for optimal_spaced/min_max.\n";
    for (const FormationShape shape : {FormationShape::Line, FormationShape::Circle}) {
        request.shape = shape;
        const auto &thesis = shape == FormationShape::Line ? line : circle;
        t << "\n" << (shape == FormationShape::Line ? "Table 5.3 - line formation" : "Table 5.4 - circle formation") << "\n";
        t << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                 .arg("method", -15)
                 .arg("thesis total", 13)
                 .arg("our total", 10)
                 .arg("our max", 8)
                 .arg("min spacing", 12)
                 .arg("thesis time", 12)
                 .arg("our time", 11);
        QJsonArray rows;
        for (const std::string &m : FormationSolver::methods(shape)) {
            // Fastest of a few runs: the first call pays for cold caches and page faults.
            FormationResult r = FormationSolver::solve(request, m);
            for (int rep = 0; rep < 4; ++rep) {
                const FormationResult again = FormationSolver::solve(request, m);
                if (again.time_us < r.time_us)
                    r = again;
            }
            const ThesisRow *th = nullptr;
            for (const auto &row : thesis)
                if (m == row.method)
                    th = &row;
            const QString thesisTime = th ? (th->timeMs >= 1000 ? fmt(th->timeMs / 1000, 1) + " s" : fmt(th->timeMs, 0) + " ms")
                                          : QStringLiteral("-");
            const QString ourTime = r.time_us >= 1000 ? fmt(r.time_us / 1000, 2) + " ms" : fmt(r.time_us, 0) + " us";
            t << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                     .arg(QString::fromStdString(m), -15)
                     .arg(th ? fmt(th->total, 0) : QStringLiteral("-"), 13)
                     .arg(fmt(r.totalDisplacement), 10)
                     .arg(fmt(r.maxDisplacement), 8)
                     .arg(fmt(r.minSpacing), 12)
                     .arg(thesisTime, 12)
                     .arg(ourTime, 11);
            QJsonObject o = toJson(r);
            if (th) {
                o.insert("thesis_total_displacement", th->total);
                o.insert("thesis_time_ms", th->timeMs);
            }
            rows.append(o);
        }
        report.insert(shape == FormationShape::Line ? "line" : "circle", rows);
    }
    // The notes quote numbers derived independently (see docs/formations.md), not this run's.
    t << "\nNotes (where the thesis is wrong or unclear; numbers derived independently, docs/formations.md):\n"
         " - The heuristics and least squares reproduce the thesis: 427.2 (427), 309.4 (309), 881.5 (882).\n"
         " - Line brute force: the thesis's 304 is not the minimum of eq. 5.46. The exact minimum is 298.9,\n"
         "   the line through R1 and R5 - the heuristic's own line; the heuristic's 427 comes from spacing.\n"
         " - \"The heuristic requires %35 more displacement\": 427/304 = +40%, 427/309 = +38%, not 35%.\n"
         " - Circle brute force: the thesis's 434 is far above the minimum of eq. 5.60. In the box around\n"
         "   the robots (centre within bbox +- its diagonal, R <= 2 diagonals) the certified optimum is 227.9\n"
         "   (centre (759.1, -95.9), R = 652.3, a large circle); the thesis gives\n"
         "   no intervals, so its 434 cannot be reproduced.\n"
         " - Circle heuristic: only the literal reading \"R_max stays at angle alpha, the others take\n"
         "   alpha + j*2pi/n, j = 1..n-1\" gives 882; fixing R_min instead gives 1016.0.\n"
         " - Brute force, least squares and exact put robots anywhere on the line/circle (see min spacing):\n"
         "   they can stack robots. optimal_spaced and min_max keep them >= 2R + margin apart.\n"
         " - Times: thesis 10-25 ms (line), 0.16 s and 22.8 s (circle) against ours above.\n";
    t.flush();
    if (json) {
        report.insert("units", "cm");
        out << QJsonDocument(report).toJson(QJsonDocument::Indented);
    } else {
        out << text;
    }
    return 0;
}

} // namespace

int FormationCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Bring robots into a line, a circle or a template shape (thesis 5.3) and compare methods.\n"
        "Methods: heuristic, brute_force, least_squares (line), exact (optimum of the thesis's objective),\n"
        "optimal_spaced and min_max (equally spaced, pose + spacing + assignment optimised), or all."));
    p.addHelpOption();
    p.addOptions({
        {"positions", "Robot positions, \"x1,y1;x2,y2;...\" (m).", "XY"},
        {"shape", "line, circle, or template:FILE (a JSON template, or the name of a built-in one).", "SHAPE"},
        {"method", "A method name, or all (default).", "NAME"},
        {"min-spacing", "Minimum distance between neighbouring targets for our methods (default 0.22 m = 2R + 0.04).", "D"},
        {"grid-steps", "brute_force grid points per axis (default 1001 line, 201 circle; 2..1001).", "N"},
        {"report", "Print the thesis's Tables 5.3/5.4 next to ours (value: thesis).", "WHICH"},
        {"json", "Print JSON instead of text."},
    });
    if (!p.parse(args)) {
        err << "ssl-station formation: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    if (!p.positionalArguments().isEmpty()) {
        err << "ssl-station formation: unexpected argument \"" << p.positionalArguments().first() << "\"\n";
        return 2;
    }
    if (p.isSet("report")) {
        if (p.value("report") != QLatin1String("thesis")) {
            err << "ssl-station formation: --report knows only \"thesis\"\n";
            return 2;
        }
        return thesisReport(p.isSet("json"), out, err);
    }
    if (!p.isSet("positions")) {
        err << "ssl-station formation: --positions is required (or --report thesis)\n";
        return 2;
    }
    FormationRequest request;
    QString error;
    if (!parsePositions(p.value("positions"), request.positions, error)) {
        err << "ssl-station formation: " << error << "\n";
        return 2;
    }
    const QString shape = p.isSet("shape") ? p.value("shape") : QStringLiteral("line");
    if (shape == QLatin1String("line")) {
        request.shape = FormationShape::Line;
    } else if (shape == QLatin1String("circle")) {
        request.shape = FormationShape::Circle;
    } else if (shape.startsWith(QLatin1String("template:"))) {
        const QString file = shape.mid(9);
        const QString path = QFileInfo::exists(file) ? file : FormationTemplateFile::builtInPath(file);
        const FormationTemplateLoad load = FormationTemplateFile::load(path);
        if (!load.formation) {
            err << "ssl-station formation: " << load.error << "\n";
            return 1;
        }
        request.shape = FormationShape::Template;
        request.templatePoints = load.formation->points;
        request.templateScaling = load.formation->scaling;
    } else {
        err << "ssl-station formation: --shape must be line, circle or template:FILE, got \"" << shape << "\"\n";
        return 2;
    }
    if (p.isSet("min-spacing")) {
        bool ok = false;
        request.minSpacing = p.value("min-spacing").toDouble(&ok);
        if (!ok || !std::isfinite(request.minSpacing) || request.minSpacing < 0) {
            err << "ssl-station formation: --min-spacing needs a number >= 0, got \"" << p.value("min-spacing") << "\"\n";
            return 2;
        }
    }
    if (p.isSet("grid-steps")) {
        bool ok = false;
        const int steps = p.value("grid-steps").toInt(&ok);
        if (!ok || steps < 2 || steps > 1001) {
            err << "ssl-station formation: --grid-steps needs an integer in 2..1001, got \"" << p.value("grid-steps") << "\"\n";
            return 2;
        }
        request.lineBruteForce.aSteps = request.lineBruteForce.bSteps = steps;
        request.circleBruteForce.cxSteps = request.circleBruteForce.cySteps = request.circleBruteForce.rSteps = steps;
    }
    std::vector<std::string> methods;
    const QString method = p.isSet("method") ? p.value("method") : QStringLiteral("all");
    if (method == QLatin1String("all")) {
        methods = FormationSolver::methods(request.shape);
    } else if (FormationSolver::hasMethod(request.shape, method.toStdString())) {
        methods = {method.toStdString()};
    } else {
        QStringList known;
        for (const auto &m : FormationSolver::methods(request.shape))
            known << QString::fromStdString(m);
        err << "ssl-station formation: no method \"" << method << "\" for a " << QString::fromStdString(FormationSolver::shapeName(request.shape))
            << " (known: " << known.join(", ") << ", all)\n";
        return 2;
    }
    std::vector<FormationResult> results;
    for (const auto &m : methods) {
        results.push_back(FormationSolver::solve(request, m));
        if (!results.back().ok()) {
            err << "ssl-station formation: " << QString::fromStdString(m) << ": "
                << QString::fromStdString(results.back().error) << "\n";
            return 1;
        }
    }
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto &r : results)
            a.append(toJson(r));
        out << QJsonDocument(a).toJson(QJsonDocument::Indented);
        return 0;
    }
    out << QStringLiteral("%1 %2 %3 %4 %5  %6\n").arg("method", -15).arg("total", 9).arg("max", 8).arg("spacing", 8).arg("time", 11).arg("shape");
    for (const auto &r : results)
        out << QStringLiteral("%1 %2 %3 %4 %5  %6\n")
                   .arg(QString::fromStdString(r.method), -15)
                   .arg(fmt(r.totalDisplacement, 3), 9)
                   .arg(fmt(r.maxDisplacement, 3), 8)
                   .arg(fmt(r.minSpacing, 3), 8)
                   .arg(fmt(r.time_us, 0) + " us", 11)
                   .arg(QString::fromStdString(r.description));
    return 0;
}

} // namespace ssl::app
