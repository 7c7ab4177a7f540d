#pragma once
// Runs one `ssl-station <command> …` in-process and captures its output,
// for the command-line tests.
#include "CommandLine.h"

#include <QStringList>
#include <QTextStream>

struct CliRun
{
    int code = -1;
    QString out, err;
};

// `ssl-station ARGS…` (the command is the first argument, if any).
inline CliRun runCli(const QStringList &args)
{
    CliRun r;
    QTextStream out(&r.out), err(&r.err);
    r.code = ssl::app::CommandLine().runHeadless(QStringList{"ssl-station"} + args, out, err);
    out.flush();
    err.flush();
    return r;
}

inline CliRun runCommand(const QString &command, const QStringList &args)
{
    return runCli(QStringList{command} + args);
}
