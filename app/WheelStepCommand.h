#pragma once

#include "Subcommand.h"

namespace ssl::app {

// `ssl-station wheel step`: a step test on one wheel of a lifted robot —
// open loop (a duty step, identified at once by the FOPDT fit) or closed
// loop (--setpoint-hz: the speed controller with the gains the robot has) —
// over the radio or on the built-in simulator; samples as CSV and/or JSON.
class WheelStepCommand : public Subcommand
{
public:
    QString name() const override { return QStringLiteral("step"); }
    QString summary() const override { return QStringLiteral("Step test on one wheel (identify the motor)"); }
    int run(const QStringList &args, QTextStream &out, QTextStream &err) override;
};

} // namespace ssl::app
