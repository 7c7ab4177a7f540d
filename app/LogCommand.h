#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station log FILE [--json]`: summary of a match log (ours or the
// league's; .log.gz too): duration, records per type, referee events,
// whether the tail was cut. `ssl-station log record --vision ADDR:PORT
// --referee ADDR:PORT --output FILE`: records what arrives, as it arrives,
// in the league's format (crash-safe).
class LogCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("log"); }
    QString summary() const override { return QStringLiteral("Summarise or record a match log (league format)"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;

private:
    int summarise(const QStringList &args, QTextStream &out, QTextStream &err);
    int record(const QStringList &args, QTextStream &out, QTextStream &err);
};

} // namespace ssl::app
