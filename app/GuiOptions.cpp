#include "GuiOptions.h"

#include <QCommandLineParser>

#include <algorithm>

namespace ssl::app {

namespace {
struct Parser
{
    QCommandLineParser p;
    QCommandLineOption scenario{"scenario", "Scenario name or file for the simulator (default: the last one).",
                                "NAME|FILE"};
    QCommandLineOption source{"source",
                              "Detection source: sim, sim-frames (rendered cameras + vision), camera:SPEC,\n"
                              "ssl-vision[:ADDR:PORT] (default 224.5.23.2:10006), log:FILE.",
                              "SPEC"};
    QCommandLineOption calib{"calib", "Calibration file of a camera: source.", "FILE"};
    QCommandLineOption sink{"sink",
                            "Command sink: simulator, none, grsim[:ADDR:PORT] (default 127.0.0.1:20011),\n"
                            "sim-protocol[:ADDR][@PORT[,CONTROL]] (league simulation protocol; default 127.0.0.1,\n"
                            "port 10301 blue / 10302 yellow), radio:PORT[@BAUD] (an XBee on a serial port).",
                            "SPEC"};
    QCommandLineOption team{"team", "The team the station plays: blue or yellow (default: the last one).", "TEAM"};
    QCommandLineOption motion{"motion", "How goals are driven: planned (default) or thesis (go-to-point).",
                              "planned|thesis"};
    QCommandLineOption playbook{"playbook",
                                "Who plays: operator (default: robots do only what they are told), station (the match AI)\n"
                                "or baseline (the simple opponent).",
                                "operator|station|baseline"};
    QCommandLineOption referee{"referee", "Follow the game controller (default group 224.5.23.1:10003)."};
    QCommandLineOption refereeAt{"referee-at", "Follow the game controller on this ADDR:PORT[@IFACE].", "ADDR:PORT"};
    QCommandLineOption layout{"layout",
                              "Window layout: match, vision, controller, formations, replay (default: the last one).",
                              "NAME"};
    QCommandLineOption dock{"dock",
                            "Open this dock on top of the layout (repeatable): robots, camera, controller, wheel,\n"
                            "formation, log, referee, simulator.",
                            "NAME"};
    QCommandLineOption match{"match",
                             "A live match on the simulator: the station plays its team (Station playbook), an\n"
                             "engine with this playbook the other, the simulator referee on: baseline or station.",
                             "PLAYBOOK"};
    QCommandLineOption division{"division", "The match's division: a (12 x 9 m, 11 robots) or b (default).", "a|b"};
    QCommandLineOption highContrast{"high-contrast", "High-contrast colours for a bright hall."};
    QCommandLineOption normalContrast{"normal-contrast", "The normal colours."};

    Parser()
    {
        p.setApplicationDescription(QStringLiteral("Opens the station's window on the given ports."));
        p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
        p.addHelpOption();
        for (const QCommandLineOption *o : {&scenario, &source, &calib, &sink, &team, &motion, &playbook, &referee, &refereeAt,
                                            &layout, &dock, &match, &division, &highContrast, &normalContrast})
            p.addOption(*o);
    }
};
} // namespace

const QStringList &GuiOptions::dockNames()
{
    static const QStringList names{"robots", "camera", "controller", "wheel", "formation", "log", "referee", "simulator"};
    return names;
}

QString GuiOptions::dockObjectName(const QString &dock)
{
    if (dock == QLatin1String("robots"))
        return QStringLiteral("robotStatusDock");
    if (dock == QLatin1String("controller"))
        return QStringLiteral("controllerDesignDock");
    if (dock == QLatin1String("wheel"))
        return QStringLiteral("wheelTestDock");
    if (dock == QLatin1String("log"))
        return QStringLiteral("logPlayerDock");
    return dock + QStringLiteral("Dock"); // camera, formation, referee, simulator
}

int GuiOptions::qtOptionLength(const QStringList &args, int i)
{
    static const QStringList withValue{"-platform", "-display", "-style", "-geometry", "-qwindowgeometry",
                                       "-title", "-platformtheme", "-plugin", "-qwindowtitle", "-qwindowicon",
                                       "-stylesheet", "-session"};
    static const QStringList flags{"-reverse", "-sync", "-nograb", "-dograb", "-widgetcount"};
    if (i >= args.size())
        return 0;
    if (withValue.contains(args[i]))
        return std::min(2, static_cast<int>(args.size()) - i);
    return flags.contains(args[i]) ? 1 : 0;
}

bool GuiOptions::isGuiCommand(const QStringList &args)
{
    // The first argument that is not one of Qt's window options names the command.
    for (int i = 1; i < args.size();) {
        if (const int n = qtOptionLength(args, i)) {
            i += n;
            continue;
        }
        return args[i] == QLatin1String("gui");
    }
    return false;
}

std::optional<GuiOptions> GuiOptions::parse(const QStringList &args, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<GuiOptions> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    QStringList rest{QStringLiteral("ssl-station gui")};
    bool seen = false;
    for (int i = 1; i < args.size();) {
        if (const int n = qtOptionLength(args, i)) {
            i += n; // QApplication's, not ours
            continue;
        }
        if (!seen && args[i] == QLatin1String("gui"))
            seen = true;
        else
            rest << args[i];
        ++i;
    }
    Parser p;
    if (!p.p.parse(rest))
        return fail(p.p.errorText());
    if (!p.p.positionalArguments().isEmpty())
        return fail(QStringLiteral("unexpected argument \"%1\"").arg(p.p.positionalArguments().first()));
    GuiOptions o;
    o.scenario = p.p.value(p.scenario);
    o.source = p.p.value(p.source);
    o.calibration = p.p.value(p.calib);
    o.sink = p.p.value(p.sink);
    if (p.p.isSet(p.team)) {
        o.team = parseTeam(p.p.value(p.team));
        if (!o.team)
            return fail(QStringLiteral("--team must be blue or yellow, not \"%1\"").arg(p.p.value(p.team)));
    }
    if (p.p.isSet(p.motion)) {
        o.motion = loop::parseMotionMode(p.p.value(p.motion));
        if (!o.motion)
            return fail(QStringLiteral("--motion must be planned or thesis, not \"%1\"").arg(p.p.value(p.motion)));
    }
    if (p.p.isSet(p.playbook)) {
        o.playbook = loop::parsePlaybook(p.p.value(p.playbook));
        if (!o.playbook)
            return fail(QStringLiteral("--playbook must be operator, station or baseline, not \"%1\"").arg(p.p.value(p.playbook)));
    }
    o.referee = p.p.isSet(p.referee) || p.p.isSet(p.refereeAt);
    o.refereeEndpoint = p.p.value(p.refereeAt);
    o.layout = p.p.value(p.layout);
    static const QStringList layouts{"match", "vision", "controller", "formations", "replay"};
    if (p.p.isSet(p.layout) && !layouts.contains(o.layout))
        return fail(QStringLiteral("--layout must be one of %1, not \"%2\"").arg(layouts.join(QStringLiteral(", ")), o.layout));
    o.docks = p.p.values(p.dock);
    for (const QString &d : o.docks)
        if (!dockNames().contains(d))
            return fail(QStringLiteral("--dock must be one of %1, not \"%2\"").arg(dockNames().join(QStringLiteral(", ")), d));
    if (p.p.isSet(p.match)) {
        o.match = loop::parsePlaybook(p.p.value(p.match));
        if (!o.match || *o.match == loop::Playbook::Operator)
            return fail(QStringLiteral("--match must be baseline or station, not \"%1\"").arg(p.p.value(p.match)));
    }
    if (p.p.isSet(p.division)) {
        const QString d = p.p.value(p.division).toLower();
        if (d != QLatin1String("a") && d != QLatin1String("b"))
            return fail(QStringLiteral("--division must be a or b, not \"%1\"").arg(p.p.value(p.division)));
        if (!o.match)
            return fail(QStringLiteral("--division is for --match"));
        o.divisionA = d == QLatin1String("a");
    }
    if (o.match && (!o.scenario.isEmpty() || !(o.source.isEmpty() || o.source == QLatin1String("sim"))))
        return fail(QStringLiteral("--match plays on the simulator's own match scenario (no --scenario or --source)"));
    if (p.p.isSet(p.highContrast) && p.p.isSet(p.normalContrast))
        return fail(QStringLiteral("--high-contrast and --normal-contrast exclude each other"));
    if (p.p.isSet(p.highContrast) || p.p.isSet(p.normalContrast))
        o.highContrast = p.p.isSet(p.highContrast);
    for (const auto &[name, value] : {std::pair{QStringLiteral("--scenario"), o.scenario},
                                      std::pair{QStringLiteral("--source"), o.source},
                                      std::pair{QStringLiteral("--calib"), o.calibration},
                                      std::pair{QStringLiteral("--sink"), o.sink},
                                      std::pair{QStringLiteral("--referee-at"), o.refereeEndpoint}})
        if (p.p.isSet(name.mid(2)) && value.trimmed().isEmpty())
            return fail(QStringLiteral("%1 needs a value").arg(name));
    const bool simSource = o.source.isEmpty() || o.source == QLatin1String("sim") || o.source == QLatin1String("sim-frames");
    if (!o.scenario.isEmpty() && !simSource)
        return fail(QStringLiteral("--scenario is for the simulator; the source is \"%1\"").arg(o.source));
    if (o.source.startsWith(QLatin1String("camera:")) && o.calibration.isEmpty())
        return fail(QStringLiteral("a camera: source needs --calib FILE (make one with ssl-station calibrate, or in "
                                   "the camera dock)"));
    if (!o.calibration.isEmpty() && !o.source.startsWith(QLatin1String("camera:")))
        return fail(QStringLiteral("--calib is for a camera: source"));
    if (o.sink == QLatin1String("simulator") && !simSource)
        return fail(QStringLiteral("--sink simulator needs the simulator as the source"));
    return o;
}

QString GuiOptions::help()
{
    Parser p;
    // Qt's own first line names the running binary; ours names the command.
    QString text = p.p.helpText();
    text = QStringLiteral("Usage: ssl-station gui [options]") + text.mid(text.indexOf(QLatin1Char('\n')));
    return text + QStringLiteral(
                                "\nExamples:\n"
                                "  ssl-station gui --scenario thesis-testbed\n"
                                "  ssl-station gui --source ssl-vision --sink radio:/dev/ttyUSB0@115200 --referee\n"
                                "  ssl-station gui --source log:match.log.gz --layout replay\n"
                                "  ssl-station gui --match baseline --division b\n"
                                "  ssl-station gui --dock simulator (the realism knobs of the built-in simulator)\n"
                                "\nWhat the options do not set comes from the last session (window, layouts,\n"
                                "source, sink, team, files in use); a remembered file that cannot be read is\n"
                                "reported and skipped.\n");
}

} // namespace ssl::app
