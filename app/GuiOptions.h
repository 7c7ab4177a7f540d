#pragma once

#include "core/Team.h"
#include "loop/MotionMode.h"
#include "loop/Playbook.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace ssl::app {

// `ssl-station gui [options]`: the window, started on a given scenario,
// source, sink and referee — what a launcher at the field runs, e.g.
//   ssl-station gui --source ssl-vision --sink radio:/dev/ttyUSB0 --referee
// Parsed before the QApplication exists (a bad option is reported on stderr
// with exit code 2, no window); the specs themselves are PortFactory's and
// are checked when the window applies them.
struct GuiOptions
{
    QString scenario;      // built-in name or file; empty: the last one (or the demo)
    QString source;        // sim | sim-frames | camera:SPEC | ssl-vision[:ADDR:PORT] | log:FILE; empty: sim
    QString calibration;   // camera: source's calibration file
    QString sink;          // simulator | none | grsim[:ADDR:PORT] | radio:PORT[@BAUD]; empty: the source's default
    std::optional<Team> team; // the team the station plays; unset: the last one
    std::optional<loop::MotionMode> motion; // planned | thesis; unset: planned
    std::optional<loop::Playbook> playbook; // operator | station | baseline; unset: operator
    bool referee = false;  // follow the game controller
    QString refereeEndpoint; // ADDR:PORT; empty: the league's 224.5.23.1:10003
    QString layout;        // match | vision | controller | formations | replay; empty: the last one
    QStringList docks;     // --dock NAME (repeatable): docks opened on top of the layout (dockNames())
    std::optional<bool> highContrast; // --high-contrast / --normal-contrast; unset: the last one
    std::optional<loop::Playbook> match; // --match baseline|station: a live match against that playbook
    bool divisionA = false;              // --division a|b for the match (default b)

    // args: the whole command line ("ssl-station", "gui", options…), Qt's own
    // window options (-platform …) already removed by QApplication or not.
    static std::optional<GuiOptions> parse(const QStringList &args, QString *error);
    static QString help();
    // What --dock accepts, and each one's QDockWidget objectName.
    static const QStringList &dockNames();
    static QString dockObjectName(const QString &dock);
    static bool isGuiCommand(const QStringList &args);
    // Qt's own window options (QGuiApplication parses them): how many
    // arguments from args[i] on belong to one (0: not one of Qt's).
    static int qtOptionLength(const QStringList &args, int i);
};

} // namespace ssl::app
