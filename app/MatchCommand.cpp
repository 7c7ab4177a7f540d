#include "MatchCommand.h"

#include "loop/MatchRunner.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QLoggingCategory>

#include <cmath>

namespace ssl::app {

namespace {
constexpr double kMaxDuration_s = 3600.0;

QString pct(double share)
{
    return QString::number(100.0 * share, 'f', 1) + QStringLiteral(" %");
}

void printText(const loop::MatchResult &r, QTextStream &out)
{
    const auto both = [&](const QString &label, auto value) {
        out << QStringLiteral("%1 %2 %3\n").arg(label, -32).arg(value(r.blue), 14).arg(value(r.yellow), 14);
    };
    out << "match, division " << r.division.toUpper() << ", seed " << r.seed << ": " << r.duration_s
        << " s of play, " << QString::number(r.simulated_s, 'f', 1) << " s simulated in "
        << QString::number(r.wall_s, 'f', 1) << " s" << (r.finished ? "" : " (not finished)") << "\n";
    out << QStringLiteral("%1 %2 %3\n").arg(QString(), -32).arg("blue", 14).arg("yellow", 14);
    both("playbook", [](const loop::TeamMatchResult &t) { return loop::playbookName(t.playbook); });
    both("score", [](const loop::TeamMatchResult &t) { return QString::number(t.score); });
    both("possession", [](const loop::TeamMatchResult &t) { return pct(t.possession); });
    both("shots", [](const loop::TeamMatchResult &t) { return QString::number(t.shots); });
    both("passes completed/tried", [](const loop::TeamMatchResult &t) {
        return QStringLiteral("%1/%2").arg(t.passesCompleted).arg(t.passesAttempted);
    });
    for (const auto &[kind, n] : r.blue.fouls) {
        Q_UNUSED(n)
        both("foul " + kind, [k = kind](const loop::TeamMatchResult &t) { return QString::number(t.fouls.at(k)); });
    }
    for (const auto &[kind, c] : r.blue.setPieces) {
        Q_UNUSED(c)
        both(kind + " taken/called (goals)", [k = kind](const loop::TeamMatchResult &t) {
            const loop::SetPieceCount &s = t.setPieces.at(k);
            return QStringLiteral("%1/%2 (%3)").arg(s.taken).arg(s.awarded).arg(s.goals);
        });
    }
    both("ball placement done/tried", [](const loop::TeamMatchResult &t) {
        return QStringLiteral("%1/%2").arg(t.placementSuccesses).arg(t.placementAttempts);
    });
    out << "ball placement: " << r.placementSuccesses << " of " << r.placementAttempts << " within 30 s";
    if (r.placementUnfinished > 0)
        out << " (" << r.placementUnfinished << " still going at the end)";
    if (!r.placementTimes_s.empty())
        out << ", median " << QString::number(r.placementMedian_s, 'f', 2) << " s";
    out << "\n";
    out << "strategy (all stages before the output) per frame, thread CPU: p50 " << QString::number(r.strategyP50_ms, 'f', 3)
        << " ms, p99 " << QString::number(r.strategyP99_ms, 'f', 3) << " ms (wall clock p99 "
        << QString::number(r.strategyWallP99_ms, 'f', 3) << " ms)\n";
    if (!r.incidents.empty())
        out << "incidents (fouls, stalls and goals):\n";
    for (const loop::MatchIncident &i : r.incidents)
        out << "  " << QString::number(i.time_s, 'f', 1) << " s  " << i.kind
            << (i.team ? QStringLiteral(" %1%2").arg(teamName(*i.team), i.robot ? QString::number(i.robot->id) : QString())
                       : QString())
            << (i.duration_s > 0.0 ? QStringLiteral(" for %1 s").arg(i.duration_s, 0, 'f', 1) : QString()) << " in "
            << i.command << "\n";
    out << "stalls (> 20 s without the ball moving outside HALT/STOP): " << r.stalls << ", longest still "
        << QString::number(r.longestStill_s, 'f', 1) << " s\n";
    out << "referee commands: " << r.commands << "\n";
}
} // namespace

int MatchCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Play a simulated match on the built-in simulator: both teams run their firmware, one engine per team,\n"
        "the station's referee (goals, ball out, placement, free kicks, kickoffs, fouls), in virtual time."));
    p.addHelpOption();
    p.addOptions({
        {"blue", "Blue's playbook: station or baseline (default station).", "PLAYBOOK"},
        {"yellow", "Yellow's playbook: station or baseline (default baseline).", "PLAYBOOK"},
        {"division", "a (12 x 9 m, 11 robots) or b (9 x 6 m, 6 robots; default).", "DIV"},
        {"duration", "Playing time in seconds, both halves (default 300).", "S"},
        {"seed", "Seed of the simulator's noise (default 1).", "N"},
        {"referee-udp", "Also publish the referee's Referee messages to ADDR:PORT (a real field: 224.5.23.1:10003).",
         "ADDR:PORT"},
        {"referee-places", "The referee places the ball itself (no BALL_PLACEMENT for the teams)."},
        {"json", "Print one JSON object instead of text."},
    });
    if (!p.parse(args)) {
        err << "ssl-station match: " << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    if (!p.positionalArguments().isEmpty()) {
        err << "ssl-station match: unexpected argument \"" << p.positionalArguments().first() << "\"\n";
        return 2;
    }
    loop::MatchRunner::Setup setup;
    for (const char *team : {"blue", "yellow"}) {
        if (!p.isSet(team))
            continue;
        const auto pb = loop::parsePlaybook(p.value(team));
        if (!pb || *pb == loop::Playbook::Operator) {
            err << "ssl-station match: --" << team << " must be station or baseline, got \"" << p.value(team) << "\"\n";
            return 2;
        }
        (QLatin1String(team) == QLatin1String("blue") ? setup.blue : setup.yellow) = *pb;
    }
    if (p.isSet("division")) {
        const QString d = p.value("division").toLower();
        if (d != QLatin1String("a") && d != QLatin1String("b")) {
            err << "ssl-station match: --division must be a or b, got \"" << p.value("division") << "\"\n";
            return 2;
        }
        setup.divisionA = d == QLatin1String("a");
    }
    if (p.isSet("duration")) {
        bool ok = false;
        setup.duration_s = p.value("duration").toDouble(&ok);
        if (!ok || !std::isfinite(setup.duration_s) || setup.duration_s <= 0.0 || setup.duration_s > kMaxDuration_s) {
            err << "ssl-station match: --duration needs seconds in (0, 3600], got \"" << p.value("duration") << "\"\n";
            return 2;
        }
    }
    if (p.isSet("seed")) {
        bool ok = false;
        setup.seed = p.value("seed").toULongLong(&ok);
        if (!ok) {
            err << "ssl-station match: --seed needs a non-negative integer, got \"" << p.value("seed") << "\"\n";
            return 2;
        }
    }
    if (p.isSet("referee-udp")) {
        net::UdpEndpoint e;
        QString why;
        if (!net::UdpEndpoint::parse(p.value("referee-udp"), e, &why) || e.port == 0 || e.address.isNull()) {
            err << "ssl-station match: --referee-udp: " << (why.isEmpty() ? QStringLiteral("needs ADDR:PORT") : why)
                << "\n";
            return 2;
        }
        setup.refereeUdp = e;
    }
    setup.teamsPlaceBall = !p.isSet("referee-places");
    // The engines' per-command log lines would bury the report.
    QLoggingCategory::setFilterRules(QStringLiteral("ssl.*.info=false"));
    loop::MatchRunner runner(setup);
    const loop::MatchResult r = runner.run();
    const QString publishError = runner.match().publishError();
    if (!publishError.isEmpty())
        err << "ssl-station match: " << publishError << "\n";
    if (p.isSet("json"))
        out << QJsonDocument(r.toJson()).toJson(QJsonDocument::Indented);
    else
        printText(r, out);
    return r.finished ? 0 : 1;
}

} // namespace ssl::app
