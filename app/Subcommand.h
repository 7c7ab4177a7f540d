#pragma once

#include <QString>
#include <QStringList>
#include <QTextStream>

namespace ssl::app {

// One headless `ssl-station <name> …` command. run() gets the arguments after
// the subcommand name (argv[0] first, as QCommandLineParser expects) and
// returns the process exit code: 0 ok, 1 failure, 2 bad usage.
class Subcommand
{
public:
    virtual ~Subcommand() = default;
    virtual QString name() const = 0;
    virtual QString summary() const = 0;
    virtual int run(const QStringList &args, QTextStream &out, QTextStream &err) = 0;
};

} // namespace ssl::app
