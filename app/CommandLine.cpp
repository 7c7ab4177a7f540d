#include "CommandLine.h"

#include "ControlCommand.h"
#include "RunCommand.h"
#include "FormationCommand.h"
#include "GuiCommand.h"
#include "GuiOptions.h"
#include "ListenCommand.h"
#include "LogCommand.h"
#include "MatchCommand.h"
#include "SimCommand.h"
#include "VisionCommand.h"
#include "VisionCalibrateCommand.h"
#include "CalibrateCommand.h"
#include "FieldEmulatorCommand.h"
#include "WheelCommand.h"

#include <algorithm>

#include <QCommandLineParser>

namespace ssl::app {

CommandLine::CommandLine()
{
    m_subcommands.push_back(std::make_unique<ControlCommand>());
    m_subcommands.push_back(std::make_unique<SimCommand>());
    m_subcommands.push_back(std::make_unique<VisionCommand>());
    m_subcommands.push_back(std::make_unique<VisionCalibrateCommand>());
    m_subcommands.push_back(std::make_unique<CalibrateCommand>());
    m_subcommands.push_back(std::make_unique<RunCommand>());
    m_subcommands.push_back(std::make_unique<FormationCommand>());
    m_subcommands.push_back(std::make_unique<LogCommand>());
    m_subcommands.push_back(std::make_unique<ListenCommand>());
    m_subcommands.push_back(std::make_unique<FieldEmulatorCommand>());
    m_subcommands.push_back(std::make_unique<WheelCommand>());
    m_subcommands.push_back(std::make_unique<MatchCommand>());
    m_subcommands.push_back(std::make_unique<GuiCommand>());
}

Subcommand *CommandLine::find(const QString &name) const
{
    for (const auto &s : m_subcommands)
        if (s->name() == name)
            return s.get();
    return nullptr;
}

bool CommandLine::isHeadless(const QStringList &args) const
{
    for (int i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (const int n = GuiOptions::qtOptionLength(args, i)) {
            i += n - 1;
            continue;
        }
        if (a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("--help-all") ||
            a == QLatin1String("-v") || a == QLatin1String("--version"))
            return true;
        if (a == QLatin1String("gui")) {
            // The window on given ports; only its --help is answered headless.
            const QStringList rest = args.mid(i + 1);
            return rest.contains(QStringLiteral("--help")) || rest.contains(QStringLiteral("-h"));
        }
        if (!a.startsWith(QLatin1Char('-')) || a.startsWith(QLatin1String("--")))
            return true; // a command, or a long option of ours: errors are reported headless too
    }
    return false;
}

void CommandLine::useUtf8(QTextStream &stream)
{
    stream.setCodec("UTF-8");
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
    // The summaries start two spaces after the longest name ("vision-calibrate" ran into its summary).
    int width = 0;
    for (const auto &s : m_subcommands)
        width = std::max(width, static_cast<int>(s->name().size()));
    for (const auto &s : m_subcommands)
        text += QStringLiteral("  %1  %2\n").arg(s->name(), -width).arg(s->summary());
    return text;
}

int CommandLine::runHeadless(const QStringList &args, QTextStream &out, QTextStream &err) const
{
    // The top level only knows --help and --version; everything from the
    // command name on belongs to the command.
    QCommandLineParser p;
    p.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsPositionalArguments);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help"), QStringLiteral("help-all")},
                                  QStringLiteral("Show this help."));
    const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")}, QStringLiteral("Show the version."));
    p.addOption(help);
    p.addOption(version);
    p.addPositionalArgument(QStringLiteral("command"), QStringLiteral("The command to run."));
    if (!p.parse(args)) {
        err << "ssl-station: " << p.errorText() << "\n\n" << topLevelHelp();
        return 2;
    }
    if (p.isSet(version)) {
        out << "ssl-station " << SSL_STATION_VERSION << "\n";
        return 0;
    }
    const QStringList positional = p.positionalArguments();
    if (p.isSet(help) || positional.isEmpty()) {
        out << topLevelHelp();
        return 0;
    }
    Subcommand *cmd = find(positional.first());
    if (!cmd) {
        err << "ssl-station: unknown command \"" << positional.first() << "\"\n\n" << topLevelHelp();
        return 2;
    }
    QStringList rest{QStringLiteral("ssl-station %1").arg(cmd->name())};
    rest += positional.mid(1);
    return cmd->run(rest, out, err);
}

} // namespace ssl::app
