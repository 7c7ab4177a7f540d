#include "GuiCommand.h"

#include "GuiOptions.h"

namespace ssl::app {

int GuiCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    if (args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h"))) {
        out << GuiOptions::help();
        return 0;
    }
    // Reached only when the window cannot be opened from here (a test, or a
    // caller that runs commands headless): check the options at least.
    QString why;
    if (!GuiOptions::parse(QStringList{QStringLiteral("ssl-station")} + QStringList{name()} + args.mid(1), &why)) {
        err << "ssl-station gui: " << why << "\n\n" << GuiOptions::help();
        return 2;
    }
    err << "ssl-station gui: opens a window; run it from a desktop session (or with -platform offscreen)\n";
    return 1;
}

} // namespace ssl::app
