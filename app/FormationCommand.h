#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station formation`: the formation methods of thesis 5.3 and ours,
// headless. --json prints an array with one object per method; --report thesis
// prints Tables 5.3/5.4 with the thesis's figures next to ours.
class FormationCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("formation"); }
    QString summary() const override { return QStringLiteral("Line/circle/template formations (thesis 5.3)"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
