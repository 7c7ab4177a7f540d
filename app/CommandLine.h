#pragma once

#include "Subcommand.h"

#include <memory>
#include <vector>

namespace ssl::app {

// The top level of `ssl-station`: no subcommand opens the main window, a
// subcommand runs headless. Decides that before any QApplication exists, so
// headless runs never need a display.
class CommandLine
{
public:
    CommandLine();

    // True when the arguments ask for a subcommand, --help or --version.
    bool isHeadless(const QStringList &args) const;
    // Runs the headless part; returns the exit code.
    int runHeadless(const QStringList &args, QTextStream &out, QTextStream &err) const;
    // The top-level usage text, listing the commands.
    QString topLevelHelp() const;
    // Every stream the command line writes through is UTF-8 (Qt 5 would use
    // the locale's codec, Latin-1 under LANG=C: "12 × 9 m" came out as "12 Ã 9 m").
    static void useUtf8(QTextStream &stream);

    const std::vector<std::unique_ptr<Subcommand>> &subcommands() const { return m_subcommands; }

private:
    Subcommand *find(const QString &name) const;
    std::vector<std::unique_ptr<Subcommand>> m_subcommands;
};

} // namespace ssl::app
