#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station sim`: runs the built-in simulator headless for a while —
// optionally driving robots with constant commands and writing the synthetic
// camera's frames to disk — and reports where everything ended up.
class SimCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("sim"); }
    QString summary() const override { return QStringLiteral("Run the built-in simulator headless"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
