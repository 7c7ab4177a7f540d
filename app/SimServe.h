#pragma once

#include "sim/Scenario.h"

#include <QCommandLineOption>
#include <QList>
#include <QTextStream>

class QCommandLineParser;

namespace ssl::app {

// `ssl-station sim --serve`: the built-in simulator as a server of the
// league's simulation protocol (sim::SimProtocolServer) on the wall clock,
// and the realism knobs as flags over the scenario's values.
class SimServe
{
public:
    static QList<QCommandLineOption> options();
    // The realism flags given on the command line into the scenario; false with a message.
    static bool applyRealism(const QCommandLineParser &p, sim::Scenario &scenario, QString &error);
    // Runs until Ctrl+C or --duration (0: no limit). Exit code.
    static int run(const QCommandLineParser &p, const sim::Scenario &scenario, QTextStream &out, QTextStream &err);
};

} // namespace ssl::app
