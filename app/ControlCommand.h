#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station control`: the wheel speed controller design of thesis ch. 3,
// headless. Prints one JSON object (--json) or a readable report.
class ControlCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("control"); }
    QString summary() const override { return QStringLiteral("Analyse a wheel-motor speed controller (thesis ch. 3)"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
