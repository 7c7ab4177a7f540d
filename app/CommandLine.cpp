#include "CommandLine.h"

#include "ControlCommand.h"

#include <QCoreApplication>

namespace ssl::app {

CommandLine::CommandLine()
{
    m_subcommands.push_back(std::make_unique<ControlCommand>());
}

Subcommand *CommandLine::find(const QString &name) const
{
    for (const auto &s : m_subcommands)
        if (s->name() == name)
            return s.get();
    return nullptr;
}

namespace {
// Qt's own GUI options that take a value (QGuiApplication parses them).
bool takesQtValue(const QString &a)
{
    static const QStringList withValue{"-platform", "-display", "-style", "-geometry", "-qwindowgeometry",
                                       "-title", "-platformtheme", "-plugin", "-qwindowtitle", "-qwindowicon"};
    return withValue.contains(a);
}
} // namespace

bool CommandLine::isHeadless(const QStringList &args) const
{
    for (int i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (takesQtValue(a)) {
            ++i;
            continue;
        }
        if (a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("--help-all") ||
            a == QLatin1String("-v") || a == QLatin1String("--version"))
            return true;
        if (!a.startsWith(QLatin1Char('-')))
            return true; // a subcommand (or a typo of one, which gets its error headless)
    }
    return false;
}

QString CommandLine::topLevelHelp() const
{
    QString text = QStringLiteral("Usage: ssl-station [options] [command] [command options]\n"
                                  "Control station for a RoboCup Small Size League team.\n\n"
                                  "With no command, opens the main window.\n\n"
                                  "Options:\n"
                                  "  -h, --help     Show this help (or a command's: ssl-station <command> --help)\n"
                                  "  -v, --version  Show the version\n"
                                  "  -platform P    Qt platform plugin for the window (xcb, offscreen, …)\n\n"
                                  "Commands:\n");
    for (const auto &s : m_subcommands)
        text += QStringLiteral("  %1%2\n").arg(s->name(), -12).arg(s->summary());
    return text;
}

int CommandLine::runHeadless(const QStringList &args, QTextStream &out, QTextStream &err) const
{
    for (int i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (a == QLatin1String("-v") || a == QLatin1String("--version")) {
            out << "ssl-station " << SSL_STATION_VERSION << "\n";
            return 0;
        }
        if (a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("--help-all")) {
            out << topLevelHelp();
            return 0;
        }
        if (a.startsWith(QLatin1Char('-'))) {
            err << "ssl-station: unknown option " << a << " before the command\n" << topLevelHelp();
            return 2;
        }
        Subcommand *cmd = find(a);
        if (!cmd) {
            err << "ssl-station: unknown command \"" << a << "\"\n" << topLevelHelp();
            return 2;
        }
        QStringList rest{QStringLiteral("ssl-station %1").arg(a)};
        rest += args.mid(i + 1);
        return cmd->run(rest, out, err);
    }
    out << topLevelHelp();
    return 0;
}

} // namespace ssl::app
