#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station listen`: joins SSL-Vision and the game controller (league
// multicast defaults, or the given addresses) for a while and reports what
// arrived — frames per camera, geometry, rejected datagrams, the referee's
// last command. The first thing to run at a new field.
class ListenCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("listen"); }
    QString summary() const override { return QStringLiteral("Check SSL-Vision / referee reception"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
