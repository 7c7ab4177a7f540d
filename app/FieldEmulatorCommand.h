#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station field-emulator`: a field in a box for rehearsing the real-field
// setup on one machine. Runs a scenario on the wall clock and presents it
// through the ports a real field has: SSL-Vision packets over UDP to
// --vision, and the robots' radio behind a pseudo-terminal standing in for
// the station's XBee serial port (sim::FieldEmulator). Prints the port and
// the `ssl-station run` line that drives the robots through them; runs for
// --duration seconds or until Ctrl+C.
class FieldEmulatorCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("field-emulator"); }
    QString summary() const override
    {
        return QStringLiteral("Emulate a field: SSL-Vision over UDP and the robots' XBee radio on a pty");
    }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
