#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station run`: the match loop without a window — simulator, tracker,
// go-to-point, simulated radio and firmware — on virtual time, with goals
// from the command line; reports per-robot results, collisions, latency and
// loop timing, and the tracking quality against the simulator's truth.
class RunCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("run"); }
    QString summary() const override { return QStringLiteral("Run the match loop headless on the simulator"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
