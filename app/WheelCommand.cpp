#include "WheelCommand.h"

#include "WheelGainsCommand.h"
#include "WheelStepCommand.h"

namespace ssl::app {

WheelCommand::WheelCommand()
{
    m_actions.push_back(std::make_unique<WheelStepCommand>());
    m_actions.push_back(std::make_unique<WheelGainsCommand>());
}

int WheelCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QString help = QStringLiteral("Usage: ssl-station wheel <action> [options]\n\nActions:\n");
    for (const auto &a : m_actions)
        help += QStringLiteral("  %1%2\n").arg(a->name(), -8).arg(a->summary());
    help += QStringLiteral("\nssl-station wheel <action> --help for its options.\n");
    if (args.size() < 2 || args[1] == QLatin1String("--help") || args[1] == QLatin1String("-h")) {
        (args.size() < 2 ? err : out) << help;
        return args.size() < 2 ? 2 : 0;
    }
    for (const auto &a : m_actions)
        if (a->name() == args[1]) {
            QStringList rest{QStringLiteral("ssl-station wheel %1").arg(a->name())};
            rest += args.mid(2);
            return a->run(rest, out, err);
        }
    err << "ssl-station wheel: unknown action \"" << args[1] << "\"\n\n" << help;
    return 2;
}

} // namespace ssl::app
