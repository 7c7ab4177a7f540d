#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station gui …` opens the window (main.cpp, with GuiOptions); as a
// headless command it only answers --help, so the window's options are
// listed with the others.
class GuiCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("gui"); }
    QString summary() const override
    {
        return QStringLiteral("Open the window on a given source, sink and referee (no command: the simulator)");
    }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
